#include "handloco/pipe/mlp.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "cpu_kernel_table.hpp"

namespace handloco {

std::string_view activation_name(Activation activation) {
  switch (activation) {
    case Activation::Linear:
      return "linear";
    case Activation::ReLU:
      return "relu";
    case Activation::Softmax:
      return "softmax";
  }
  return "?";
}

std::optional<Activation> parse_activation(std::string_view name) {
  for (Activation a : {Activation::Linear, Activation::ReLU, Activation::Softmax}) {
    if (activation_name(a) == name) return a;
  }
  return std::nullopt;
}

namespace {

// In place on one vector (a Map into scratch): Eigen::Ref keeps this allocation-free.
void activate(Eigen::Ref<Eigen::VectorXf> y, Activation activation) {
  switch (activation) {
    case Activation::Linear:
      return;
    case Activation::ReLU:
      y = y.cwiseMax(0.0f);
      return;
    case Activation::Softmax: {
      // Subtracting the max keeps exp() <= 1: no overflow however large the logits.
      const float max = y.maxCoeff();
      y.array() = (y.array() - max).exp();
      y /= y.sum();
      return;
    }
  }
}

std::string layer_name(std::size_t i) { return "Mlp: layer " + std::to_string(i) + ": "; }

}  // namespace

Mlp::Mlp(std::vector<DenseLayer> layers) : layers_(std::move(layers)) {
  if (layers_.empty()) throw std::invalid_argument("Mlp: needs at least one layer");
  Eigen::Index widest = 0;
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    const DenseLayer& layer = layers_[i];
    if (layer.in() < 1 || layer.out() < 1) {
      throw std::invalid_argument(layer_name(i) + "weights are " + std::to_string(layer.out()) + " x " +
                                  std::to_string(layer.in()) + ", need at least 1 x 1");
    }
    if (layer.bias.size() != layer.out()) {
      throw std::invalid_argument(layer_name(i) + "bias has " + std::to_string(layer.bias.size()) +
                                  " values, expected " + std::to_string(layer.out()));
    }
    if (i > 0 && layer.in() != layers_[i - 1].out()) {
      throw std::invalid_argument(layer_name(i) + "input width " + std::to_string(layer.in()) +
                                  " does not match layer " + std::to_string(i - 1) + "'s output width " +
                                  std::to_string(layers_[i - 1].out()));
    }
    if (layer.activation == Activation::Softmax && i + 1 != layers_.size()) {
      throw std::invalid_argument(layer_name(i) + "softmax is only allowed on the last layer");
    }
    widest = std::max(widest, layer.out());
  }
  scratch_a_.setZero(widest);
  scratch_b_.setZero(widest);
}

std::size_t Mlp::input_size() const { return static_cast<std::size_t>(layers_.front().in()); }
std::size_t Mlp::output_size() const { return static_cast<std::size_t>(layers_.back().out()); }

void Mlp::forward(const float* in, float* out) const {
  // Each layer reads the previous result and writes the other buffer; the first
  // reads the caller's input directly. Maps and noalias() products keep Eigen
  // from creating temporaries. W x + b runs on the AVX2 + FMA kernels where they
  // are in use (pipe/cpu_kernels.hpp); the activations are too cheap to matter.
  const kernels::KernelTable* fast = kernels::active_table();
  const float* src = in;
  float* dst = scratch_a_.data();
  for (const DenseLayer& layer : layers_) {
    Eigen::Map<const Eigen::VectorXf> x(src, layer.in());
    Eigen::Map<Eigen::VectorXf> y(dst, layer.out());
    if (fast != nullptr) {
      fast->affine(layer.weights.data(), layer.out(), layer.in(), layer.bias.data(), src, dst);
    } else {
      y.noalias() = layer.weights * x;
      y += layer.bias;
    }
    activate(y, layer.activation);
    src = dst;
    dst = (dst == scratch_a_.data()) ? scratch_b_.data() : scratch_a_.data();
  }
  const Eigen::Index n = layers_.back().out();
  Eigen::Map<Eigen::VectorXf>(out, n) = Eigen::Map<const Eigen::VectorXf>(src, n);
}

void Mlp::forward_batch(const Eigen::MatrixXf& in, Eigen::MatrixXf& out) const {
  if (static_cast<std::size_t>(in.rows()) != input_size()) {
    throw std::invalid_argument("Mlp::forward_batch: input has " + std::to_string(in.rows()) +
                                " rows, expected " + std::to_string(input_size()));
  }
  if (&out == &in) {  // resizing out would destroy the input
    Eigen::MatrixXf result;
    forward_batch(in, result);
    out = std::move(result);
    return;
  }
  out.resize(layers_.back().out(), in.cols());
  // Column-major: each column is a contiguous frame.
  for (Eigen::Index n = 0; n < in.cols(); ++n) forward(in.col(n).data(), out.col(n).data());
}

}  // namespace handloco
