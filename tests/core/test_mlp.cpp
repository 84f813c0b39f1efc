// Mlp: hand-worked outputs, a double-precision reference, batch == single frame,
// constructor validation, and no heap allocation on the per-frame path.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <new>
#include <stdexcept>
#include <vector>

#include "handloco/pipe/mlp.hpp"
#include "handloco/pipe/model_file.hpp"
#include "support/allocation_counter.hpp"
#include "support/random_network.hpp"

using handloco::test::AllocationCounter;
using handloco::test::random_inputs;
using handloco::test::random_layers;

namespace handloco {
namespace {

using ::testing::HasSubstr;

DenseLayer layer(Eigen::MatrixXf weights, Eigen::VectorXf bias, Activation activation) {
  return DenseLayer{std::move(weights), std::move(bias), activation};
}

// The hand-worked network: 2 -> 2 (ReLU) -> 3 (softmax).
Mlp hand_network() {
  Eigen::MatrixXf w1(2, 2);
  w1 << 1.0f, -1.0f,  //
      0.5f, 2.0f;
  Eigen::VectorXf b1(2);
  b1 << 0.0f, -1.0f;
  Eigen::MatrixXf w2(3, 2);
  w2 << 1.0f, 0.0f,  //
      0.0f, 0.5f,    //
      -1.0f, 1.0f;
  Eigen::VectorXf b2(3);
  b2 << 0.0f, 0.25f, 0.0f;
  return Mlp({layer(w1, b1, Activation::ReLU), layer(w2, b2, Activation::Softmax)});
}

// The hand-worked network's softmax output for `x`, against values worked out by hand.
void expect_hand_network_output(const std::array<float, 2>& x, const std::array<float, 3>& expected) {
  std::array<float, 3> y{};
  hand_network().forward(x.data(), y.data());
  for (std::size_t i = 0; i < y.size(); ++i) EXPECT_NEAR(y[i], expected[i], 1e-6f) << "output " << i;
}

TEST(Mlp, HandWorkedReluSoftmax) {
  // x = (1, 2)
  // hidden pre-activation: (1*1 + -1*2 + 0, 0.5*1 + 2*2 - 1) = (-1, 3.5)
  // ReLU:                  (0, 3.5)
  // logits: (1*0 + 0*3.5 + 0, 0*0 + 0.5*3.5 + 0.25, -1*0 + 1*3.5 + 0) = (0, 2, 3.5)
  // softmax, max 3.5 subtracted: exp(-3.5, -1.5, 0) = (0.0301973834, 0.2231301601, 1)
  //   sum = 1.2533275436 -> (0.0240937683, 0.1780302055, 0.7978760262)
  expect_hand_network_output({1.0f, 2.0f}, {0.0240937683f, 0.1780302055f, 0.7978760262f});
}

TEST(Mlp, HandWorkedSecondInput) {
  // x = (3, 0)
  // hidden pre-activation: (3 - 0 + 0, 1.5 + 0 - 1) = (3, 0.5); ReLU keeps both
  // logits: (3, 0.25 + 0.25, -3 + 0.5) = (3, 0.5, -2.5)
  // exp(logits - 3) = (1, exp(-2.5), exp(-5.5)) = (1, 0.0820849986, 0.0040867714)
  //   sum = 1.0861717701 -> (0.9206646937, 0.0755727601, 0.0037625462)
  expect_hand_network_output({3.0f, 0.0f}, {0.9206646937f, 0.0755727601f, 0.0037625462f});
}

TEST(Mlp, LinearKeepsNegativesReluDropsThem) {
  // W = [[1, 2], [-3, 0.5]], b = (0.5, -1), x = (1, -1):
  //   W x + b = (1 - 2 + 0.5, -3 - 0.5 - 1) = (-0.5, -4.5)
  Eigen::MatrixXf w(2, 2);
  w << 1.0f, 2.0f, -3.0f, 0.5f;
  Eigen::VectorXf b(2);
  b << 0.5f, -1.0f;
  const float x[2] = {1.0f, -1.0f};
  float y[2] = {};
  Mlp(std::vector<DenseLayer>{layer(w, b, Activation::Linear)}).forward(x, y);
  EXPECT_FLOAT_EQ(y[0], -0.5f);
  EXPECT_FLOAT_EQ(y[1], -4.5f);
  Mlp(std::vector<DenseLayer>{layer(w, b, Activation::ReLU)}).forward(x, y);
  EXPECT_FLOAT_EQ(y[0], 0.0f);
  EXPECT_FLOAT_EQ(y[1], 0.0f);
}

TEST(Mlp, SoftmaxIsStableForHugeLogits) {
  // Zero weights, bias (1000, 1000, -1000): naive exp(1000) overflows to inf.
  // exp(logits - 1000) = (1, 1, exp(-2000) = 0) -> (0.5, 0.5, 0).
  Eigen::VectorXf b(3);
  b << 1000.0f, 1000.0f, -1000.0f;
  const Mlp mlp({layer(Eigen::MatrixXf::Zero(3, 2), b, Activation::Softmax)});
  const float x[2] = {5.0f, -7.0f};
  float y[3] = {};
  mlp.forward(x, y);
  EXPECT_FLOAT_EQ(y[0], 0.5f);
  EXPECT_FLOAT_EQ(y[1], 0.5f);
  EXPECT_FLOAT_EQ(y[2], 0.0f);
}

TEST(Mlp, InputAndOutputMayAlias) {
  // 2 -> 2 linear: W = [[0, 1], [1, 0]] swaps, b = (1, 0): (4, 9) -> (10, 4)
  Eigen::MatrixXf w(2, 2);
  w << 0.0f, 1.0f, 1.0f, 0.0f;
  Eigen::VectorXf b(2);
  b << 1.0f, 0.0f;
  const Mlp mlp({layer(w, b, Activation::Linear)});
  float v[2] = {4.0f, 9.0f};
  mlp.forward(v, v);
  EXPECT_FLOAT_EQ(v[0], 10.0f);
  EXPECT_FLOAT_EQ(v[1], 4.0f);
}

// ---------------------------------------------------------------- reference

// The textbook loops in double: no Eigen products, no shortcuts.
std::vector<double> reference_forward(const std::vector<DenseLayer>& layers,
                                      const std::vector<double>& input) {
  std::vector<double> x = input;
  for (const DenseLayer& l : layers) {
    std::vector<double> y(static_cast<std::size_t>(l.out()));
    for (Eigen::Index r = 0; r < l.out(); ++r) {
      double sum = l.bias[r];
      for (Eigen::Index c = 0; c < l.in(); ++c)
        sum += static_cast<double>(l.weights(r, c)) * x[static_cast<std::size_t>(c)];
      y[static_cast<std::size_t>(r)] = sum;
    }
    if (l.activation == Activation::ReLU) {
      for (double& v : y) v = v > 0.0 ? v : 0.0;
    } else if (l.activation == Activation::Softmax) {
      double max = y[0];
      for (double v : y) max = v > max ? v : max;
      double total = 0.0;
      for (double& v : y) total += (v = std::exp(v - max));
      for (double& v : y) v /= total;
    }
    x = std::move(y);
  }
  return x;
}

TEST(Mlp, MatchesDoublePrecisionReference) {
  for (Activation last : {Activation::Softmax, Activation::Linear}) {
    const std::vector<DenseLayer> layers = random_layers({168, 128, 64, 3}, last, 7);
    const Mlp mlp(layers);
    const Eigen::MatrixXf inputs = random_inputs(168, 50, 11);
    for (Eigen::Index n = 0; n < inputs.cols(); ++n) {
      std::vector<double> x(168);
      for (Eigen::Index i = 0; i < 168; ++i) x[static_cast<std::size_t>(i)] = inputs(i, n);
      const std::vector<double> expected = reference_forward(layers, x);
      float y[3] = {};
      mlp.forward(inputs.col(n).data(), y);
      for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_NEAR(y[k], expected[k], 1e-5 * (1.0 + std::abs(expected[k])))
            << "frame " << n << " output " << k;
      }
    }
  }
}

TEST(Mlp, BatchMatchesSingleFrame) {
  const Mlp mlp(random_layers({168, 128, 64, 3}, Activation::Softmax, 3));
  const Eigen::MatrixXf inputs = random_inputs(168, 37, 5);
  Eigen::MatrixXf batch;
  mlp.forward_batch(inputs, batch);
  ASSERT_EQ(batch.rows(), 3);
  ASSERT_EQ(batch.cols(), 37);
  for (Eigen::Index n = 0; n < inputs.cols(); ++n) {
    float y[3] = {};
    mlp.forward(inputs.col(n).data(), y);
    // The same code path per column: bit for bit, not just close.
    for (Eigen::Index k = 0; k < 3; ++k) EXPECT_EQ(batch(k, n), y[k]) << "frame " << n;
    EXPECT_NEAR(batch.col(n).sum(), 1.0f, 1e-6f);
  }
}

TEST(Mlp, BatchOfHandWorkedNetwork) {
  // Columns (1, 2) and (3, 0): the two hand-worked cases above.
  Eigen::MatrixXf in(2, 2);
  in << 1.0f, 3.0f,  //
      2.0f, 0.0f;
  Eigen::MatrixXf out;
  hand_network().forward_batch(in, out);
  EXPECT_NEAR(out(0, 0), 0.0240937683f, 1e-6f);
  EXPECT_NEAR(out(1, 0), 0.1780302055f, 1e-6f);
  EXPECT_NEAR(out(2, 0), 0.7978760262f, 1e-6f);
  EXPECT_NEAR(out(0, 1), 0.9206646937f, 1e-6f);
  EXPECT_NEAR(out(1, 1), 0.0755727601f, 1e-6f);
  EXPECT_NEAR(out(2, 1), 0.0037625462f, 1e-6f);
}

TEST(Mlp, BatchIntoItsOwnInput) {
  Eigen::MatrixXf m(2, 1);
  m << 1.0f, 2.0f;  // the first hand-worked case
  hand_network().forward_batch(m, m);
  ASSERT_EQ(m.rows(), 3);
  EXPECT_NEAR(m(2, 0), 0.7978760262f, 1e-6f);
}

TEST(Mlp, BatchRejectsWrongInputHeight) {
  Eigen::MatrixXf out;
  EXPECT_THROW(hand_network().forward_batch(Eigen::MatrixXf::Zero(3, 4), out), std::invalid_argument);
}

TEST(Mlp, EmptyBatch) {
  Eigen::MatrixXf out;
  hand_network().forward_batch(Eigen::MatrixXf::Zero(2, 0), out);
  EXPECT_EQ(out.rows(), 3);
  EXPECT_EQ(out.cols(), 0);
}

// ---------------------------------------------------------------- construction

TEST(Mlp, Accessors) {
  const Mlp mlp = hand_network();
  EXPECT_EQ(mlp.input_size(), 2u);
  EXPECT_EQ(mlp.output_size(), 3u);
  ASSERT_EQ(mlp.layers().size(), 2u);
  EXPECT_EQ(mlp.layers()[0].activation, Activation::ReLU);
  EXPECT_EQ(mlp.layers()[1].out(), 3);
}

TEST(Mlp, CopiesComputeIndependently) {
  const Mlp original = hand_network();
  const Mlp copy = original;  // own scratch: usable on another thread
  const float x[2] = {1.0f, 2.0f};
  float a[3] = {};
  float b[3] = {};
  original.forward(x, a);
  copy.forward(x, b);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(a[k], b[k]);
}

void expect_invalid(std::vector<DenseLayer> layers, const std::string& fragment) {
  try {
    Mlp mlp(std::move(layers));
    ADD_FAILURE() << "no exception; expected one mentioning: " << fragment;
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr(fragment));
  }
}

TEST(Mlp, RejectsNoLayers) { expect_invalid({}, "at least one layer"); }

TEST(Mlp, RejectsBiasOfWrongLength) {
  expect_invalid({layer(Eigen::MatrixXf::Zero(3, 2), Eigen::VectorXf::Zero(2), Activation::Linear)},
                 "layer 0: bias has 2 values, expected 3");
}

TEST(Mlp, RejectsShapesThatDoNotChain) {
  expect_invalid({layer(Eigen::MatrixXf::Zero(4, 2), Eigen::VectorXf::Zero(4), Activation::ReLU),
                  layer(Eigen::MatrixXf::Zero(3, 5), Eigen::VectorXf::Zero(3), Activation::Softmax)},
                 "layer 1: input width 5 does not match layer 0's output width 4");
}

TEST(Mlp, RejectsSoftmaxBeforeTheLastLayer) {
  expect_invalid({layer(Eigen::MatrixXf::Zero(4, 2), Eigen::VectorXf::Zero(4), Activation::Softmax),
                  layer(Eigen::MatrixXf::Zero(3, 4), Eigen::VectorXf::Zero(3), Activation::Linear)},
                 "layer 0: softmax is only allowed on the last layer");
}

TEST(Mlp, RejectsEmptyWeights) {
  expect_invalid({layer(Eigen::MatrixXf::Zero(0, 2), Eigen::VectorXf::Zero(0), Activation::Linear)},
                 "need at least 1 x 1");
}

TEST(Activation, NamesRoundTrip) {
  for (Activation a : {Activation::Linear, Activation::ReLU, Activation::Softmax}) {
    EXPECT_EQ(parse_activation(activation_name(a)), a);
  }
  EXPECT_EQ(activation_name(Activation::ReLU), "relu");
  EXPECT_FALSE(parse_activation("tanh").has_value());
  EXPECT_FALSE(parse_activation("ReLU").has_value());  // names are exact
}

// ---------------------------------------------------------------- no allocation

TEST(NoAllocation, CounterSeesAllocations) {
  // The check below is only meaningful if the counter works.
  long counted = 0;
  {
    AllocationCounter counter;
    std::vector<int>* v = new std::vector<int>(100);
    delete v;
    counted = counter.count();
  }
  EXPECT_GE(counted, 2);
  if (handloco::test::counts_malloc()) {
    {
      AllocationCounter counter;
      Eigen::VectorXf v(1000);  // Eigen allocates with malloc
      v.setZero();
      counted = counter.count();
    }
    EXPECT_GE(counted, 1);
  }
}

TEST(NoAllocation, ForwardAndPredict) {
  if (!handloco::test::counts_malloc()) {
    std::cout << "note: malloc is not counted in this build (sanitizer or non-glibc); operator new is\n";
  }
  const Mlp mlp(random_layers({168, 128, 64, 3}, Activation::Softmax, 1));
  Eigen::VectorXf mean = Eigen::VectorXf::Constant(168, 0.25f);
  Eigen::VectorXf stddev = Eigen::VectorXf::Constant(168, 2.0f);
  const GestureModel model("paper168", mean, stddev, {"fist", "pointing", "unknown"}, mlp);
  const Eigen::MatrixXf inputs = random_inputs(168, 10, 2);
  float out[3] = {};
  float checksum = 0.0f;

  AllocationCounter counter;
  for (int i = 0; i < 1000; ++i) {
    mlp.forward(inputs.col(i % 10).data(), out);
    checksum += out[0];
    model.predict(inputs.col(i % 10).data(), out);
    checksum += out[1];
  }
  const long allocations = counter.count();
  EXPECT_EQ(allocations, 0);
  EXPECT_TRUE(std::isfinite(checksum));
}

}  // namespace
}  // namespace handloco
