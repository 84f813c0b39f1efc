#include "handloco/learn/backprop.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "../pipe/cpu_kernel_table.hpp"

namespace handloco {

namespace {

kernels::MatrixArg matrix_arg(const Eigen::Ref<const Eigen::MatrixXf>& m) {
  return {m.data(), m.rows(), m.cols(), m.outerStride()};
}

// c = op(a) * op(b) on the AVX2 + FMA kernels when they are in use
// (pipe/cpu_kernels.hpp) and returns true; false leaves the product to the
// caller's own Eigen expression, the generic path. Float only: the double
// instantiation is the finite-difference test's reference and stays generic.
template <class Scalar, class C, class A, class B>
bool fast_product(C& c, const A& a, bool transpose_a, const B& b, bool transpose_b) {
  if constexpr (std::is_same_v<Scalar, float>) {
    const kernels::KernelTable* fast = kernels::active_table();
    if (fast == nullptr) return false;
    c.resize(transpose_a ? a.cols() : a.rows(), transpose_b ? b.rows() : b.cols());
    fast->multiply(matrix_arg(a), transpose_a, matrix_arg(b), transpose_b, c.data());
    return true;
  } else {
    return false;
  }
}

}  // namespace

template <class Scalar>
std::vector<TrainableLayer<Scalar>> trainable_layers(const std::vector<DenseLayer>& layers) {
  std::vector<TrainableLayer<Scalar>> out;
  for (const DenseLayer& layer : layers) {
    out.push_back({layer.weights.cast<Scalar>(), layer.bias.cast<Scalar>(), layer.activation});
  }
  return out;
}

template <class Scalar>
std::vector<DenseLayer> dense_layers(const std::vector<TrainableLayer<Scalar>>& layers) {
  std::vector<DenseLayer> out;
  for (const auto& layer : layers) {
    out.push_back({layer.weights.template cast<float>(), layer.bias.template cast<float>(), layer.activation});
  }
  return out;
}

template <class Scalar>
void check_trainable(const std::vector<TrainableLayer<Scalar>>& layers) {
  if (layers.empty()) throw std::invalid_argument("trainer: the network has no layers");
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const auto& layer = layers[i];
    const std::string name = "trainer: layer " + std::to_string(i) + ": ";
    if (layer.weights.rows() < 1 || layer.weights.cols() < 1 || layer.bias.size() != layer.weights.rows()) {
      throw std::invalid_argument(name + "bad shape");
    }
    if (i > 0 && layer.weights.cols() != layers[i - 1].weights.rows()) {
      throw std::invalid_argument(name + "input width does not match the previous layer");
    }
    const bool last = i + 1 == layers.size();
    if (last && layer.activation != Activation::Softmax) {
      throw std::invalid_argument(name + "the last layer must be softmax (the loss is cross-entropy over it)");
    }
    if (!last && layer.activation == Activation::Softmax) {
      throw std::invalid_argument(name + "softmax is only allowed on the last layer");
    }
  }
}

template <class Scalar>
Scalar Backprop<Scalar>::forward(const std::vector<TrainableLayer<Scalar>>& layers,
                                 const Eigen::Ref<const Matrix>& x, std::span<const int> labels, long* correct) {
  const Eigen::Index n = x.cols();
  if (static_cast<Eigen::Index>(labels.size()) != n) {
    throw std::invalid_argument("Backprop: " + std::to_string(labels.size()) + " labels for " + std::to_string(n) +
                                " frames");
  }
  if (n == 0) throw std::invalid_argument("Backprop: empty batch");
  outputs_.resize(layers.size());
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const auto& layer = layers[i];
    Matrix& z = outputs_[i];
    if (i == 0) {
      if (!fast_product<Scalar>(z, layer.weights, false, x, false)) z.noalias() = layer.weights * x;
    } else {
      const Matrix& below = outputs_[i - 1];
      if (!fast_product<Scalar>(z, layer.weights, false, below, false)) z.noalias() = layer.weights * below;
    }
    z.colwise() += layer.bias;
    if (layer.activation == Activation::ReLU) z = z.cwiseMax(Scalar(0));
  }

  // Softmax column by column; the loss from the same shifted logits, so a
  // confident wrong answer costs a large finite number rather than log(0).
  Matrix& p = outputs_.back();
  Scalar total = 0;
  long right = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    auto column = p.col(j);
    const int y = labels[static_cast<std::size_t>(j)];
    if (y < 0 || y >= p.rows()) throw std::invalid_argument("Backprop: label outside the classes");
    Eigen::Index best = 0;
    const Scalar max = column.maxCoeff(&best);
    const Scalar shifted_true_logit = column[y] - max;
    column.array() = (column.array() - max).exp();
    const Scalar sum = column.sum();
    total += std::log(sum) - shifted_true_logit;
    column /= sum;
    right += best == y ? 1 : 0;
  }
  if (correct != nullptr) *correct += right;
  return total / static_cast<Scalar>(n);
}

template <class Scalar>
Scalar Backprop<Scalar>::loss(const std::vector<TrainableLayer<Scalar>>& layers, const Eigen::Ref<const Matrix>& x,
                              std::span<const int> labels, long* correct) {
  return forward(layers, x, labels, correct);
}

template <class Scalar>
Scalar Backprop<Scalar>::loss_and_gradients(const std::vector<TrainableLayer<Scalar>>& layers,
                                            const Eigen::Ref<const Matrix>& x, std::span<const int> labels,
                                            std::vector<TrainableLayer<Scalar>>& gradients, long* correct) {
  const Scalar loss_value = forward(layers, x, labels, correct);
  const Eigen::Index n = x.cols();
  gradients.resize(layers.size());

  // Softmax with cross-entropy: dL/dz = (p - onehot(y)) / n.
  delta_ = outputs_.back();
  for (Eigen::Index j = 0; j < n; ++j) delta_(labels[static_cast<std::size_t>(j)], j) -= Scalar(1);
  delta_ /= static_cast<Scalar>(n);

  for (std::size_t k = layers.size(); k-- > 0;) {
    auto& g = gradients[k];
    if (k == 0) {
      if (!fast_product<Scalar>(g.weights, delta_, false, x, true)) g.weights.noalias() = delta_ * x.transpose();
    } else {
      const Matrix& below = outputs_[k - 1];
      if (!fast_product<Scalar>(g.weights, delta_, false, below, true)) {
        g.weights.noalias() = delta_ * below.transpose();
      }
    }
    g.bias = delta_.rowwise().sum();
    g.activation = layers[k].activation;
    if (k == 0) break;
    if (!fast_product<Scalar>(delta_below_, layers[k].weights, true, delta_, false)) {
      delta_below_.noalias() = layers[k].weights.transpose() * delta_;
    }
    // ReLU passes the gradient where its output was positive (z > 0).
    if (layers[k - 1].activation == Activation::ReLU) {
      delta_below_ = (outputs_[k - 1].array() > Scalar(0)).select(delta_below_, Scalar(0));
    }
    delta_.swap(delta_below_);
  }
  return loss_value;
}

template class Backprop<float>;
template class Backprop<double>;
template std::vector<TrainableLayer<float>> trainable_layers<float>(const std::vector<DenseLayer>&);
template std::vector<TrainableLayer<double>> trainable_layers<double>(const std::vector<DenseLayer>&);
template std::vector<DenseLayer> dense_layers<float>(const std::vector<TrainableLayer<float>>&);
template std::vector<DenseLayer> dense_layers<double>(const std::vector<TrainableLayer<double>>&);
template void check_trainable<float>(const std::vector<TrainableLayer<float>>&);
template void check_trainable<double>(const std::vector<TrainableLayer<double>>&);

}  // namespace handloco
