#include "handloco/learn/evaluation.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace handloco {

namespace {

// Counts one decision path: argmax, the enter probability, calibration.
class FiguresCounter {
 public:
  FiguresCounter(const GestureModel& model, int fist, int pointing, double enter_probability)
      : confusion_(model.classes.size()) {
    if (fist >= 0 && pointing >= 0) operating_point_.emplace(model.classes, fist, pointing, enter_probability);
  }
  int add(int truth, std::span<const float> probabilities) {
    const auto top = std::max_element(probabilities.begin(), probabilities.end());
    const auto predicted = static_cast<int>(top - probabilities.begin());
    confusion_.add(truth, predicted);
    if (operating_point_) operating_point_->add(truth, probabilities);
    calibration_.add(*top, predicted == truth);
    return predicted;
  }
  DecisionFigures result(const std::vector<std::string>& classes) const {
    DecisionFigures out{classification_report(confusion_, classes), std::nullopt, calibration_.result()};
    if (operating_point_) out.operating_point = operating_point_->result();
    return out;
  }

 private:
  ConfusionMatrix confusion_;
  std::optional<OperatingPointCounter> operating_point_;
  CalibrationCounter calibration_;
};

InterlockVerdict verdict_of(const LabelledDataset& data, std::size_t frame, const InterlockParams& params) {
  const std::optional<FingerFlexion>& flexion = data.finger_flexion[frame];
  if (!flexion) return InterlockVerdict{false, false};  // as the pipe: unreadable, no motion
  return interlock_verdict(*flexion, params);
}

}  // namespace

ModelEvaluation evaluate_model(const GestureModel& model, const LabelledDataset& data, double enter_probability,
                               const Safeguard& safeguard) {
  // The operating point needs the two motion classes; a model trained on other classes
  // (train --classes) is still evaluated, without it.
  const int fist = model.class_index("fist"), pointing = model.class_index("pointing");
  const int unknown = model.class_index("unknown");
  const bool guarded = safeguard.interlock || safeguard.ood_gate;
  if (safeguard.interlock && safeguard.ood_gate) throw std::invalid_argument("evaluate_model: one safeguard at a time");
  if (guarded && (fist < 0 || pointing < 0 || unknown < 0)) {
    throw std::invalid_argument("evaluate_model: a safeguard needs the fist, pointing and unknown classes");
  }
  if (safeguard.interlock && data.finger_flexion.size() != data.frames()) {
    throw std::invalid_argument("evaluate_model: the data set carries no finger flexion for the interlock");
  }
  const auto is_motion = [&](int c) { return c == fist || c == pointing; };
  FiguresCounter pipe(model, fist, pointing, enter_probability);
  FiguresCounter mlp(model, fist, pointing, enter_probability);
  ModelEvaluation out;
  out.safeguard = safeguard.name();
  std::vector<float> probabilities(model.classes.size());
  for (std::size_t i = 0; i < data.frames(); ++i) {
    const float* features = data.features.col(static_cast<Eigen::Index>(i)).data();
    model.predict(features, probabilities.data());
    const int truth = data.labels[i];
    if (!guarded) {
      pipe.add(truth, probabilities);
      continue;
    }
    const int mlp_top = mlp.add(truth, probabilities);
    InterlockVerdict verdict;
    if (safeguard.interlock) {
      verdict = verdict_of(data, i, *safeguard.interlock);
    } else {
      // The gate judges the frame against the class the MLP would start.
      const bool close = !is_motion(mlp_top) || safeguard.ood_gate->allows(features, mlp_top);
      verdict = {close, close};
    }
    apply_interlock(verdict, fist, pointing, unknown, probabilities);
    const int pipe_top = pipe.add(truth, probabilities);
    if (is_motion(mlp_top) && pipe_top != mlp_top) {
      ++out.vetoed;
      if (!is_motion(truth)) ++out.vetoed_still;
    }
  }
  static_cast<DecisionFigures&>(out) = pipe.result(model.classes);
  if (guarded) out.mlp = mlp.result(model.classes);
  return out;
}

}  // namespace handloco
