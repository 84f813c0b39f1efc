#pragma once
// Ground following (locomotion.ground): over a scanned floor the eye stays a
// standing height above the floor under it, the way a person walks, instead
// of flying through the map's volume as the reference does.
//
// The follower keeps a "feet" height f in the world. Each step, with E the
// eye's world position after locomotion and comfort (the head through the
// view; no head: the view's origin):
//   crouch  c = head_y - head_y0, the operator's own rise and fall since the
//           first step (head_y0) in tracking space: a real crouch still lowers
//           the eye, at once;
//   floor   the highest floor-like surface (floor.hpp) in the column under E
//           from f + max_step_m down to f - max_drop_m: a surface higher than
//           a step is a wall or a box, not a floor to climb;
//   feet    f moves toward that floor at most rise_rate_mps up and
//           descend_rate_mps down (so no step or ramp is taken faster);
//           no floor (a gap in the scan, or only what is not floor): f holds,
//           the eye keeps its height instead of falling;
//   eye     the view is moved vertically so that E_y = f + eye_height_m + c.
// So the hand's vertical motion is ignored while it is on (translation moves
// along the floor), documented in docs/locomotion.md, "Ground following".
// The first step starts f from the eye: f = E_y - eye_height_m - c, and the
// eye then eases to its standing height at the same rates.

#include <optional>

#include "handloco/hand/hand_frame.hpp"
#include "handloco/pipe/collision.hpp"
#include "handloco/pipe/floor.hpp"
#include "handloco/pipe/point_index.hpp"

namespace handloco {

struct GroundParams {
  bool enabled = false;            // config: locomotion.ground.enabled; needs a map
  double eye_height_m = 1.6;       // (0, 3]: the standing eye height above the floor
  double max_step_m = 0.3;         // [0, 2]: the highest step taken up
  double max_drop_m = 1.0;         // (0, 10]: a floor further down than this is a gap, not a step
  double rise_rate_mps = 0.5;      // > 0: how fast the feet go up a step or a ramp
  double descend_rate_mps = 1.0;   // > 0: how fast they go down
};

// Throws std::invalid_argument for a value out of the ranges above.
void validate(const GroundParams& params);

struct GroundOutput {
  double lift_m = 0.0;              // the vertical shift applied to the view this step
  bool on_floor = false;            // a floor was found under the eye
  double feet_m = 0.0;              // the follower's feet height after this step
};

class GroundFollower {
 public:
  GroundFollower(GroundParams ground, FloorParams floor) : params_(ground), floor_(floor) {}

  // The view after locomotion and comfort; head in tracking space (may be
  // null). Returns the lift to add to the view's position's y.
  const GroundOutput& update(const PointIndex& map, const Pose& view, const Pose* head, double dt_s);

  // A teleport put the feet at `height` (a floor the landing checked).
  void land(double height) { feet_ = height; }
  // The eye's standing height above the feet, crouch included, for the view `view`.
  double eye_above_feet(const Pose* head) const;

 private:
  GroundParams params_;
  FloorParams floor_;
  std::optional<double> feet_;
  std::optional<double> head_y0_;
  GroundOutput out_;
};

}  // namespace handloco
