// The run-time choice of CPU kernels (pipe/cpu_kernels.hpp): which one the
// library picked and why, and that the AVX2 + FMA copy agrees with the generic
// one to rounding, for the MLP forward (single frame and batch) and for the
// trainer's products (loss and gradients). The comparisons skip on a CPU (or a
// build) without the AVX2 + FMA kernels.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "handloco/learn/backprop.hpp"
#include "handloco/pipe/cpu_kernels.hpp"
#include "handloco/pipe/mlp.hpp"
#include "support/random_network.hpp"

using namespace handloco;
using handloco::test::random_inputs;

namespace {

// Switches to `kernels` for one scope and back, so no test leaks its choice.
class ScopedKernels {
 public:
  explicit ScopedKernels(CpuKernels kernels) : previous_(use_cpu_kernels(kernels)) {}
  ~ScopedKernels() { use_cpu_kernels(previous_); }
  ScopedKernels(const ScopedKernels&) = delete;
  ScopedKernels& operator=(const ScopedKernels&) = delete;

 private:
  CpuKernels previous_;
};

#define SKIP_WITHOUT_AVX2_FMA()                                                                  \
  if (!cpu_kernels_available(CpuKernels::Avx2Fma)) {                                             \
    GTEST_SKIP() << "no AVX2 + FMA kernels here (the CPU lacks them, or the build is not an "   \
                    "optimised x86-64 one): nothing to compare";                                 \
  }

// The reference network's shape (168 -> 128 -> 64 -> 3), He-like random weights.
std::vector<DenseLayer> reference_layers(unsigned seed) {
  return test::random_layers({168, 128, 64, 3}, Activation::Softmax, seed, std::sqrt(2.0f));
}

Eigen::MatrixXf forward_each(const Mlp& mlp, const Eigen::MatrixXf& x) {
  Eigen::MatrixXf out(static_cast<Eigen::Index>(mlp.output_size()), x.cols());
  for (Eigen::Index n = 0; n < x.cols(); ++n) mlp.forward(x.col(n).data(), out.col(n).data());
  return out;
}

// max |a - b| / max |b|: relative to the matrix's scale, so entries near zero
// (a gradient that almost cancels) do not make the comparison meaningless.
double relative_difference(const Eigen::MatrixXf& a, const Eigen::MatrixXf& b) {
  const double scale = static_cast<double>(b.cwiseAbs().maxCoeff());
  return static_cast<double>((a - b).cwiseAbs().maxCoeff()) / (scale > 0.0 ? scale : 1.0);
}

}  // namespace

// Runs first in the file, before any test switches: the choice as made at first use.
TEST(CpuKernels, ReportsTheChoiceTheCpuAndTheEnvironmentMake) {
  const char* forced = std::getenv("HANDLOCO_CPU_KERNELS");
  const bool generic_forced = forced != nullptr && std::string(forced) == "generic";
  const CpuKernels expected = !generic_forced && cpu_kernels_available(CpuKernels::Avx2Fma) ? CpuKernels::Avx2Fma
                                                                                             : CpuKernels::Generic;
  const CpuKernels chosen = active_cpu_kernels();
  std::cout << "CPU kernels: " << cpu_kernels_name(chosen) << " (HANDLOCO_CPU_KERNELS="
            << (forced != nullptr ? forced : "unset") << ", avx2-fma "
            << (cpu_kernels_available(CpuKernels::Avx2Fma) ? "available" : "not available") << ")\n";
  RecordProperty("cpu_kernels", std::string(cpu_kernels_name(chosen)));
  EXPECT_EQ(chosen, expected);
}

TEST(CpuKernels, NamesAndTheAlwaysAvailableGenericPath) {
  EXPECT_EQ(cpu_kernels_name(CpuKernels::Generic), "generic");
  EXPECT_EQ(cpu_kernels_name(CpuKernels::Avx2Fma), "avx2-fma");
  EXPECT_TRUE(cpu_kernels_available(CpuKernels::Generic));
  const ScopedKernels generic(CpuKernels::Generic);
  EXPECT_EQ(active_cpu_kernels(), CpuKernels::Generic);
}

TEST(CpuKernels, SwitchingToMissingKernelsThrows) {
  if (cpu_kernels_available(CpuKernels::Avx2Fma)) GTEST_SKIP() << "the AVX2 + FMA kernels are available here";
  const CpuKernels before = active_cpu_kernels();
  EXPECT_THROW(use_cpu_kernels(CpuKernels::Avx2Fma), std::invalid_argument);
  EXPECT_EQ(active_cpu_kernels(), before);
}

TEST(CpuKernels, Avx2ForwardAgreesWithGeneric) {
  SKIP_WITHOUT_AVX2_FMA();
  const Mlp mlp(reference_layers(7));
  const Eigen::MatrixXf x = random_inputs(168, 500, 8);
  Eigen::MatrixXf generic;
  Eigen::MatrixXf fast;
  {
    const ScopedKernels use(CpuKernels::Generic);
    generic = forward_each(mlp, x);
  }
  {
    const ScopedKernels use(CpuKernels::Avx2Fma);
    EXPECT_EQ(active_cpu_kernels(), CpuKernels::Avx2Fma);
    fast = forward_each(mlp, x);
  }
  // Probabilities agree to 1e-5 of their own size, even the small ones: the
  // logits differ by rounding only, and a probability's relative error is the
  // logits' absolute one.
  double worst = 0.0;
  for (Eigen::Index k = 0; k < x.cols() * 3; ++k) {
    const double g = static_cast<double>(generic.data()[k]);
    const double f = static_cast<double>(fast.data()[k]);
    ASSERT_GT(g, 0.0);
    worst = std::max(worst, std::abs(f - g) / g);
  }
  std::cout << "largest relative difference of a probability: " << worst << "\n";
  EXPECT_LT(worst, 1e-5);
  // ... and they are not the same bits: the switch really changed the code that ran.
  EXPECT_NE(fast, generic) << "the AVX2 + FMA kernels gave bit-identical results on 500 frames";
}

TEST(CpuKernels, Avx2BatchIsItsOwnSingleFramePathColumnByColumn) {
  SKIP_WITHOUT_AVX2_FMA();
  const ScopedKernels use(CpuKernels::Avx2Fma);
  const Mlp mlp(reference_layers(9));
  const Eigen::MatrixXf x = random_inputs(168, 64, 10);
  Eigen::MatrixXf batch;
  mlp.forward_batch(x, batch);
  EXPECT_EQ(batch, forward_each(mlp, x));
}

TEST(CpuKernels, Avx2GradientsAgreeWithGeneric) {
  SKIP_WITHOUT_AVX2_FMA();
  const std::vector<TrainableLayer<float>> layers = trainable_layers<float>(reference_layers(11));
  // A batch of 32 frames taken from a taller matrix: an outer stride other than
  // the row count, as an Eigen::Ref may carry.
  const Eigen::MatrixXf tall = random_inputs(170, 32, 12);
  const Eigen::Ref<const Eigen::MatrixXf> x = tall.topRows(168);
  std::vector<int> labels(32);
  for (std::size_t j = 0; j < labels.size(); ++j) labels[j] = static_cast<int>(j % 3);

  auto run = [&](CpuKernels kernels, std::vector<TrainableLayer<float>>& gradients, long& correct) {
    const ScopedKernels use(kernels);
    Backprop<float> backprop;
    return backprop.loss_and_gradients(layers, x, labels, gradients, &correct);
  };
  std::vector<TrainableLayer<float>> generic;
  std::vector<TrainableLayer<float>> fast;
  long generic_correct = 0;
  long fast_correct = 0;
  const float generic_loss = run(CpuKernels::Generic, generic, generic_correct);
  const float fast_loss = run(CpuKernels::Avx2Fma, fast, fast_correct);

  EXPECT_NEAR(fast_loss, generic_loss, 1e-5f * generic_loss);
  EXPECT_EQ(fast_correct, generic_correct);
  ASSERT_EQ(fast.size(), generic.size());
  for (std::size_t k = 0; k < generic.size(); ++k) {
    EXPECT_LT(relative_difference(fast[k].weights, generic[k].weights), 1e-5) << "layer " << k << " weights";
    EXPECT_LT(relative_difference(fast[k].bias, generic[k].bias), 1e-5) << "layer " << k << " bias";
  }
}
