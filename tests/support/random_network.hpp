#pragma once
// Random networks and inputs for the MLP's tests (test_mlp, test_cpu_kernels): a
// seeded draw, so a failure names weights that can be drawn again.

#include <Eigen/Dense>

#include <cmath>
#include <cstddef>
#include <random>
#include <utility>
#include <vector>

#include "handloco/pipe/mlp.hpp"

namespace handloco::test {

// Layers of `sizes` (inputs first), ReLU between and `last` at the end: weights
// normal with standard deviation gain / sqrt(inputs) (gain sqrt(2): He's), biases with 0.1.
inline std::vector<DenseLayer> random_layers(const std::vector<Eigen::Index>& sizes, Activation last, unsigned seed,
                                             float gain = 1.0f) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::vector<DenseLayer> layers;
  for (std::size_t i = 0; i + 1 < sizes.size(); ++i) {
    DenseLayer layer;
    layer.weights.resize(sizes[i + 1], sizes[i]);
    const float scale = gain / std::sqrt(static_cast<float>(sizes[i]));
    for (Eigen::Index k = 0; k < layer.weights.size(); ++k) layer.weights.data()[k] = scale * normal(rng);
    layer.bias.resize(sizes[i + 1]);
    for (Eigen::Index k = 0; k < layer.bias.size(); ++k) layer.bias[k] = 0.1f * normal(rng);
    layer.activation = i + 2 == sizes.size() ? last : Activation::ReLU;
    layers.push_back(std::move(layer));
  }
  return layers;
}

// A rows x cols matrix of standard normal values: one input per column.
inline Eigen::MatrixXf random_inputs(Eigen::Index rows, Eigen::Index cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  Eigen::MatrixXf x(rows, cols);
  for (Eigen::Index k = 0; k < x.size(); ++k) x.data()[k] = normal(rng);
  return x;
}

}  // namespace handloco::test
