#include "handloco/pipe/collision.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace handloco {
namespace {

// A contact leaves this much air between the sphere and the point, so that the
// next sweep starts outside and sliding past a point it touches is not a hit.
constexpr double kSkin_m = 1e-6;

struct Contact {
  double t = 0.0;           // along the sweep, in [0, 1]
  Eigen::Vector3d point;    // the map point touched
};

// The first point the sphere (centre p, radius r) touches moving along d, if any,
// over one stretch short enough for one ball query.
std::optional<Contact> first_contact_in(const PointIndex& map, const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                                        double r) {
  const double a = d.squaredNorm();
  const double half_length = 0.5 * std::sqrt(a);
  std::optional<Contact> first;
  // Every point the swept capsule can touch lies in the ball about its middle.
  map.visit_within(p + 0.5 * d, r + half_length, [&](const Eigen::Vector3f& point) {
    const Eigen::Vector3d q = point.cast<double>();
    const Eigen::Vector3d w = p - q;
    const double b = w.dot(d);  // half the linear coefficient of |w + t d|² = r²
    if (b >= 0.0) return;       // moving away from it, or past it
    const double c = w.squaredNorm() - r * r;
    double t = 0.0;
    if (c > 0.0) {
      const double discriminant = b * b - a * c;
      if (discriminant < 0.0) return;  // passes it at more than r
      t = (-b - std::sqrt(discriminant)) / a;
    }
    if (t > 1.0) return;
    if (!first || t < first->t) first = Contact{t, q};
  });
  return first;
}

// The same over any length: in stretches of at most r, nearest first, so that a
// long motion (a view set far away) costs queries in proportion to its length
// instead of one query over a ball as big as the motion.
std::optional<Contact> first_contact(const PointIndex& map, const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                                     double r) {
  const double stretches = std::ceil(d.norm() / r);
  if (!(stretches > 1.0)) return first_contact_in(map, p, d, r);
  const int n = static_cast<int>(std::min(stretches, 1e6));  // 1e6 stretches of r: past any map
  for (int k = 0; k < n; ++k) {
    const double t0 = static_cast<double>(k) / n, t1 = static_cast<double>(k + 1) / n;
    if (auto contact = first_contact_in(map, p + t0 * d, (t1 - t0) * d, r)) {
      contact->t = t0 + contact->t * (t1 - t0);
      return contact;
    }
  }
  return std::nullopt;
}

}  // namespace

void validate(const CollisionParams& params) {
  if (!(std::isfinite(params.radius_m) && params.radius_m > 0.0)) {
    throw std::invalid_argument("collision: radius_m must be > 0");
  }
  if (!(std::isfinite(params.margin_m) && params.margin_m >= 0.0)) {
    throw std::invalid_argument("collision: margin_m must be >= 0");
  }
}

Eigen::Vector3d slide_sphere(const PointIndex& map, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                             double radius) {
  Eigen::Vector3d p = from;
  Eigen::Vector3d d = to - from;
  for (int sweep = 0; sweep <= CollisionConstraint::kSlideIterations; ++sweep) {
    if (d.squaredNorm() == 0.0) return p;
    const std::optional<Contact> contact = first_contact(map, p, d, radius);
    if (!contact) return sweep == 0 ? to : Eigen::Vector3d(p + d);  // untouched: exactly the target
    const Eigen::Vector3d at = p + contact->t * d;
    Eigen::Vector3d normal = at - contact->point;
    const double length = normal.norm();
    normal = length > 0.0 ? Eigen::Vector3d(normal / length) : Eigen::Vector3d(-d.normalized());
    p = contact->point + normal * (std::max(length, radius) + kSkin_m);
    // What is left of the motion, without its component into the contact.
    d *= 1.0 - contact->t;
    const double into = d.dot(normal);
    if (into < 0.0) d -= into * normal;
  }
  return p;  // corners: what the last slide could not place is dropped
}

Eigen::Vector3d eye_in_world(const Pose& view, const Pose* head_in_tracking) {
  if (head_in_tracking == nullptr) return view.position;
  return view.position + view.orientation * head_in_tracking->position;
}

CollisionConstraint::CollisionConstraint(CollisionParams params, std::shared_ptr<const PointIndex> map)
    : params_(params), map_(std::move(map)) {
  validate(params_);
  if (!map_) throw std::invalid_argument("CollisionConstraint: no map");
}

Eigen::Vector3d CollisionConstraint::tethered(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  const PointBounds& b = map_->bounds();
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(params_.margin_m);
  // An eye already outside may come closer but never go farther out.
  const Eigen::Vector3d lo = (b.min - margin).cwiseMin(from);
  const Eigen::Vector3d hi = (b.max + margin).cwiseMax(from);
  if ((to.array() >= lo.array()).all() && (to.array() <= hi.array()).all()) return to;
  return to.cwiseMax(lo).cwiseMin(hi);
}

Eigen::Vector3d CollisionConstraint::pushed_out(const Eigen::Vector3d& eye) const {
  const double r = params_.radius_m;
  Eigen::Vector3d out = eye;
  for (int step = 0; step < kSlideIterations; ++step) {
    const std::optional<NearestPoint> nearest = map_->nearest(out, r);
    if (!nearest || nearest->distance >= r) break;
    const Eigen::Vector3d away = out - nearest->point;
    const Eigen::Vector3d normal = nearest->distance > 0.0 ? Eigen::Vector3d(away / nearest->distance)
                                                           : Eigen::Vector3d::UnitY();
    out = nearest->point + normal * (r + kSkin_m);
  }
  return out;
}

const CollisionOutput& CollisionConstraint::update(const Pose& target, const Pose* head) {
  const double r = params_.radius_m;
  const Eigen::Vector3d wanted = eye_in_world(target, head);
  const Eigen::Vector3d from = pushed_out(previous_eye_.value_or(wanted));
  Eigen::Vector3d eye = slide_sphere(*map_, from, tethered(from, wanted), r);
  const Eigen::Vector3d held = tethered(from, eye);
  // A slide deflected out of the tether: go straight for the clamped point instead, or stay.
  if (held != eye) eye = slide_sphere(*map_, from, held, r);
  if (tethered(from, eye) != eye) eye = from;

  out_.limited = eye != wanted;
  out_.view = target;
  if (out_.limited) out_.view.position = target.position + (eye - wanted);
  out_.eye = eye;
  out_.clearance_m = map_->nearest(eye)->distance;
  previous_eye_ = eye;
  return out_;
}

}  // namespace handloco
