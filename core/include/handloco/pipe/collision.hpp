#pragma once
// Collision and tether: the last stage of the pipe with a map. The operator's
// eye is a sphere of radius r about the head's world position,
//   e = V ∘ head_in_tracking   (no head: the view's origin, e = P_v),
// and may neither enter the map's occupied space (no point q of the map with
// |e − q| < r) nor leave the map's bounds grown by the tether margin m.
// docs/locomotion.md ("Collision and tether") has the equations.
//
// Each frame the eye moves from where it was shown last (e_prev, outside by
// construction) towards where comfort's view puts it (e_target):
//   tether   e_target is clamped per axis into [min − m, max + m] (an eye that
//            starts outside may come closer but never go farther);
//   sweep    the sphere moves along d = e_target − e_prev and stops at the
//            first contact, the smallest t in [0, 1] with |e_prev + t d − q| = r
//            over the map's points q that it approaches;
//   slide    the rest of the motion, (1 − t) d, loses its component into the
//            contact normal n = (e_contact − q) / r,  d' = d − min(0, d·n) n,
//            and is swept again (kSlideIterations times: corners and creases).
// The shown view is the target view moved by the eye's correction:
// P_v = P_target + (e − e_target), orientation untouched. Rotation pivots
// about the head, so it never moves the eye; physical head motion and a view
// that started inside are caught by the same sweep and by push-out (an eye
// inside is moved out along the nearest point's normal). When nothing binds
// the shown view IS the target, bit for bit.
//
// The pipe feeds the correction back (LocomotionController::displace,
// ComfortLimiter::displace) so that locomotion continues from the shown view
// and the blocked motion is dropped, not stored up behind the wall.

#include <memory>
#include <optional>

#include "handloco/hand/hand_frame.hpp"
#include "handloco/pipe/point_index.hpp"

namespace handloco {

struct CollisionParams {
  bool enabled = true;    // only acts with a map: no map, no collision
  double radius_m = 0.25; // the eye sphere's radius, > 0
  double margin_m = 1.0;  // the tether: how far beyond the map's bounds the eye may go, >= 0
};

// Throws std::invalid_argument for a radius <= 0, a margin < 0 or either non-finite.
void validate(const CollisionParams& params);

struct CollisionOutput {
  Pose view;                   // world-from-tracking, constrained
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();  // its eye in the world
  bool limited = false;        // the constraint changed the target this frame
  double clearance_m = 0.0;    // from the eye to the map's nearest point
};

// The sphere sweep with slides, on its own (what the stage does per frame
// after the tether): where an eye of `radius` moving from `from` (outside the
// map's points) towards `to` ends.
Eigen::Vector3d slide_sphere(const PointIndex& map, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                             double radius);

class CollisionConstraint {
 public:
  static constexpr int kSlideIterations = 3;

  // Throws std::invalid_argument for bad params or a null map.
  CollisionConstraint(CollisionParams params, std::shared_ptr<const PointIndex> map);

  // `target` is the view comfort shows this frame, `head` the head in tracking
  // space (null: unknown, the eye is the view's origin).
  const CollisionOutput& update(const Pose& target, const Pose* head);
  // Forgets the previous eye: the next update starts from its own target (pushed out if inside).
  void reset() { previous_eye_.reset(); }

  const CollisionOutput& last() const { return out_; }
  const CollisionParams& params() const { return params_; }
  const PointIndex& map() const { return *map_; }

 private:
  Eigen::Vector3d tethered(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;
  Eigen::Vector3d pushed_out(const Eigen::Vector3d& eye) const;

  CollisionParams params_;
  std::shared_ptr<const PointIndex> map_;
  std::optional<Eigen::Vector3d> previous_eye_;
  CollisionOutput out_;
};

// The eye's world position for a view: V ∘ head, or the view's origin without a head.
Eigen::Vector3d eye_in_world(const Pose& view, const Pose* head_in_tracking);

}  // namespace handloco
