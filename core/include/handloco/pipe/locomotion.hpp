#pragma once
// Gesture-driven viewpoint control: the classified gesture picks a mode, the
// mode turns the wrist's motion into motion of the viewpoint.
//
// Frames (docs/locomotion.md has the full derivation and a worked example):
//   tracking  the operator's physical/stage space, as OpenXR reports it
//             (+X right, +Y up, -Z forward). The wrist is measured HERE.
//   world     the virtual scene being viewed.
//   viewpoint V = world-from-tracking: where the tracking space sits in the
//             world. head_in_world = V ∘ head_in_tracking.
// The wrist must never be measured in the moved world (V ∘ wrist): the
// viewpoint's own motion would then feed back into ΔP_w and it would run away.
//
// Translation (fist), anchors P_w0, P_v0, q_v0 taken at onset:
//   ViewpointFollowsHand  P_v(t) = P_v0 + R(q_v0) · (P_w(t) − P_w0)
//   WorldFollowsHand      P_v(t) = P_v0 − R(q_v0) · (P_w(t) − P_w0)
//   orientation unchanged. R(q_v0) carries the tracking-space displacement
//   into the world as the operator sees it: hand forward = forward in view.
//
// Rotation (pointing), anchors q_w0, q_v0 taken at onset:
//   RotationFrame::Tracking (default, frame-correct): the hand turned by
//   D = q_wt · q_w0⁻¹ in tracking space; seen through the view at onset that
//   is the world rotation q_v0 D q_v0⁻¹, applied on the left of q_v0:
//     ViewpointFollowsHand  q_v(t) = q_v0 · q_wt · q_w0⁻¹   (= q_v0 · D)
//     WorldFollowsHand      q_v(t) = q_v0 · q_w0 · q_wt⁻¹   (= q_v0 · D⁻¹)
//   RotationFrame::Reference (the reference paper, kept for comparison):
//     ViewpointFollowsHand  q_v(t) = (q_w0⁻¹ · q_wt) · q_v0
//     WorldFollowsHand      q_v(t) = (q_w0⁻¹ · q_wt)⁻¹ · q_v0
//   q_w0⁻¹ q_wt is the wrist's BODY-frame delta, q_w0⁻¹ D q_w0, applied as if
//   the wrist's onset axes were the world's. It agrees with Tracking when,
//   e.g., q_w0 is identity and D commutes with q_v0 (both pure yaws); in
//   general (wrist rolled at onset) it turns the view about another axis.
//
// Shaping the hand's motion (LocomotionParams; docs/comfort.md):
//   control-display gain  ΔP_w is scaled by translation_gain and D (or B) is
//     raised to rotation_gain (its angle scaled about its axis).
//   speed-dependent gain  optional (PRISM-like): each frame's wrist increment
//     is scaled by a factor that ramps with the wrist's speed, slow → fine,
//     fast → far; the scaled increments are summed from the onset.
//   rotation axes  Full (the reference), Yaw (only the turn about +Y), or
//     YawPitch (the hand's pointing direction, no roll: yaw about +Y, pitch
//     about the head's horizontal right axis at onset).
//   pivot  with a head pose given, rotation turns about the operator's head,
//     so the head's world position stays put: with h0 the head position
//     (tracking) at onset, P_v(t) = P_v0 + R(q_v0) h0 − R(q_v(t)) h0. With no
//     head (or pivot_about_head off) the pivot is the tracking origin:
//     P_v(t) = P_v0.
//   horizon levelling  optional: in rotation the view is rolled back so the
//     head's horizontal right axis stays horizontal in the world.
//
// Grab the world (FistMode::TranslateYaw, optional; the default Translate is
// the reference): in Translation the fist also turns the view by the yaw
// Y = twist_+Y(D) of the wrist's tracking-space turn D since onset (direction
// and rotation_gain as in rotation, the Tracking frame whatever
// rotation_frame says), pivoting about the head while the head is carried by
// the translation: with T(t) the translation equation's position,
//   q_v(t) = q_v0 · Y        P_v(t) = T(t) + R(q_v0) h0 − R(q_v(t)) h0
// (no head: P_v(t) = T(t)). Its pure yaw keeps a level view level.
//
// Fixed (unknown gesture): the stored pose is returned untouched, bit-exact.
//
// Every mode change re-anchors from the current view and the current wrist,
// and the onset frame returns the stored view unchanged, so a switch never
// jumps. With unit gains and no speed gain, outputs are recomputed from the
// anchors each frame (no per-frame accumulation); the speed-dependent gain and
// rotation gains other than 1 sum per-frame increments from the onset
// (double precision). Orientations are normalised.
//
// Unusable wrist frames: a wrist pose with a non-finite component, or whose
// orientation has norm <= 1e-6 (cannot be normalised), is treated as Fixed:
// the view is held, mode() reports Fixed, and the next usable frame
// re-anchors (whatever its mode) so tracking loss never causes a jump. The
// same hold applies if a result would overflow to non-finite values.

#include <cstdint>
#include <optional>
#include <string_view>

#include "handloco/hand/hand_frame.hpp"

namespace handloco {

enum class Mode : std::uint8_t { Fixed, Translation, Rotation };

std::string_view mode_name(Mode mode);  // "fixed", "translation", "rotation"
std::optional<Mode> mode_from_name(std::string_view name);

enum class Direction : std::uint8_t {
  ViewpointFollowsHand,  // the reference: fist forward → you move forward
  WorldFollowsHand,      // "grab the world": the world moves with the fist, you the opposite way
};

std::string_view direction_name(Direction direction);  // "viewpoint", "world" (as `replay --direction`)
std::optional<Direction> direction_from_name(std::string_view name);

enum class RotationFrame : std::uint8_t {
  Tracking,   // q_v0 · q_wt · q_w0⁻¹: turns the view the way the hand turned
  Reference,  // (q_w0⁻¹ · q_wt) · q_v0: the reference paper's equation
};

std::string_view rotation_frame_name(RotationFrame frame);  // "tracking", "reference"
std::optional<RotationFrame> rotation_frame_from_name(std::string_view name);

enum class RotationAxes : std::uint8_t {
  Full,      // the hand's whole 3-D turn (the reference)
  Yaw,       // only the turn about up (+Y)
  YawPitch,  // where the hand points: yaw and pitch, never roll
};

std::string_view rotation_axes_name(RotationAxes axes);  // "full", "yaw", "yaw_pitch"
std::optional<RotationAxes> rotation_axes_from_name(std::string_view name);

enum class FistMode : std::uint8_t {
  Translate,     // the fist only moves the view (the reference)
  TranslateYaw,  // "grab the world": the fist moves and turns the view about +Y
};

std::string_view fist_mode_name(FistMode mode);  // "translate", "translate_yaw"
std::optional<FistMode> fist_mode_from_name(std::string_view name);

// A factor on the gain that ramps linearly from slow_factor at or below
// slow_speed to fast_factor at or above fast_speed (PRISM-like when
// slow_factor < 1: Frees and Kessler, IEEE VR 2005).
struct SpeedGainParams {
  bool enabled = false;
  double slow_speed_mps = 0.05;  // wrist speed, m/s
  double fast_speed_mps = 0.5;
  double slow_factor = 0.5;
  double fast_factor = 2.0;
  double slow_angular_speed_dps = 20.0;  // wrist angular speed, degrees/s
  double fast_angular_speed_dps = 180.0;
  double slow_angular_factor = 0.5;
  double fast_angular_factor = 2.0;
};

// The factor for `speed` given the ramp (slow, fast speeds and factors).
double speed_factor(double speed, double slow_speed, double fast_speed, double slow_factor, double fast_factor);

struct LocomotionParams {
  Direction direction = Direction::ViewpointFollowsHand;
  RotationFrame rotation_frame = RotationFrame::Tracking;
  RotationAxes rotation_axes = RotationAxes::Full;
  FistMode fist_mode = FistMode::Translate;
  double translation_gain = 1.0;  // control-display gain (> 0)
  double rotation_gain = 1.0;     // (> 0)
  SpeedGainParams speed_gain{};
  bool pivot_about_head = true;   // only matters when a head pose is given
  bool level_horizon = false;
};

// Throws std::invalid_argument for gains <= 0 or non-finite, or a speed ramp
// with fast <= slow speed or a factor <= 0.
void validate(const LocomotionParams& params);

// One frame's input. The head (tracking space) is optional: it is the pivot of
// rotation and gives the right axis for YawPitch and levelling.
struct LocomotionInput {
  Mode mode = Mode::Fixed;
  Pose wrist;                  // TRACKING space
  const Pose* head = nullptr;  // TRACKING space; null (or non-finite): unknown
  double dt_s = 0.0;           // since the previous update, for the speed-dependent gain
  bool reanchor = false;       // tracking was reacquired: make this frame an onset
  // TRACKING space; on an onset it replaces the head as the pivot (the head
  // still gives the right axis): the orbit target (orbit.hpp). Null: the head.
  const Eigen::Vector3d* pivot = nullptr;
};

// `view` with its orientation normalised; std::invalid_argument if it is
// non-finite or its orientation degenerate. Every start, home or reset view
// passes through it.
Pose checked_view(const Pose& view);

class LocomotionController {
 public:
  // Starts in Fixed at initial_view. Throws std::invalid_argument if the view
  // is non-finite or its orientation cannot be normalised, or for bad params;
  // the stored orientation is normalised.
  explicit LocomotionController(LocomotionParams params = {}, Pose initial_view = {});

  // One call per frame: the gesture's mode and the wrist pose in TRACKING
  // space. Returns the viewpoint (world-from-tracking) for this frame.
  const Pose& update(const LocomotionInput& input);
  const Pose& update(Mode mode, const Pose& wrist_in_tracking) {
    LocomotionInput input;
    input.mode = mode;
    input.wrist = wrist_in_tracking;
    return update(input);
  }

  const Pose& view() const { return view_; }
  // The mode applied on the last update (Fixed after an unusable wrist frame).
  Mode mode() const { return mode_; }
  const LocomotionParams& params() const { return params_; }
  // True when the last update took new anchors (an onset).
  bool anchored() const { return anchored_; }
  // True when an update in `mode` would be an onset (a mode change, or anchors pending).
  bool onset_pending(Mode mode) const { return mode != mode_ || anchor_pending_; }

  // Back to Fixed at `view` (same validation and normalisation as the constructor).
  void reset(const Pose& view);
  // Back to Fixed at `view` stored bit for bit (validated, not renormalised):
  // for a view that this pipe already displays (the comfort stage's), so that
  // continuing from it cannot move it by even a rounding step.
  void continue_from(const Pose& view);
  // Moves the view and its onset anchor by `offset` (world) without an onset:
  // a constraint (collision.hpp) pushed the shown view, and the following
  // frames continue from there; the motion it blocked is dropped, not stored.
  void displace(const Eigen::Vector3d& offset);

  // Re-records the onset anchors from the current view and this wrist without
  // moving the view and without changing the mode. An unusable wrist defers the
  // re-anchor to the next usable update. A head (tracking space) becomes the
  // new pivot; without one the last onset's pivot stays.
  void reanchor(const Pose& wrist_in_tracking, const Pose* head_in_tracking = nullptr);

 private:
  void anchor(const Pose& wrist, const Pose* head, const Eigen::Vector3d* pivot = nullptr);  // wrist sanitised
  bool incremental() const;
  Eigen::Vector3d translated(const Eigen::Vector3d& wrist_position, double dt_s);
  Eigen::Quaterniond hand_turn(const Eigen::Quaterniond& wrist_orientation, double dt_s);
  Eigen::Quaterniond rotated(const Eigen::Quaterniond& wrist_orientation, double dt_s);
  Eigen::Quaterniond constrained(const Eigen::Quaterniond& delta, const Eigen::Vector3d& right) const;
  Eigen::Vector3d pivoted(const Eigen::Quaterniond& q_v, const Eigen::Vector3d& carried) const;
  Eigen::Quaterniond levelled(const Eigen::Quaterniond& q_v) const;

  LocomotionParams params_;
  Pose view_;
  Mode mode_ = Mode::Fixed;
  Pose wrist0_;  // wrist in tracking space at onset (orientation normalised)
  Pose view0_;   // view at onset
  bool anchor_pending_ = true;  // next usable update re-anchors whatever its mode
  bool anchored_ = false;
  // The pivot and the head's horizontal right axis at onset (tracking space).
  bool has_pivot0_ = false;
  Eigen::Vector3d pivot0_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d right0_ = Eigen::Vector3d::UnitX();
  // Incremental shaping: the previous wrist and the sums since onset.
  Pose wrist_prev_;
  Eigen::Vector3d shaped_translation_ = Eigen::Vector3d::Zero();  // tracking space
  Eigen::Quaterniond shaped_turn_ = Eigen::Quaterniond::Identity();  // D, tracking axes
  double translation_factor_ = 1.0;  // the speed factor of the last frame with time
  double rotation_factor_ = 1.0;
};

}  // namespace handloco
