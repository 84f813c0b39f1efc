#include "handloco/pipe/orbit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "param_checks.hpp"

namespace handloco {
namespace {

// The shortest stretch of ray one sphere covers: near the tip the cone is
// thinner than this, and smaller spheres would only mean more queries.
constexpr double kMinHalfStepM = 0.05;

}  // namespace

std::string_view rotation_pivot_name(RotationPivot pivot) {
  return pivot == RotationPivot::Pointed ? "pointed" : "head";
}

std::optional<RotationPivot> rotation_pivot_from_name(std::string_view name) {
  if (name == "head") return RotationPivot::Head;
  if (name == "pointed") return RotationPivot::Pointed;
  return std::nullopt;
}

void validate(const OrbitParams& params) {
  if (!(std::isfinite(params.cone_half_angle_deg) && params.cone_half_angle_deg > 0.0 &&
        params.cone_half_angle_deg <= 45.0)) {
    throw std::invalid_argument("orbit: cone_half_angle_deg must be in (0, 45]");
  }
  if (!param_checks::positive(params.max_range_m)) throw std::invalid_argument("orbit: max_range_m must be > 0");
}

std::optional<Ray> pointing_ray(const HandFrame& frame) {
  const JointPose& tip = frame[Joint::IndexTip];
  const JointPose& proximal = frame[Joint::IndexProximal];
  if (!tip.position_valid() || !proximal.position_valid()) return std::nullopt;
  const Eigen::Vector3d origin = tip.position.cast<double>();
  const Eigen::Vector3d along = origin - proximal.position.cast<double>();
  const double length = along.norm();
  // A real finger is several centimetres long; less is a collapsed skeleton.
  if (!origin.allFinite() || !std::isfinite(length) || length < 1e-3) return std::nullopt;
  return Ray{origin, along / length};
}

std::optional<Eigen::Vector3d> pick_target(const PointIndex& map, const Ray& ray, const OrbitParams& params) {
  const double tan_cone = std::tan(params.cone_half_angle_deg * std::numbers::pi / 180.0);
  const double cos_cone = std::cos(params.cone_half_angle_deg * std::numbers::pi / 180.0);
  double best = std::numeric_limits<double>::infinity();
  std::optional<Eigen::Vector3d> target;
  // The stretch [lo, hi] of the ray: the sphere about its middle whose radius
  // reaches the cone's rim at hi covers every cone point with lo <= s <= hi.
  for (double lo = 0.0; lo < params.max_range_m && lo < best;) {
    const double half = std::max(kMinHalfStepM, lo * tan_cone);
    const double hi = lo + 2.0 * half;
    const double radius = std::hypot(half, hi * tan_cone);
    map.visit_within(ray.origin + (lo + half) * ray.direction, radius, [&](const Eigen::Vector3f& point) {
      const Eigen::Vector3d v = point.cast<double>() - ray.origin;
      const double distance = v.norm();
      if (!(distance < best) || distance > params.max_range_m) return;
      if (v.dot(ray.direction) < cos_cone * distance) return;  // outside the cone
      best = distance;
      target = point.cast<double>();
    });
    lo = hi;
  }
  return target;
}

}  // namespace handloco
