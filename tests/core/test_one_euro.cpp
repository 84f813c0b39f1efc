// The One Euro filter (Casiez et al., CHI 2012): the equations on hand-worked
// values, its adaptivity, the quaternion version on the geodesic, and the
// residual jitter of a noisy stick-hand fist through the pipe, smoothed vs raw.

#include "handloco/pipe/one_euro.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "core/gesture_sequences.hpp"
#include "core/test_hands.hpp"
#include "handloco/pipe/pipeline.hpp"

namespace handloco {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDt = 1.0 / 72.0;

TEST(OneEuro, AlphaIsTheFirstOrderLowPassCoefficient) {
  // tau = 1 / (2 pi fc); fc = 1/(2 pi) Hz gives tau = 1 s, so dt = 1 s: alpha = 1 / (1 + 1) = 0.5.
  EXPECT_DOUBLE_EQ(one_euro_alpha(1.0 / (2.0 * kPi), 1.0), 0.5);
  // 1 Hz at 72 Hz: tau = 0.159155 s, alpha = 1 / (1 + 0.159155 * 72) = 0.080262.
  EXPECT_NEAR(one_euro_alpha(1.0, kDt), 0.0802620, 1e-6);
}

TEST(OneEuro, FirstSamplePassesThenTheLowPassStep) {
  OneEuroVector3 f({1.0, 0.0, 1.0});  // beta 0: a plain low-pass at 1 Hz
  EXPECT_EQ(f.filter({1, 2, 3}, kDt), Eigen::Vector3d(1, 2, 3));
  const double a = one_euro_alpha(1.0, kDt);
  const Eigen::Vector3d out = f.filter({2, 2, 3}, kDt);
  EXPECT_DOUBLE_EQ(out.x(), 1.0 + a * 1.0);
  EXPECT_DOUBLE_EQ(out.y(), 2.0);
}

TEST(OneEuro, ConstantInputIsExactlyConstant) {
  OneEuroVector3 f({1.0, 10.0, 1.0});
  const Eigen::Vector3d x(0.123456789, -1.5, 2.25);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(f.filter(x, kDt), x);
}

TEST(OneEuro, RepeatedOrBackwardsTimeChangesNothing) {
  OneEuroVector3 f({1.0, 0.0, 1.0});
  f.filter({0, 0, 0}, kDt);
  const Eigen::Vector3d held = f.filter({1, 0, 0}, kDt);
  EXPECT_EQ(f.filter({5, 5, 5}, 0.0), held);
  EXPECT_EQ(f.filter({5, 5, 5}, -0.1), held);
  f.reset();
  EXPECT_EQ(f.filter({5, 5, 5}, kDt), Eigen::Vector3d(5, 5, 5));  // reset: the next sample passes
}

TEST(OneEuro, StillNoiseIsSmoothedAndSpeedCutsTheLag) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.002);
  // Still hand, 2 mm noise: the 1 Hz low-pass keeps about sqrt(a / (2 - a)) = 0.2 of it.
  OneEuroVector3 f({1.0, 20.0, 1.0});
  double in_sq = 0.0, out_sq = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d x(noise(rng), noise(rng), noise(rng));
    const Eigen::Vector3d y = f.filter(x, kDt);
    if (i > 100) {
      in_sq += x.squaredNorm();
      out_sq += y.squaredNorm();
    }
  }
  EXPECT_LT(std::sqrt(out_sq / in_sq), 0.35);
  // A 1 m/s ramp: with beta = 0 the lag is v * tau = 0.16 m; beta = 20 Hz per m/s
  // raises the cutoff to ~21 Hz, so the lag drops below 1 cm.
  for (double beta : {0.0, 20.0}) {
    OneEuroVector3 g({1.0, beta, 1.0});
    Eigen::Vector3d y;
    for (int i = 0; i < 400; ++i) y = g.filter({i * kDt, 0, 0}, kDt);
    const double lag = 399 * kDt - y.x();
    if (beta == 0.0) {
      EXPECT_NEAR(lag, 1.0 / (2 * kPi), 0.02);  // v * tau
    } else {
      EXPECT_LT(lag, 0.01);
    }
  }
}

TEST(QuaternionMaps, LogExpRoundTrip) {
  for (const Eigen::Vector3d& r : {Eigen::Vector3d(0.3, -0.2, 1.1), Eigen::Vector3d(1e-10, 0, 0),
                                   Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 3.1, 0)}) {
    const Eigen::Quaterniond q = quaternion_exp(r);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    EXPECT_LT((quaternion_log(q) - r).norm(), 1e-12) << r.transpose();
  }
  // The shortest arc: -q gives the same rotation vector.
  const Eigen::Quaterniond q = quaternion_exp({0.4, 0.1, -0.3});
  EXPECT_LT((quaternion_log(Eigen::Quaterniond(-q.coeffs())) - Eigen::Vector3d(0.4, 0.1, -0.3)).norm(), 1e-12);
}

TEST(OneEuroQuaternion, BetaZeroIsASlerpByAlpha) {
  OneEuroQuaternion f({1.0, 0.0, 1.0});
  const Eigen::Quaterniond a(Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 2, 0).normalized()));
  const Eigen::Quaterniond b(Eigen::AngleAxisd(1.0, Eigen::Vector3d(0, 1, 1).normalized()));
  f.filter(a, kDt);
  const Eigen::Quaterniond out = f.filter(b, kDt);
  const Eigen::Quaterniond expected = a.slerp(one_euro_alpha(1.0, kDt), b);
  EXPECT_LT(out.angularDistance(expected), 1e-12);
}

TEST(OneEuroQuaternion, TheOtherHemisphereIsTheSameRotation) {
  // Tracking may hand over q and then -q: the output must not move.
  OneEuroQuaternion f({1.0, 5.0, 1.0});
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()));
  f.filter(q, kDt);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Quaterniond& out = f.filter(i % 2 ? Eigen::Quaterniond(-q.coeffs()) : q, kDt);
    ASSERT_LT(out.angularDistance(q), 1e-12);
    ASSERT_NEAR(out.norm(), 1.0, 1e-12);
  }
}

TEST(OneEuroQuaternion, RotationNoiseIsSmoothed) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.01);  // ~0.6 degrees per axis
  OneEuroQuaternion f({1.0, 1.0, 1.0});
  const Eigen::Quaterniond truth(Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 1, 0).normalized()));
  double in_sq = 0.0, out_sq = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Quaterniond x = truth * quaternion_exp({noise(rng), noise(rng), noise(rng)});
    const Eigen::Quaterniond& y = f.filter(x, kDt);
    if (i > 100) {
      in_sq += std::pow(x.angularDistance(truth), 2);
      out_sq += std::pow(y.angularDistance(truth), 2);
    }
  }
  EXPECT_LT(std::sqrt(out_sq / in_sq), 0.35);
}

TEST(PoseSmoother, DisabledPassesTheRawPose) {
  PoseSmoother s;  // disabled
  Pose p;
  p.position = {1, 2, 3};
  EXPECT_EQ(s.filter(p, kDt).position, p.position);
  p.position = {4, 5, 6};
  EXPECT_EQ(s.filter(p, kDt).position, p.position);
}

// ---------------------------------------------------------------- jitter through the pipe

struct Jitter {
  double still_rms_mm;     // view position around its mean while the hand is still
  double moving_rms_mm;    // RMS second difference of the view position while it moves
  double moving_lag_mm;    // how far the view trails the hand's true path at the end
};

// A fist held still for 2 s, then moving +X at 0.2 m/s for 2 s; joint noise
// 1.5 mm, wrist noise 1 mm (test::add_noise), 72 Hz.
Jitter jitter_of(bool smoothing) {
  PipelineParams p;  // bare pipe: argmax mode, no comfort
  p.smoothing.enabled = smoothing;
  p.smoothing.position = {1.0, 20.0, 1.0};
  p.smoothing.orientation = {1.0, 1.0, 1.0};
  Pipeline pipe(test::hand_built_model(), "hand-built", p);
  std::mt19937 rng(11);
  const int still = 144, moving = 144;
  std::vector<Eigen::Vector3d> views;
  for (int i = 0; i < still + moving; ++i) {
    Pose wrist;
    wrist.position = {0.1 + (i < still ? 0.0 : 0.2 * (i - still) * kDt), 1.1, -0.3};
    HandFrame frame = test::stick_hand(test::StickPose::Fist, wrist, static_cast<std::int64_t>(i * kDt * 1e9));
    test::add_noise(frame, 0.0015, 0.001, rng);
    const StepResult& r = pipe.step(frame);
    EXPECT_EQ(r.mode, Mode::Translation) << i;
    views.push_back(r.view.position);
  }
  Jitter j{};
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i = 36; i < still; ++i) mean += views[static_cast<std::size_t>(i)];
  mean /= still - 36;
  double sq = 0.0;
  for (int i = 36; i < still; ++i) sq += (views[static_cast<std::size_t>(i)] - mean).squaredNorm();
  j.still_rms_mm = std::sqrt(sq / (still - 36)) * 1e3;
  sq = 0.0;
  for (int i = still + 36; i < still + moving; ++i) {
    const auto k = static_cast<std::size_t>(i);
    sq += (views[k] - 2.0 * views[k - 1] + views[k - 2]).squaredNorm();
  }
  j.moving_rms_mm = std::sqrt(sq / (moving - 36)) * 1e3;
  // The view started where the first (noisy) wrist was: compare displacements.
  const double truth = 0.2 * (moving - 1) * kDt;
  j.moving_lag_mm = (truth - (views.back().x() - mean.x())) * 1e3;
  return j;
}

TEST(OneEuroInThePipe, ResidualJitterInTranslationIsFarBelowRaw) {
  const Jitter raw = jitter_of(false);
  const Jitter smooth = jitter_of(true);
  std::cout << "[ jitter   ] noisy stick fist, 72 Hz, joint noise 1.5 mm, wrist noise 1 mm\n"
            << "[ jitter   ] still hand: view RMS " << raw.still_rms_mm << " mm raw, " << smooth.still_rms_mm
            << " mm smoothed\n"
            << "[ jitter   ] 0.2 m/s: RMS second difference " << raw.moving_rms_mm << " mm raw, "
            << smooth.moving_rms_mm << " mm smoothed; lag " << raw.moving_lag_mm << " mm raw, "
            << smooth.moving_lag_mm << " mm smoothed\n";
  RecordProperty("still_rms_mm_raw", std::to_string(raw.still_rms_mm));
  RecordProperty("still_rms_mm_smoothed", std::to_string(smooth.still_rms_mm));
  RecordProperty("moving_rms_mm_raw", std::to_string(raw.moving_rms_mm));
  RecordProperty("moving_rms_mm_smoothed", std::to_string(smooth.moving_rms_mm));
  EXPECT_GT(raw.still_rms_mm, 0.5);  // the fixture is noisy (about 1 mm per axis)
  EXPECT_LT(smooth.still_rms_mm, 0.4 * raw.still_rms_mm);
  EXPECT_LT(smooth.moving_rms_mm, 0.4 * raw.moving_rms_mm);
  EXPECT_LT(std::abs(smooth.moving_lag_mm), 15.0);  // and the view keeps up with a moving hand
}

}  // namespace
}  // namespace handloco
