#include "handloco/pipe/ground.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "param_checks.hpp"

namespace handloco {

void validate(const GroundParams& p) {
  using param_checks::positive;
  if (!(positive(p.eye_height_m) && p.eye_height_m <= 3.0)) throw std::invalid_argument("ground: eye_height_m must be > 0 and <= 3");
  if (!(std::isfinite(p.max_step_m) && p.max_step_m >= 0.0 && p.max_step_m <= 2.0)) {
    throw std::invalid_argument("ground: max_step_m must be in [0, 2]");
  }
  if (!(positive(p.max_drop_m) && p.max_drop_m <= 10.0)) throw std::invalid_argument("ground: max_drop_m must be > 0 and <= 10");
  if (!positive(p.rise_rate_mps)) throw std::invalid_argument("ground: rise_rate_mps must be > 0");
  if (!positive(p.descend_rate_mps)) throw std::invalid_argument("ground: descend_rate_mps must be > 0");
}

double GroundFollower::eye_above_feet(const Pose* head) const {
  const double crouch = head != nullptr && head_y0_ ? head->position.y() - *head_y0_ : 0.0;
  return params_.eye_height_m + crouch;
}

const GroundOutput& GroundFollower::update(const PointIndex& map, const Pose& view, const Pose* head, double dt_s) {
  if (head != nullptr && !head_y0_) head_y0_ = head->position.y();
  const Eigen::Vector3d eye = eye_in_world(view, head);
  const double above = eye_above_feet(head);
  if (!feet_) feet_ = eye.y() - above;
  const FloorSample floor =
      floor_below(map, eye.x(), eye.z(), *feet_ + params_.max_step_m, params_.max_step_m + params_.max_drop_m, floor_);
  out_.on_floor = floor.kind == FloorKind::Floor;
  if (out_.on_floor) {
    const double change = std::clamp(floor.height - *feet_, -params_.descend_rate_mps * dt_s, params_.rise_rate_mps * dt_s);
    *feet_ += change;
  }
  // No floor: the feet hold, and so does the eye's height, whatever the hand did.
  out_.feet_m = *feet_;
  out_.lift_m = *feet_ + above - eye.y();
  return out_;
}

}  // namespace handloco
