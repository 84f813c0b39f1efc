// The out-of-distribution gate (ood_gate.hpp).

#include "handloco/learn/ood_gate.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace handloco {

namespace {

Mlp without_last_layer(const Mlp& mlp) {
  if (mlp.layers().size() < 2) throw std::invalid_argument("ood gate: the model has no hidden layer");
  return Mlp(std::vector<DenseLayer>(mlp.layers().begin(), mlp.layers().end() - 1));
}

}  // namespace

OodGate::OodGate(const GestureModel& model, const LabelledDataset& reference, double keep)
    : mean_(model.mean), stddev_(model.stddev), hidden_layers_(without_last_layer(model.mlp)), keep_(keep) {
  if (!(keep > 0.0 && keep <= 1.0)) throw std::invalid_argument("ood gate: keep must be in (0, 1]");
  const std::size_t classes = model.classes.size();
  const auto width = static_cast<Eigen::Index>(hidden_layers_.output_size());
  const auto frames = static_cast<Eigen::Index>(reference.frames());
  Eigen::MatrixXd activations(width, frames);
  for (Eigen::Index i = 0; i < frames; ++i) activations.col(i) = hidden(reference.features.col(i).data()).cast<double>();

  class_means_ = Eigen::MatrixXd::Zero(width, static_cast<Eigen::Index>(classes));
  std::vector<Eigen::Index> counts(classes, 0);
  for (Eigen::Index i = 0; i < frames; ++i) {
    const auto c = static_cast<std::size_t>(reference.labels[static_cast<std::size_t>(i)]);
    class_means_.col(static_cast<Eigen::Index>(c)) += activations.col(i);
    ++counts[c];
  }
  for (std::size_t c = 0; c < classes; ++c) {
    if (counts[c] == 0) {
      throw std::invalid_argument("ood gate: no reference frames of class '" + model.classes[c] + "'");
    }
    class_means_.col(static_cast<Eigen::Index>(c)) /= static_cast<double>(counts[c]);
  }
  Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(width, width);
  for (Eigen::Index i = 0; i < frames; ++i) {
    const Eigen::VectorXd d =
        activations.col(i) - class_means_.col(reference.labels[static_cast<std::size_t>(i)]);
    covariance.noalias() += d * d.transpose();
  }
  covariance /= static_cast<double>(frames);
  // ReLU units that never fire make the covariance singular: a ridge of a
  // thousandth of the mean variance keeps it invertible without changing the
  // directions the data spans.
  const double ridge = 1e-3 * std::max(covariance.trace() / static_cast<double>(width), 1e-12);
  covariance.diagonal().array() += ridge;
  precision_ = covariance.ldlt().solve(Eigen::MatrixXd::Identity(width, width));

  thresholds_.assign(classes, 0.0);
  std::vector<std::vector<double>> distances(classes);
  for (Eigen::Index i = 0; i < frames; ++i) {
    const int c = reference.labels[static_cast<std::size_t>(i)];
    const Eigen::VectorXd d = activations.col(i) - class_means_.col(c);
    distances[static_cast<std::size_t>(c)].push_back(d.dot(precision_ * d));
  }
  for (std::size_t c = 0; c < classes; ++c) {
    std::vector<double>& v = distances[c];
    const auto rank = static_cast<std::size_t>(std::ceil(keep * static_cast<double>(v.size()))) - 1;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(rank), v.end());
    thresholds_[c] = v[rank];
  }
}

Eigen::VectorXf OodGate::hidden(const float* features) const {
  const Eigen::Map<const Eigen::VectorXf> x(features, mean_.size());
  const Eigen::VectorXf normalized = (x - mean_).cwiseQuotient(stddev_);
  Eigen::VectorXf out(static_cast<Eigen::Index>(hidden_layers_.output_size()));
  hidden_layers_.forward(normalized.data(), out.data());
  return out;
}

double OodGate::distance(const float* features, int predicted_class) const {
  const Eigen::VectorXd d = hidden(features).cast<double>() - class_means_.col(predicted_class);
  return d.dot(precision_ * d);
}

bool OodGate::allows(const float* features, int predicted_class) const {
  return distance(features, predicted_class) <= threshold(predicted_class);
}

}  // namespace handloco
