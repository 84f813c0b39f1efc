#pragma once
// A small dense feed-forward network (float32) for gesture classification.
//
// The live path calls forward() once per tracked frame, so it must be cheap and
// must never touch the heap: the scratch it needs is allocated once, in the
// constructor. The price is that forward() writes into that scratch, so
//   ONE Mlp OBJECT MUST NOT RUN forward() FROM TWO THREADS AT ONCE.
// Copy the Mlp (cheap: a few small matrices) to give each thread its own.
//
// The products run on the kernels handloco/pipe/cpu_kernels.hpp chose: AVX2 +
// FMA where the CPU has them, even in a build for generic x86-64.
//
// Training lives elsewhere: it keeps its own std::vector<DenseLayer>, updates
// the public fields, and builds an Mlp from them when it wants inference.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

namespace handloco {

enum class Activation { Linear, ReLU, Softmax };

// The names used in the model file: "linear", "relu", "softmax".
std::string_view activation_name(Activation activation);
std::optional<Activation> parse_activation(std::string_view name);

// y = activation(weights * x + bias)
struct DenseLayer {
  Eigen::MatrixXf weights;  // out x in
  Eigen::VectorXf bias;     // out
  Activation activation = Activation::Linear;

  Eigen::Index in() const { return weights.cols(); }
  Eigen::Index out() const { return weights.rows(); }
};

class Mlp {
 public:
  // Throws std::invalid_argument unless: at least one layer; every layer has
  // in >= 1, out >= 1 and bias.size() == out; layer i's in == layer i-1's out;
  // Softmax appears on the last layer only.
  explicit Mlp(std::vector<DenseLayer> layers);

  std::size_t input_size() const;
  std::size_t output_size() const;
  const std::vector<DenseLayer>& layers() const { return layers_; }

  // One frame: in[input_size()] -> out[output_size()]. No heap allocation.
  // in and out may alias (the result is staged in scratch first).
  // Not thread-safe on a shared object: see the note at the top.
  void forward(const float* in, float* out) const;

  // Many frames at once, one column per frame: in is input_size() x N, out is
  // resized to output_size() x N (its only allocation). Runs forward() on each
  // column, so every column is bit-identical to a single-frame call on the same
  // kernels: offline evaluation and replay see exactly what the live path sees.
  // (A matrix-matrix version measured no faster at these sizes.) Same threading
  // rule as forward().
  // Throws std::invalid_argument if in has the wrong number of rows.
  void forward_batch(const Eigen::MatrixXf& in, Eigen::MatrixXf& out) const;

 private:
  std::vector<DenseLayer> layers_;
  // Ping-pong buffers, each as long as the widest layer output.
  mutable Eigen::VectorXf scratch_a_;
  mutable Eigen::VectorXf scratch_b_;
};

}  // namespace handloco
