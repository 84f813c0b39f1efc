#include "handloco/learn/evaluation.hpp"

#include <algorithm>
#include <vector>

namespace handloco {

ModelEvaluation evaluate_model(const GestureModel& model, const LabelledDataset& data, double enter_probability) {
  // The operating point needs the two motion classes; a model trained on other classes
  // (train --classes) is still evaluated, without it.
  const int fist = model.class_index("fist"), pointing = model.class_index("pointing");
  std::optional<OperatingPointCounter> operating_point;
  if (fist >= 0 && pointing >= 0) operating_point.emplace(model.classes, fist, pointing, enter_probability);
  ConfusionMatrix confusion(model.classes.size());
  CalibrationCounter calibration;
  std::vector<float> probabilities(model.classes.size());
  for (std::size_t i = 0; i < data.frames(); ++i) {
    model.predict(data.features.col(static_cast<Eigen::Index>(i)).data(), probabilities.data());
    const auto top = std::max_element(probabilities.begin(), probabilities.end());
    const auto predicted = static_cast<int>(top - probabilities.begin());
    confusion.add(data.labels[i], predicted);
    if (operating_point) operating_point->add(data.labels[i], probabilities);
    calibration.add(*top, predicted == data.labels[i]);
  }
  ModelEvaluation out{classification_report(confusion, model.classes), std::nullopt, calibration.result()};
  if (operating_point) out.operating_point = operating_point->result();
  return out;
}

}  // namespace handloco
