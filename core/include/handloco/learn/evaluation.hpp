#pragma once
// One model over one labelled data set, every frame once: the argmax report,
// the operating point at the filter's enter probability (when the model has
// fist and pointing classes) and the calibration. What `handloco eval` prints
// and the real-data tests hold to their targets.
//
// With a safeguard, those figures are what the shipped pipe decides per frame
// (the safeguard's vetoes moved onto unknown, then argmax or the enter
// probability), and the MLP's own figures come beside them in `mlp`.

#include <cstdint>
#include <optional>
#include <string_view>

#include "handloco/learn/calibration.hpp"
#include "handloco/learn/dataset.hpp"
#include "handloco/learn/metrics.hpp"
#include "handloco/learn/ood_gate.hpp"
#include "handloco/learn/operating_point.hpp"
#include "handloco/pipe/interlock.hpp"
#include "handloco/pipe/model_file.hpp"

namespace handloco {

struct DecisionFigures {
  ClassificationReport report;
  std::optional<OperatingPoint> operating_point;  // absent: the model has no fist or no pointing class
  Calibration calibration;
};

// What checks the MLP's motions before they start: nothing, the interlock, or
// the out-of-distribution gate (at most one).
struct Safeguard {
  std::optional<InterlockParams> interlock;
  const OodGate* ood_gate = nullptr;

  std::string_view name() const { return interlock ? "interlock" : (ood_gate ? "ood-gate" : "none"); }
};

struct ModelEvaluation : DecisionFigures {
  std::string_view safeguard = "none";
  std::optional<DecisionFigures> mlp;  // the MLP alone; present when a safeguard was applied
  std::int64_t vetoed = 0;             // frames whose argmax motion the safeguard turned into unknown
  std::int64_t vetoed_still = 0;       // of them, frames of a still class (false motions saved)
};

// `data` must have been loaded for this model's feature set and classes.
// Throws std::invalid_argument for a safeguard on a model without fist,
// pointing and unknown classes, or both safeguards at once.
ModelEvaluation evaluate_model(const GestureModel& model, const LabelledDataset& data, double enter_probability,
                               const Safeguard& safeguard = {});

}  // namespace handloco
