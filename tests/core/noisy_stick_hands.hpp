#pragma once
// Labelled stick hands with variation, for training tests, CLI fixtures and the
// benchmarks (no synthesizer needed): test_hands.hpp's stick geometry with each
// finger's curl drawn separately, a random wrist pose in the room, both hands,
// and tracker-like jitter on every joint position and orientation.
//
// Labels follow one rule on the drawn curls (a finger is extended below curl
// 0.5): fist = no long finger extended; pointing = the index alone; unknown =
// any other pattern (flat, V, three, horns, ...). Extended fingers draw their
// curl from [0, 0.35], curled ones from [0.65, 1]: a fingertip margin of about
// 3 cm between the classes, which jitter and few examples still blur.

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "handloco/io/capture.hpp"
#include "handloco/hand/hand_frame.hpp"

namespace handloco::test {

// mt19937_64 with our own uniform mapping: the same rows on every standard library.
class FixtureRandom {
 public:
  explicit FixtureRandom(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  float uniform(float lo, float hi) { return lo + (hi - lo) * static_cast<float>(uniform()); }
  int below(int n) { return static_cast<int>(uniform() * n); }

 private:
  std::mt19937_64 engine_;
};

struct StickHandVariation {
  float position_jitter = 0.003f;     // metres, uniform per axis per joint
  float orientation_jitter_deg = 4;   // uniform angle about a random axis, per joint
};

// A uniformly random rotation (Shoemake's method).
inline Eigen::Quaternionf random_rotation(FixtureRandom& random) {
  const double u1 = random.uniform(), u2 = random.uniform(), u3 = random.uniform();
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1), two_pi = 6.283185307179586;
  return Eigen::Quaternionf(static_cast<float>(a * std::sin(two_pi * u2)), static_cast<float>(a * std::cos(two_pi * u2)),
                            static_cast<float>(b * std::sin(two_pi * u3)), static_cast<float>(b * std::cos(two_pi * u3)));
}

inline Eigen::Quaternionf small_rotation(FixtureRandom& random, float max_deg) {
  Eigen::Vector3f axis(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
  if (axis.norm() < 1e-3f) axis = Eigen::Vector3f::UnitZ();
  const float angle = random.uniform(0, max_deg) * 3.14159265f / 180.0f;
  return Eigen::Quaternionf(Eigen::AngleAxisf(angle, axis.normalized()));
}

// One hand with the given curl per long finger (index, middle, ring, little;
// 0 extended .. 1 curled), placed at a random pose.
inline HandFrame curled_stick_hand(const std::array<float, 4>& curl, Hand hand, std::int64_t t_ns,
                                   FixtureRandom& random, const StickHandVariation& variation = {}) {
  HandFrame frame;
  frame.t_ns = t_ns;
  frame.hand = hand;
  frame.active = true;
  const Eigen::Quaternionf wrist_q = random_rotation(random);
  const Eigen::Vector3f wrist_p(random.uniform(-0.4f, 0.4f), random.uniform(0.8f, 1.5f), random.uniform(-0.6f, -0.2f));
  const auto place = [&](Joint joint, Eigen::Vector3f local) {
    if (hand == Hand::Left) local.x() = -local.x();
    const Eigen::Vector3f jitter(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
    JointPose& j = frame[joint];
    j.position = wrist_q * local + wrist_p + variation.position_jitter * jitter;
    j.orientation = (wrist_q * small_rotation(random, variation.orientation_jitter_deg)).normalized();
    j.radius = 0.008f;
    j.flags = location_flags::kAll;
  };
  place(Joint::Wrist, {0, 0, 0});
  frame[Joint::Wrist].position = wrist_p;  // the wrist defines the frame: keep it exact
  frame[Joint::Wrist].orientation = wrist_q;
  place(Joint::Palm, {0, 0, -0.05f});
  const std::array<Joint, 4> metacarpals{Joint::IndexMetacarpal, Joint::MiddleMetacarpal, Joint::RingMetacarpal,
                                         Joint::LittleMetacarpal};
  for (int f = 0; f < 4; ++f) {
    const float x = -0.02f + 0.02f * static_cast<float>(f), c = curl[static_cast<std::size_t>(f)];
    const auto at = [&](int k) { return static_cast<Joint>(static_cast<int>(metacarpals[static_cast<std::size_t>(f)]) + k); };
    const auto blend = [c](Eigen::Vector3f extended, Eigen::Vector3f curled) { return extended + c * (curled - extended); };
    place(at(0), {x, 0, -0.03f});
    place(at(1), {x, 0, -0.09f});
    place(at(2), blend({x, 0, -0.13f}, {x, -0.03f, -0.10f}));
    place(at(3), blend({x, 0, -0.155f}, {x, -0.035f, -0.075f}));
    place(at(4), blend({x, 0, -0.175f}, {x, -0.02f, -0.07f}));
  }
  const float t = random.uniform(0, 1);  // thumb: tucked .. out
  place(Joint::ThumbMetacarpal, {-0.025f, -0.01f, -0.02f});
  place(Joint::ThumbProximal, {-0.04f - 0.01f * t, -0.02f + 0.01f * t, -0.05f});
  place(Joint::ThumbDistal, {-0.03f - 0.03f * t, -0.03f + 0.02f * t, -0.07f});
  place(Joint::ThumbTip, {-0.02f - 0.05f * t, -0.035f + 0.03f * t, -0.085f});
  return frame;
}

// The label the rule gives a pattern of extended fingers (bit f: finger f extended).
inline std::string stick_label(unsigned extended) {
  return extended == 0 ? "fist" : extended == 1 ? "pointing" : "unknown";
}

// `per_class` rows of each of fist, pointing, unknown, in random order, hands
// alternating, t_ns 10 ms apart.
inline std::vector<CaptureRow> noisy_stick_rows(std::size_t per_class, std::uint64_t seed,
                                                const StickHandVariation& variation = {}) {
  FixtureRandom random(seed);
  std::vector<unsigned> patterns;
  for (std::size_t i = 0; i < per_class; ++i) {
    patterns.push_back(0);
    patterns.push_back(1);
    patterns.push_back(2 + static_cast<unsigned>(random.below(14)));  // any pattern but none / index alone
  }
  for (std::size_t i = patterns.size(); i > 1; --i) {
    std::swap(patterns[i - 1], patterns[static_cast<std::size_t>(random.below(static_cast<int>(i)))]);
  }
  std::vector<CaptureRow> rows;
  rows.reserve(patterns.size());
  for (std::size_t i = 0; i < patterns.size(); ++i) {
    std::array<float, 4> curl{};
    for (int f = 0; f < 4; ++f) {
      const bool extended = ((patterns[i] >> f) & 1u) != 0;
      curl[static_cast<std::size_t>(f)] = extended ? random.uniform(0.0f, 0.35f) : random.uniform(0.65f, 1.0f);
    }
    CaptureRow row;
    row.frame = curled_stick_hand(curl, i % 2 == 0 ? Hand::Right : Hand::Left,
                                  static_cast<std::int64_t>(i) * 10'000'000LL, random, variation);
    row.label = stick_label(patterns[i]);
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace handloco::test
