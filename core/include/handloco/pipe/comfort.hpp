#pragma once
// The comfort stage: caps on how fast the displayed viewpoint may move and
// turn, and a vignette strength for the renderer. docs/comfort.md has the
// defaults and where they come from.
//
// Locomotion computes a TARGET view each frame. The displayed view follows the
// target's frame-to-frame motion, measured at the pivot p (the operator's head
// in tracking space when known, else the tracking origin; the same point the
// locomotion rotation pivots about):
//   linear   the pivot's world displacement, u = R_T⁻¹ (H_T(t) − H_T(t−1)),
//            H_T = P_T + R_T p, expressed in tracking axes and re-applied
//            through the displayed orientation;
//   angular  the turn in tracking axes, r = q_T(t−1)⁻¹ q_T(t), applied about
//            the pivot.
// The displayed pivot velocity v follows the commanded u / dt within
// |v| <= max_linear_speed and |Δv| <= max_linear_acceleration · dt; the turn
// is cut to max_angular_speed · dt. Motion the caps do not allow is dropped,
// not caught up later (a clutch that slips), so the view never runs on after
// the hand: in Fixed nothing new is commanded and v decelerates to rest within
// the acceleration cap (decelerate_on_stop; or stops at once if that is off),
// after which the view is bit-exactly still. Rotation has no acceleration cap
// and stops at once.
// When no cap binds and the display has not diverged from the target, the
// displayed view IS the target, bit for bit. Once the display is at rest in
// Fixed it is resynchronised (resync()): the pipe then re-anchors locomotion
// at the displayed view.
//
// Time: dt is the frame interval clamped to [0, max_frame_gap] by the pipe. A
// frame with dt = 0 (a repeated timestamp) moves nothing. Disabled, the stage
// passes the target through and only measures its speeds (vignette 0).

#include <Eigen/Geometry>

#include "handloco/hand/hand_frame.hpp"
#include "handloco/pipe/locomotion.hpp"

namespace handloco {

// Strength ramps linearly from 0 at the start speed to 1 at the full speed;
// the larger of the linear and angular ramps wins (Fernandes and Feiner,
// IEEE 3DUI 2016: restrict the field of view as the view moves).
struct VignetteParams {
  bool enabled = true;
  double start_linear_speed_mps = 0.2;
  double full_linear_speed_mps = 1.4;
  double start_angular_speed_dps = 15.0;
  double full_angular_speed_dps = 60.0;
};

struct ComfortParams {
  bool enabled = false;  // off: the display is locomotion's target (the reference design)
  double max_linear_speed_mps = 1.4;
  double max_linear_acceleration_mps2 = 5.0;
  double max_angular_speed_dps = 60.0;
  bool decelerate_on_stop = true;
  VignetteParams vignette{};
};

// Throws std::invalid_argument for a cap <= 0 or non-finite, or a vignette
// ramp whose full speed is not above its start speed.
void validate(const ComfortParams& params);

// Vignette strength in [0, 1] for these speeds (0 when disabled).
double vignette_strength(const VignetteParams& params, double linear_speed_mps, double angular_speed_dps);

struct ComfortOutput {
  Pose view;                       // displayed: world-from-tracking
  double linear_speed_mps = 0.0;   // of the pivot, this frame
  double angular_speed_dps = 0.0;
  double vignette = 0.0;           // 0..1
  bool limited = false;            // a cap changed this frame's motion
};

class ComfortLimiter {
 public:
  // Throws std::invalid_argument for bad params or an unusable view.
  explicit ComfortLimiter(ComfortParams params = {}, Pose initial_view = {});

  // `target` is locomotion's view this frame, `mode` the mode it applied,
  // `pivot` the rotation pivot in tracking space, dt_s >= 0 the clamped interval.
  const ComfortOutput& update(const Pose& target, Mode mode, const Eigen::Vector3d& pivot, double dt_s);

  // The display has diverged from the target, is at rest and nothing is engaged:
  // the caller re-anchors locomotion at view() and calls resync().
  bool resync_due() const { return !in_sync_ && resting_; }
  void resync();
  // The shown view was pushed by `offset` (world) after this stage (collision.hpp) and
  // locomotion's target moves with it: both follow, and the velocity loses its
  // component against the push (the blocked motion is dropped, as a cap drops it).
  void displace(const Eigen::Vector3d& offset);
  void reset(const Pose& view);

  const ComfortOutput& last() const { return out_; }
  const ComfortParams& params() const { return params_; }

 private:
  ComfortParams params_;
  ComfortOutput out_;
  Pose previous_target_;
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();  // of the pivot, world, m/s
  bool in_sync_ = true;
  bool resting_ = true;
};

}  // namespace handloco
