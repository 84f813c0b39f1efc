// Property tests: randomised long sessions through the whole pipe (classifier,
// gesture filter, smoothing, locomotion, comfort) with noise, dropouts, NaN
// and Inf joints, a wandering (sometimes missing or broken) head and
// timestamps that repeat, jump forward and step back. In every frame:
//   - the view is finite and its orientation unit;
//   - with comfort on, no cap is exceeded: the pivot's displacement is at most
//     max_linear_speed * dt, the turn at most max_angular_speed * dt, and the
//     pivot velocity changes by at most max_linear_acceleration * dt, where dt
//     is the frame interval clamped to [0, max_frame_gap] (what the pipe uses);
//   - fixed never drifts: in Fixed the view comes to rest (at once without
//     comfort, within the deceleration time with it) and is then bit-exactly
//     still for as long as Fixed lasts.
// 1,200,000 frames over 12 seeds and 6 configurations (120,000 under a
// sanitizer, where each frame costs ~10x: __SANITIZE_ADDRESS__).

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "core/gesture_sequences.hpp"
#include "core/test_hands.hpp"
#include "handloco/pipe/config.hpp"
#include "handloco/pipe/pipeline.hpp"

namespace handloco {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr int kFramesPerSeed = 10'000;
#else
constexpr int kFramesPerSeed = 100'000;
#endif
constexpr int kSeeds = 12;

using Eigen::Quaterniond;
using Eigen::Vector3d;

bool bit_equal(const Pose& a, const Pose& b) {
  return std::memcmp(a.position.data(), b.position.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(a.orientation.coeffs().data(), b.orientation.coeffs().data(), 4 * sizeof(double)) == 0;
}

// The configurations the seeds cycle through: the defaults and the options
// that change how the view moves.
PipelineParams configuration(int which) {
  PipelineParams p = test::hand_built_config();  // fists engage with the hand-built model
  switch (which % 6) {
    case 0: break;  // recommended
    case 1:
      p.hand = HandChoice::either();
      p.locomotion.rotation_axes = RotationAxes::Yaw;
      break;
    case 2:
      p.comfort.decelerate_on_stop = false;
      p.locomotion.rotation_axes = RotationAxes::YawPitch;
      p.locomotion.level_horizon = true;
      break;
    case 3:
      p.locomotion.speed_gain.enabled = true;
      p.locomotion.translation_gain = 3.0;
      p.locomotion.rotation_gain = 2.0;
      p.locomotion.direction = Direction::WorldFollowsHand;
      break;
    case 4:
      p.comfort.enabled = false;  // without caps, fixed must be still at once
      p.locomotion.rotation_frame = RotationFrame::Reference;
      break;
    case 5:
      p.filter.enabled = false;  // the raw argmax, everything else on
      p.smoothing.enabled = false;
      p.hand = HandChoice::either();
      break;
  }
  return p;
}

// A random hand stream: gesture holds of random length, a wrist that drifts
// and sometimes lunges (faster than any cap), joint noise, and corruption.
class Session {
 public:
  explicit Session(unsigned seed) : rng_(seed) {}

  // The next frame of one hand; `t_ns` as the caller's clock says.
  HandFrame next(Hand hand, std::int64_t t_ns) {
    Stream& s = streams_[static_cast<std::size_t>(hand)];
    if (s.hold-- <= 0) {
      s.pose = static_cast<test::StickPose>(pick(3));
      s.hold = 1 + pick(150);
      s.lunge = uniform() < 0.15;
      s.velocity = Vector3d(normal(), normal(), normal()) * (s.lunge ? 2.0 : 0.2);
      s.spin = Vector3d(normal(), normal(), normal()) * (s.lunge ? 6.0 : 0.6);  // rad/s
    }
    constexpr double dt = 1.0 / 72.0;
    s.wrist.position += s.velocity * dt + Vector3d(normal(), normal(), normal()) * 0.001;
    s.wrist.position = s.wrist.position.cwiseMax(Vector3d(-1, 0, -1.5)).cwiseMin(Vector3d(1, 2, 0.5));
    s.wrist.orientation = (s.wrist.orientation * Quaterniond(Eigen::AngleAxisd(s.spin.norm() * dt,
                                                                               s.spin.normalized())))
                              .normalized();
    HandFrame f = test::stick_hand(s.pose, s.wrist, t_ns, hand);
    // Tip noise decides the classifier's mood; a few mm of it.
    for (Joint j : {Joint::IndexTip, Joint::MiddleTip, Joint::Wrist}) {
      f[j].position += Eigen::Vector3f(static_cast<float>(normal() * 0.003), static_cast<float>(normal() * 0.003),
                                       static_cast<float>(normal() * 0.003));
    }
    corrupt(f);
    return f;
  }

  // A head that wanders, and is sometimes missing or broken.
  const Pose* head() {
    head_.position += Vector3d(normal(), normal(), normal()) * 0.002;
    head_.orientation = (head_.orientation * Quaterniond(1, normal() * 0.01, normal() * 0.01, normal() * 0.002)).normalized();
    const double u = uniform();
    if (u < 0.02) return nullptr;
    if (u < 0.025) {
      broken_head_ = head_;
      broken_head_.position.x() = std::numeric_limits<double>::quiet_NaN();
      return &broken_head_;
    }
    return &head_;
  }

  // The clock: mostly 72 Hz; sometimes a repeat, a forward jump or a step back.
  std::int64_t tick(std::int64_t t) {
    const double u = uniform();
    if (u < 0.01) return t;                                           // repeated
    if (u < 0.015) return t + static_cast<std::int64_t>(1e9 * (0.05 + 3 * uniform()));  // jump
    if (u < 0.017) return t - 20'000'000;                             // backwards
    return t + 13'888'889;
  }

  double uniform() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_); }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  double normal() { return std::normal_distribution<double>(0.0, 1.0)(rng_); }

 private:
  void corrupt(HandFrame& f) {
    const double u = uniform();
    if (dropout_ > 0) {
      --dropout_;
      f.active = false;
      return;
    }
    if (u < 0.003) dropout_ = 1 + pick(60);  // up to ~0.8 s of inactive frames
    if (u < 0.01) {
      // NaN or Inf somewhere: a position, an orientation, maybe the wrist itself.
      const float bad = uniform() < 0.5 ? std::numeric_limits<float>::quiet_NaN() : std::numeric_limits<float>::infinity();
      JointPose& j = f.joints[static_cast<std::size_t>(pick(static_cast<int>(kJointCount)))];
      if (uniform() < 0.5) {
        j.position[pick(3)] = bad;
      } else {
        j.orientation.coeffs()[pick(4)] = bad;
      }
      if (uniform() < 0.3) f[Joint::Wrist].position.y() = bad;
    } else if (u < 0.012) {
      f[Joint::IndexTip].flags = 0;  // a joint the features need goes invalid
    }
  }

  struct Stream {
    test::StickPose pose = test::StickPose::Flat;
    int hold = 0;
    bool lunge = false;
    Vector3d velocity = Vector3d::Zero();
    Vector3d spin = Vector3d::UnitY();
    Pose wrist{Vector3d(0.1, 1.1, -0.3), Quaterniond::Identity()};
  };
  std::mt19937 rng_;
  std::array<Stream, 2> streams_;
  Pose head_{Vector3d(0, 1.6, 0), Quaterniond::Identity()};
  Pose broken_head_;
  int dropout_ = 0;
};

struct Checked {
  std::size_t frames = 0;
  std::size_t engaged = 0;
  std::size_t limited = 0;
  std::size_t fixed_rest = 0;
};

void run_session(unsigned seed, const PipelineParams& params, Checked& checked) {
  Pipeline pipe(test::hand_built_model(), "hand-built", params, Pose{Vector3d(1, 0, -2), Quaterniond::Identity()});
  Session session(seed);
  const ComfortParams& caps = params.comfort;
  const double gap_s = params.timing.max_frame_gap_ms * 1e-3;
  const double coast_s = caps.max_linear_speed_mps / caps.max_linear_acceleration_mps2;
  const bool two_hands = params.hand.is_either();

  std::int64_t t = 0;
  std::optional<std::int64_t> previous_t;
  Pose previous = pipe.last().view;
  Vector3d previous_velocity = Vector3d::Zero();
  std::optional<Pose> rest;         // the pose Fixed came to rest at
  double fixed_for_s = 0.0;         // time in Fixed since the last mode
  for (int i = 0; i < kFramesPerSeed; ++i) {
    t = session.tick(t);
    const Pose* head = session.head();
    const HandFrame right = session.next(Hand::Right, t);
    const StepResult* r;
    if (two_hands) {
      const HandFrame left = session.next(Hand::Left, t);
      r = &pipe.step(&left, &right, head);
    } else {
      r = &pipe.step(right, head);
    }
    const Pose& v = r->view;
    ++checked.frames;
    ASSERT_TRUE(v.position.allFinite()) << "seed " << seed << " frame " << i;
    ASSERT_TRUE(v.orientation.coeffs().allFinite()) << "seed " << seed << " frame " << i;
    ASSERT_NEAR(v.orientation.norm(), 1.0, 1e-9) << "seed " << seed << " frame " << i;

    const double raw_dt = previous_t ? static_cast<double>(t - *previous_t) * 1e-9 : 0.0;
    const double dt = std::clamp(raw_dt, 0.0, gap_s);
    previous_t = t;
    if (r->mode != Mode::Fixed) ++checked.engaged;
    if (r->comfort_limited) ++checked.limited;

    if (caps.enabled) {
      // The pivot's motion, measured from the two displayed views at this frame's pivot.
      const Vector3d& p = r->pivot;
      const Vector3d moved = (v.position + v.orientation * p) - (previous.position + previous.orientation * p);
      const double turned = v.orientation.angularDistance(previous.orientation);
      ASSERT_LE(moved.norm(), caps.max_linear_speed_mps * dt + 1e-9) << "seed " << seed << " frame " << i;
      ASSERT_LE(turned, caps.max_angular_speed_dps * std::numbers::pi / 180.0 * dt + 1e-9)
          << "seed " << seed << " frame " << i;
      if (dt > 0.0) {
        const Vector3d velocity = moved / dt;
        const bool stop_allowed = !caps.decelerate_on_stop && r->mode == Mode::Fixed;
        if (!stop_allowed) {
          ASSERT_LE((velocity - previous_velocity).norm(), caps.max_linear_acceleration_mps2 * dt + 1e-6)
              << "seed " << seed << " frame " << i;
        }
        previous_velocity = velocity;
      }
    }

    // Fixed never drifts.
    if (r->mode == Mode::Fixed) {
      fixed_for_s += dt;  // the clamped clock the pipe integrates with
      if (rest) {
        ASSERT_TRUE(bit_equal(v, *rest)) << "seed " << seed << " frame " << i << ": fixed drifted";
        ++checked.fixed_rest;
      } else if (bit_equal(v, previous)) {
        if (dt > 0.0) rest = v;  // time passed and nothing moved: at rest (a repeated timestamp proves nothing)
      } else {
        // Still coming to rest: only the comfort stage's deceleration may move it, and only briefly.
        ASSERT_TRUE(caps.enabled && caps.decelerate_on_stop) << "seed " << seed << " frame " << i;
        ASSERT_LE(fixed_for_s, coast_s + gap_s + 1e-9) << "seed " << seed << " frame " << i;
      }
    } else {
      rest.reset();
      fixed_for_s = 0.0;
    }
    previous = v;
  }
}

TEST(LocomotionProperties, LongRandomSessionsStayFiniteWithinCapsAndFixedNeverDrifts) {
  Checked checked;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    run_session(static_cast<unsigned>(seed), configuration(seed), checked);
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(checked.frames, static_cast<std::size_t>(kSeeds) * kFramesPerSeed);
  // The sessions did exercise what they check.
  EXPECT_GT(checked.engaged, checked.frames / 10);
  EXPECT_GT(checked.limited, checked.frames / 1000);
  EXPECT_GT(checked.fixed_rest, checked.frames / 10);
  RecordProperty("frames", std::to_string(checked.frames));
  RecordProperty("engaged_frames", std::to_string(checked.engaged));
  RecordProperty("comfort_limited_frames", std::to_string(checked.limited));
}

}  // namespace
}  // namespace handloco
