#pragma once
// The out-of-distribution gate: the second safeguard issue 13 compares with
// the interlock (interlock.hpp). A motion may start only when the frame lies
// close to the training data in the model's own feature space: the Mahalanobis
// distance of its last hidden layer's activations to the mean of the class the
// MLP predicts, with one covariance shared by the classes (Lee et al., "A
// Simple Unified Framework for Detecting Out-of-Distribution Samples", 2018).
// The threshold is the distance below which `keep` of the training frames of
// that class lie (0.995: half a percent of the model's own training motions
// would be refused).
//
// It needs the training data to fit, so it is an evaluation (`handloco eval
// --safeguard ood-gate --ood-reference FILES`), not part of the model file or
// the live pipe; docs/interlock.md says why the interlock is the one shipped.

#include <Eigen/Core>
#include <vector>

#include "handloco/learn/dataset.hpp"
#include "handloco/pipe/mlp.hpp"
#include "handloco/pipe/model_file.hpp"

namespace handloco {

class OodGate {
 public:
  // Fits the class means, the shared covariance and one threshold per class
  // on `reference` (loaded for the model's feature set and classes). Throws
  // std::invalid_argument for a model with a single layer, a keep fraction
  // outside (0, 1], or a class without reference frames.
  OodGate(const GestureModel& model, const LabelledDataset& reference, double keep = 0.995);

  // The squared Mahalanobis distance of one frame's features to the mean of
  // `predicted_class`, and whether that class's motion may start.
  double distance(const float* features, int predicted_class) const;
  bool allows(const float* features, int predicted_class) const;

  double threshold(int cls) const { return thresholds_[static_cast<std::size_t>(cls)]; }
  double keep() const { return keep_; }

 private:
  Eigen::VectorXf hidden(const float* features) const;

  Eigen::VectorXf mean_;    // the model's input normalisation
  Eigen::VectorXf stddev_;
  Mlp hidden_layers_;       // the model's layers but the last
  Eigen::MatrixXd class_means_;  // hidden width x classes
  Eigen::MatrixXd precision_;    // inverse of the shared covariance (ridge-regularised)
  std::vector<double> thresholds_;
  double keep_;
};

}  // namespace handloco
