// The locomotion equations; see locomotion.hpp and docs/locomotion.md for the
// frames and the derivation.

#include "handloco/pipe/locomotion.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numbers>
#include <stdexcept>

#include "handloco/pipe/one_euro.hpp"
#include "param_checks.hpp"

namespace handloco {
namespace {

// Below this a quaternion's direction is numerically meaningless: tracking
// reports ~unit quaternions, so anything this small is garbage, not a rotation.
constexpr double kMinQuaternionNorm = 1e-6;

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }
bool finite(const Eigen::Quaterniond& q) { return q.coeffs().allFinite(); }

// A pose we can compute with: finite, orientation normalised; nullopt if not.
std::optional<Pose> sanitised(const Pose& pose) {
  if (!finite(pose.position) || !finite(pose.orientation)) return std::nullopt;
  const double n = pose.orientation.norm();  // may overflow to inf for huge finite coeffs
  if (!std::isfinite(n) || !(n > kMinQuaternionNorm)) return std::nullopt;
  Pose out = pose;
  out.orientation.coeffs() /= n;
  return out;
}

// The one of `values` whose `name_of` is `name`: the inverse of a *_name function.
template <typename Enum>
std::optional<Enum> enum_from_name(std::string_view name, std::initializer_list<Enum> values,
                                   std::string_view (*name_of)(Enum)) {
  for (Enum value : values) {
    if (name_of(value) == name) return value;
  }
  return std::nullopt;
}

// The twist about +Y of the swing-twist decomposition of a unit quaternion:
// the part of the turn that is a yaw.
Eigen::Quaterniond yaw_twist(const Eigen::Quaterniond& delta) {
  Eigen::Quaterniond twist(delta.w(), 0.0, delta.y(), 0.0);
  const double n = twist.norm();
  if (!(n > 1e-12)) return Eigen::Quaterniond::Identity();  // a half-turn swing: no defined yaw
  twist.coeffs() /= n;
  return twist;
}

}  // namespace

Pose checked_view(const Pose& view) {
  auto v = sanitised(view);
  if (!v) throw std::invalid_argument("locomotion: view pose is non-finite or has a degenerate orientation");
  return *v;
}

std::string_view mode_name(Mode mode) {
  switch (mode) {
    case Mode::Fixed: return "fixed";
    case Mode::Translation: return "translation";
    case Mode::Rotation: return "rotation";
  }
  return "fixed";  // unreachable for valid enumerators
}

std::optional<Mode> mode_from_name(std::string_view name) {
  return enum_from_name(name, {Mode::Fixed, Mode::Translation, Mode::Rotation}, mode_name);
}

std::string_view direction_name(Direction direction) {
  return direction == Direction::WorldFollowsHand ? "world" : "viewpoint";
}

std::optional<Direction> direction_from_name(std::string_view name) {
  return enum_from_name(name, {Direction::ViewpointFollowsHand, Direction::WorldFollowsHand}, direction_name);
}

std::string_view rotation_frame_name(RotationFrame frame) {
  return frame == RotationFrame::Reference ? "reference" : "tracking";
}

std::optional<RotationFrame> rotation_frame_from_name(std::string_view name) {
  return enum_from_name(name, {RotationFrame::Tracking, RotationFrame::Reference}, rotation_frame_name);
}

std::string_view rotation_axes_name(RotationAxes axes) {
  switch (axes) {
    case RotationAxes::Full: return "full";
    case RotationAxes::Yaw: return "yaw";
    case RotationAxes::YawPitch: return "yaw_pitch";
  }
  return "full";
}

std::optional<RotationAxes> rotation_axes_from_name(std::string_view name) {
  return enum_from_name(name, {RotationAxes::Full, RotationAxes::Yaw, RotationAxes::YawPitch}, rotation_axes_name);
}

std::string_view fist_mode_name(FistMode mode) {
  return mode == FistMode::TranslateYaw ? "translate_yaw" : "translate";
}

std::optional<FistMode> fist_mode_from_name(std::string_view name) {
  return enum_from_name(name, {FistMode::Translate, FistMode::TranslateYaw}, fist_mode_name);
}

double speed_factor(double speed, double slow_speed, double fast_speed, double slow_factor, double fast_factor) {
  if (!(speed > slow_speed)) return slow_factor;  // also NaN: the fine end is the safe one
  if (speed >= fast_speed) return fast_factor;
  return slow_factor + (fast_factor - slow_factor) * (speed - slow_speed) / (fast_speed - slow_speed);
}

void validate(const LocomotionParams& p) {
  using param_checks::positive;
  const auto fail = [](const std::string& what) { throw std::invalid_argument("locomotion: " + what); };
  if (!positive(p.translation_gain)) fail("translation_gain must be > 0");
  if (!positive(p.rotation_gain)) fail("rotation_gain must be > 0");
  const SpeedGainParams& s = p.speed_gain;
  param_checks::check_speed_ramp("", s.slow_speed_mps, "slow_speed_mps", s.fast_speed_mps, "fast_speed_mps", fail);
  param_checks::check_speed_ramp("", s.slow_angular_speed_dps, "slow_angular_speed_dps", s.fast_angular_speed_dps,
                                 "fast_angular_speed_dps", fail);
  for (double f : {s.slow_factor, s.fast_factor, s.slow_angular_factor, s.fast_angular_factor}) {
    if (!positive(f)) fail("speed gain factors must be > 0");
  }
}

LocomotionController::LocomotionController(LocomotionParams params, Pose initial_view)
    : params_(params), view_(checked_view(initial_view)), view0_(view_) {
  validate(params_);
}

void LocomotionController::reset(const Pose& view) {
  view_ = checked_view(view);
  view0_ = view_;
  mode_ = Mode::Fixed;
  anchor_pending_ = true;
}

void LocomotionController::continue_from(const Pose& view) {
  checked_view(view);  // throws for an unusable view
  view_ = view;
  view0_ = view_;
  mode_ = Mode::Fixed;
  anchor_pending_ = true;
}

void LocomotionController::displace(const Eigen::Vector3d& offset) {
  view_.position += offset;
  view0_.position += offset;
}

void LocomotionController::reanchor(const Pose& wrist_in_tracking, const Pose* head_in_tracking) {
  const auto w = sanitised(wrist_in_tracking);
  if (!w) {
    anchor_pending_ = true;
    return;
  }
  std::optional<Pose> head;
  if (head_in_tracking != nullptr && params_.pivot_about_head) head = sanitised(*head_in_tracking);
  if (head) {
    anchor(*w, &*head);
    return;
  }
  // No head now: keep the pivot and right axis of the last onset.
  const bool had_pivot = has_pivot0_;
  const Eigen::Vector3d pivot = pivot0_;
  const Eigen::Vector3d right = right0_;
  anchor(*w, nullptr);
  has_pivot0_ = had_pivot;
  pivot0_ = pivot;
  right0_ = right;
}

void LocomotionController::anchor(const Pose& wrist, const Pose* head, const Eigen::Vector3d* pivot) {
  wrist0_ = wrist;
  view0_ = view_;
  anchor_pending_ = false;
  anchored_ = true;
  wrist_prev_ = wrist;
  shaped_translation_.setZero();
  shaped_turn_.setIdentity();
  translation_factor_ = params_.speed_gain.slow_factor;
  rotation_factor_ = params_.speed_gain.slow_angular_factor;
  has_pivot0_ = head != nullptr;
  pivot0_ = head ? head->position : Eigen::Vector3d::Zero();
  right0_ = Eigen::Vector3d::UnitX();
  if (head) {
    // The head's right axis, flattened onto the floor; if the head is rolled
    // so far that it is vertical, its forward axis decides.
    Eigen::Vector3d right = head->orientation * Eigen::Vector3d::UnitX();
    right.y() = 0.0;
    if (right.norm() < 1e-6) {
      Eigen::Vector3d forward = head->orientation * Eigen::Vector3d(0, 0, -1);
      forward.y() = 0.0;
      right = forward.cross(Eigen::Vector3d::UnitY());
    }
    if (right.norm() >= 1e-6) right0_ = right.normalized();
  }
  if (pivot != nullptr && pivot->allFinite()) {
    has_pivot0_ = true;
    pivot0_ = *pivot;
  }
}

bool LocomotionController::incremental() const {
  return params_.speed_gain.enabled || params_.rotation_gain != 1.0;
}

const Pose& LocomotionController::update(const LocomotionInput& input) {
  anchored_ = false;
  const auto wrist = sanitised(input.wrist);
  if (!wrist) {
    // Tracking glitch: hold, and make the next usable frame an onset.
    mode_ = Mode::Fixed;
    anchor_pending_ = true;
    return view_;
  }
  std::optional<Pose> head;
  if (input.head != nullptr && params_.pivot_about_head) head = sanitised(*input.head);
  const Pose* head_or_null = head ? &*head : nullptr;

  if (input.mode != mode_ || anchor_pending_ || input.reanchor) {
    // Onset: anchors from the current view and wrist. Returning the stored
    // view (rather than evaluating the equation at Δ = 0, which for rotation
    // is only identity up to rounding) makes the switch exactly jump-free.
    mode_ = input.mode;
    anchor(*wrist, head_or_null, input.pivot);
    return view_;
  }

  const double dt_s = std::isfinite(input.dt_s) ? input.dt_s : 0.0;
  switch (mode_) {
    case Mode::Fixed:
      // Held bit-exactly: nothing is recomputed from the anchors.
      return view_;
    case Mode::Translation: {
      const Eigen::Vector3d t = translated(wrist->position, dt_s);
      // Grab the world: the view also turns by the hand's yaw (Tracking frame)
      // about the head, which the translation carries. Translate keeps the
      // stored orientation untouched.
      const bool turn = params_.fist_mode == FistMode::TranslateYaw;
      const Eigen::Quaterniond q =
          turn ? (view0_.orientation * yaw_twist(hand_turn(wrist->orientation, dt_s))).normalized() : view_.orientation;
      wrist_prev_ = *wrist;
      const Eigen::Vector3d p = turn ? pivoted(q, t) : t;
      if (!finite(q) || !finite(p)) break;  // overflow from absurd inputs: hold
      view_.orientation = q;
      view_.position = p;
      return view_;
    }
    case Mode::Rotation: {
      const Eigen::Quaterniond q = levelled(rotated(wrist->orientation, dt_s));
      wrist_prev_ = *wrist;
      const Eigen::Vector3d p = pivoted(q, view0_.position);
      if (!finite(q) || !finite(p)) break;
      view_.orientation = q;
      view_.position = p;
      return view_;
    }
  }
  mode_ = Mode::Fixed;
  anchor_pending_ = true;
  return view_;
}

Eigen::Vector3d LocomotionController::translated(const Eigen::Vector3d& wrist_position, double dt_s) {
  // ΔP_w in tracking space, carried into the world by the view's onset
  // orientation. From the onset anchors; with the speed gain, the sum of
  // scaled per-frame increments since the onset.
  Eigen::Vector3d delta;
  if (params_.speed_gain.enabled) {
    const Eigen::Vector3d step = wrist_position - wrist_prev_.position;
    if (dt_s > 0.0) {
      const SpeedGainParams& s = params_.speed_gain;
      translation_factor_ = speed_factor(step.norm() / dt_s, s.slow_speed_mps, s.fast_speed_mps, s.slow_factor,
                                         s.fast_factor);
    }
    shaped_translation_ += (params_.translation_gain * translation_factor_) * step;
    delta = shaped_translation_;
  } else {
    delta = wrist_position - wrist0_.position;
    if (params_.translation_gain != 1.0) delta *= params_.translation_gain;
  }
  const Eigen::Vector3d delta_world = view0_.orientation * delta;
  return params_.direction == Direction::ViewpointFollowsHand ? Eigen::Vector3d(view0_.position + delta_world)
                                                              : Eigen::Vector3d(view0_.position - delta_world);
}

Eigen::Quaterniond LocomotionController::hand_turn(const Eigen::Quaterniond& q_wt, double dt_s) {
  // The hand's turn since onset in tracking axes with the direction applied:
  // D = q_wt q_w0⁻¹ or D⁻¹ from the anchors, or, when shaped, each frame's
  // tracking-space increment with its angle scaled by the gain (and the speed
  // factor), summed since the onset. Inputs are unit (sanitised), so
  // conjugate() is the inverse.
  const bool follow = params_.direction == Direction::ViewpointFollowsHand;
  if (!incremental()) {
    const Eigen::Quaterniond& q_w0 = wrist0_.orientation;
    return follow ? q_wt * q_w0.conjugate() : q_w0 * q_wt.conjugate();
  }
  const Eigen::Vector3d step = quaternion_log(q_wt * wrist_prev_.orientation.conjugate());
  if (params_.speed_gain.enabled && dt_s > 0.0) {
    const SpeedGainParams& s = params_.speed_gain;
    const double dps = step.norm() / dt_s * 180.0 / std::numbers::pi;
    rotation_factor_ = speed_factor(dps, s.slow_angular_speed_dps, s.fast_angular_speed_dps,
                                    s.slow_angular_factor, s.fast_angular_factor);
  }
  const double scale = params_.rotation_gain * (params_.speed_gain.enabled ? rotation_factor_ : 1.0);
  shaped_turn_ = (quaternion_exp(scale * step) * shaped_turn_).normalized();
  return follow ? shaped_turn_ : shaped_turn_.conjugate();
}

Eigen::Quaterniond LocomotionController::rotated(const Eigen::Quaterniond& q_wt, double dt_s) {
  const Eigen::Quaterniond& q_w0 = wrist0_.orientation;
  const Eigen::Quaterniond& q_v0 = view0_.orientation;
  Eigen::Quaterniond q;
  if (params_.rotation_frame == RotationFrame::Tracking) {
    // The world rotation q_v0 D q_v0⁻¹ applied on the left of q_v0 collapses to q_v0 · D.
    q = q_v0 * constrained(hand_turn(q_wt, dt_s), right0_);
  } else if (!incremental()) {
    // The reference paper: body-frame delta B = q_w0⁻¹ q_wt on the left of q_v0.
    const Eigen::Quaterniond b = q_w0.conjugate() * q_wt;
    q = constrained(params_.direction == Direction::ViewpointFollowsHand ? b : b.conjugate(), q_v0 * right0_) * q_v0;
  } else {
    // B = q_w0⁻¹ D q_w0: the shaped turn in the wrist's onset body axes.
    q = constrained(q_w0.conjugate() * hand_turn(q_wt, dt_s) * q_w0, q_v0 * right0_) * q_v0;
  }
  q.normalize();
  return q;
}

Eigen::Quaterniond LocomotionController::constrained(const Eigen::Quaterniond& delta,
                                                     const Eigen::Vector3d& right_axis) const {
  switch (params_.rotation_axes) {
    case RotationAxes::Full:
      return delta;
    case RotationAxes::Yaw:
      return yaw_twist(delta);
    case RotationAxes::YawPitch: {
      // In the heading frame H (its X along the head's flattened right axis),
      // the turned forward vector f = D' (0, 0, -1) gives yaw ψ and pitch θ
      // with R_y(ψ) R_x(θ) (0, 0, -1) = f; roll is dropped.
      Eigen::Vector3d right = right_axis;
      right.y() = 0.0;
      const double heading = right.norm() > 1e-9 ? std::atan2(-right.z(), right.x()) : 0.0;
      const Eigen::Quaterniond h(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitY()));
      const Eigen::Vector3d f = (h.conjugate() * delta * h) * Eigen::Vector3d(0, 0, -1);
      const double pitch = std::asin(std::clamp(f.y(), -1.0, 1.0));
      const double yaw = std::hypot(f.x(), f.z()) > 1e-9 ? std::atan2(-f.x(), -f.z()) : 0.0;
      const Eigen::Quaterniond c = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY())) *
                                   Eigen::Quaterniond(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()));
      return (h * c * h.conjugate()).normalized();
    }
  }
  return delta;
}

Eigen::Vector3d LocomotionController::pivoted(const Eigen::Quaterniond& q_v, const Eigen::Vector3d& carried) const {
  // `carried` is where the view would be without the turn (P_v0 in rotation,
  // the translated position in grab-the-world); the head's world position
  // there, carried + R(q_v0) h0, is kept fixed while the view turns to q_v.
  if (!has_pivot0_) return carried;
  return carried + view0_.orientation * pivot0_ - q_v * pivot0_;
}

Eigen::Quaterniond LocomotionController::levelled(const Eigen::Quaterniond& q_v) const {
  if (!params_.level_horizon) return q_v;
  // The head's flattened right axis, seen in the world, must be horizontal:
  // roll it back down by the smallest rotation (about the horizontal gaze).
  const Eigen::Vector3d a = q_v * right0_;
  Eigen::Vector3d level = a;
  level.y() = 0.0;
  if (level.norm() < 1e-9) return q_v;  // right axis vertical: no roll to define
  const Eigen::Quaterniond c = Eigen::Quaterniond::FromTwoVectors(a, level.normalized());
  return (c * q_v).normalized();
}

}  // namespace handloco
