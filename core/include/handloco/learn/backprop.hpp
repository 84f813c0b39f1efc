#pragma once
// Forward and backward passes of a dense classifier over a batch, for the
// trainer: matrix-matrix products over all frames of the batch at once.
//
// The network is layers of y = activation(W x + b) with ReLU or linear hidden
// layers and a softmax output, trained on the mean categorical cross-entropy
//   L = -(1/n) sum_j log p_j[y_j].
// Scalar is float for training and double for the finite-difference test
// (tests/core/test_trainer.cpp), which checks every weight and bias gradient.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "handloco/pipe/mlp.hpp"

namespace handloco {

template <class Scalar>
struct TrainableLayer {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  Matrix weights;  // out x in
  Vector bias;     // out
  Activation activation = Activation::Linear;
};

// The trainer's layers <-> the inference network's (mlp.hpp).
template <class Scalar>
std::vector<TrainableLayer<Scalar>> trainable_layers(const std::vector<DenseLayer>& layers);
template <class Scalar>
std::vector<DenseLayer> dense_layers(const std::vector<TrainableLayer<Scalar>>& layers);

// Throws std::invalid_argument unless the shapes chain, hidden layers are ReLU
// or linear and the last layer is softmax (the loss assumes it).
template <class Scalar>
void check_trainable(const std::vector<TrainableLayer<Scalar>>& layers);

// Holds the per-batch intermediate matrices so that successive batches of one
// size reuse them. One object per training thread.
template <class Scalar>
class Backprop {
 public:
  using Matrix = typename TrainableLayer<Scalar>::Matrix;

  // Mean cross-entropy of the columns of x (one frame each) against labels;
  // adds the number of correct argmax predictions to *correct if given.
  Scalar loss(const std::vector<TrainableLayer<Scalar>>& layers, const Eigen::Ref<const Matrix>& x,
              std::span<const int> labels, long* correct = nullptr);

  // As loss(), and writes dL/dW and dL/db of every layer into gradients
  // (resized to match the layers; their activation fields are not used).
  Scalar loss_and_gradients(const std::vector<TrainableLayer<Scalar>>& layers, const Eigen::Ref<const Matrix>& x,
                            std::span<const int> labels, std::vector<TrainableLayer<Scalar>>& gradients,
                            long* correct = nullptr);

  // The softmax outputs of the last loss() / loss_and_gradients() call (classes x n).
  const Matrix& probabilities() const { return outputs_.back(); }

 private:
  Scalar forward(const std::vector<TrainableLayer<Scalar>>& layers, const Eigen::Ref<const Matrix>& x,
                 std::span<const int> labels, long* correct);

  std::vector<Matrix> outputs_;  // outputs_[i]: layer i's activations, out_i x n
  Matrix delta_;                 // dL/dz of the layer being back-propagated
  Matrix delta_below_;
};

extern template class Backprop<float>;
extern template class Backprop<double>;

}  // namespace handloco
