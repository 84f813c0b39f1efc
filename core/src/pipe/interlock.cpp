// The interlock (interlock.hpp): finger flexion from positions, the verdict,
// and the veto applied to the classifier's probabilities.

#include "handloco/pipe/interlock.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "handloco/hand/bone_angles.hpp"
#include "handloco/hand/finger_chains.hpp"

namespace handloco {

namespace {

constexpr double kDegreesPerRadian = 57.29577951308232;

void check_threshold(double value, const char* name) {
  if (!std::isfinite(value) || value < 0.0 || value > 360.0) {
    throw std::invalid_argument(std::string("interlock.") + name + " must be within 0 and 360 degrees, got " +
                                std::to_string(value));
  }
}

}  // namespace

void InterlockParams::validate() const {
  check_threshold(fist_min_flexion_deg, "fist_min_flexion_deg");
  check_threshold(fist_min_middle_joint_deg, "fist_min_middle_joint_deg");
  check_threshold(pointing_index_max_flexion_deg, "pointing_index_max_flexion_deg");
  check_threshold(pointing_others_min_flexion_deg, "pointing_others_min_flexion_deg");
  if (!std::isfinite(pointing_others_min_knuckle_deg) || pointing_others_min_knuckle_deg < -180.0 ||
      pointing_others_min_knuckle_deg > 180.0) {
    throw std::invalid_argument("interlock.pointing_others_min_knuckle_deg must be within -180 and 180 degrees, got " +
                                std::to_string(pointing_others_min_knuckle_deg));
  }
  check_threshold(pointing_others_min_middle_joint_deg, "pointing_others_min_middle_joint_deg");
  if (!std::isfinite(dwell_ms) || dwell_ms < 0.0) {
    throw std::invalid_argument("interlock.dwell_ms must be finite and >= 0, got " + std::to_string(dwell_ms));
  }
}

std::optional<FingerFlexion> long_finger_flexion(const HandFrame& frame) {
  FingerFlexion flexion;
  // The knuckle's hinge axis, from positions alone: across the knuckles, index to little,
  // turned so that flexion toward the palm is positive on either hand (a left hand is a
  // mirror image, which turns a signed angle's sense).
  const std::optional<Eigen::Vector3d> across = bone_direction(frame[Joint::IndexProximal], frame[Joint::LittleProximal]);
  if (!across) return std::nullopt;
  const Eigen::Vector3d hinge = frame.hand == Hand::Right ? Eigen::Vector3d(-*across) : *across;
  // The plane through the wrist and the index and little knuckles; a hand with every valid
  // joint in it (within 0.1 mm) is a 2-D source's.
  const std::optional<Eigen::Vector3d> to_index = bone_direction(frame[Joint::Wrist], frame[Joint::IndexProximal]);
  if (!to_index) return std::nullopt;
  const Eigen::Vector3d normal = to_index->cross(*across);
  if (normal.norm() > 1e-6) {
    const Eigen::Vector3d n = normal.normalized();
    const Eigen::Vector3d wrist = frame[Joint::Wrist].position.cast<double>();
    flexion.planar = std::all_of(frame.joints.begin(), frame.joints.end(), [&](const JointPose& j) {
      return !j.position_valid() || std::abs(n.dot(j.position.cast<double>() - wrist)) < 1e-4;
    });
  }
  for (std::size_t finger = 0; finger < flexion.whole.size(); ++finger) {
    const std::array<Joint, 4>& chain = kFingerChains[finger + 1];  // the long fingers, past the thumb
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    Joint from = Joint::Wrist;
    double total = 0.0;
    for (std::size_t k = 0; k < chain.size(); ++k) {
      // nullopt: a joint not valid, or coincident joints (or NaN): no direction.
      const std::optional<Eigen::Vector3d> direction = bone_direction(frame[from], frame[chain[k]]);
      if (!direction) return std::nullopt;
      if (k > 0) {
        const double angle = bend_angle(previous, *direction);
        total += angle;
        // k == 1: wrist -> proximal against proximal -> intermediate (the knuckle);
        // k == 2: the segment proximal -> intermediate against intermediate -> distal.
        // The knuckle in the plane the finger flexes in: the palm's fan (the wrist-to-knuckle
        // lines splay up to 25 degrees) and abduction are sideways, and no flexion.
        if (k == 1) {
          flexion.knuckle[finger] = static_cast<float>(bend_angle_about(previous, *direction, hinge) * kDegreesPerRadian);
        }
        if (k == 2) flexion.middle_joint[finger] = static_cast<float>(angle * kDegreesPerRadian);
      }
      previous = *direction;
      from = chain[k];
    }
    flexion.whole[finger] = static_cast<float>(total * kDegreesPerRadian);
  }
  return flexion;
}

InterlockVerdict interlock_verdict(const FingerFlexion& flexion, const InterlockParams& params) {
  InterlockVerdict verdict;
  for (std::size_t i = 0; i < flexion.whole.size(); ++i) {
    verdict.fist = verdict.fist && flexion.whole[i] >= params.fist_min_flexion_deg &&
                   flexion.middle_joint[i] >= params.fist_min_middle_joint_deg;
  }
  verdict.pointing = flexion.whole[0] <= params.pointing_index_max_flexion_deg;
  for (std::size_t i = 1; i < flexion.whole.size(); ++i) {
    const bool folded = flexion.planar || (flexion.knuckle[i] >= params.pointing_others_min_knuckle_deg &&
                                           flexion.middle_joint[i] >= params.pointing_others_min_middle_joint_deg);
    verdict.pointing = verdict.pointing && flexion.whole[i] >= params.pointing_others_min_flexion_deg && folded;
  }
  return verdict;
}

InterlockVerdict interlock_verdict(const HandFrame& frame, const InterlockParams& params) {
  const std::optional<FingerFlexion> flexion = long_finger_flexion(frame);
  if (!flexion) return InterlockVerdict{false, false};
  return interlock_verdict(*flexion, params);
}

bool SteadyVerdict::step(Run& run, bool shown, double dt_ms) const {
  if (!shown) {
    run = Run{};
    return false;
  }
  run.ms = run.frames == 0 ? 0.0 : run.ms + dt_ms;
  ++run.frames;
  return dwell_ms_ <= 0.0 || (run.ms >= dwell_ms_ && run.frames >= 2);
}

InterlockVerdict SteadyVerdict::update(std::int64_t t_ns, bool usable, const InterlockVerdict& frame) {
  const double dt_ms = last_t_ns_ ? std::max(0.0, static_cast<double>(t_ns - *last_t_ns_) * 1e-6) : 0.0;
  last_t_ns_ = t_ns;
  if (!usable || dt_ms > max_frame_gap_ms_) {
    fist_ = Run{};
    pointing_ = Run{};
    if (!usable) return InterlockVerdict{false, false};
  }
  InterlockVerdict steady;
  steady.fist = step(fist_, frame.fist, dt_ms);
  steady.pointing = step(pointing_, frame.pointing, dt_ms);
  return steady;
}

Mode hold_onset(Mode decided, Mode applied, const InterlockVerdict& verdict) {
  if (decided == Mode::Fixed || decided == applied) return decided;
  return (decided == Mode::Translation ? verdict.fist : verdict.pointing) ? decided : Mode::Fixed;
}

void apply_interlock(const InterlockVerdict& verdict, int fist, int pointing, int unknown,
                     std::span<float> probabilities) {
  const auto veto = [&](int motion) {
    float& still = probabilities[static_cast<std::size_t>(unknown)];
    // Clamped: two float shares of 1 can add up to a rounding error above it.
    still = std::min(1.0f, still + probabilities[static_cast<std::size_t>(motion)]);
    probabilities[static_cast<std::size_t>(motion)] = 0.0f;
  };
  if (!verdict.fist) veto(fist);
  if (!verdict.pointing) veto(pointing);
}

}  // namespace handloco
