#pragma once
// One model over one labelled data set, every frame once: the argmax report,
// the operating point at the filter's enter probability (when the model has
// fist and pointing classes) and the calibration. What `handloco eval` prints
// and the real-data tests hold to their targets.

#include <optional>

#include "handloco/learn/calibration.hpp"
#include "handloco/learn/dataset.hpp"
#include "handloco/learn/metrics.hpp"
#include "handloco/learn/operating_point.hpp"
#include "handloco/pipe/model_file.hpp"

namespace handloco {

struct ModelEvaluation {
  ClassificationReport report;
  std::optional<OperatingPoint> operating_point;  // absent: the model has no fist or no pointing class
  Calibration calibration;
};

// `data` must have been loaded for this model's feature set and classes.
ModelEvaluation evaluate_model(const GestureModel& model, const LabelledDataset& data, double enter_probability);

}  // namespace handloco
