#include "handloco/pipe/floor.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "param_checks.hpp"

namespace handloco {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// The ray's reach for a map point: generous against a scan's spacing (RTAB-Map
// exports are 1-5 cm apart), tight against the few centimetres landing_spot's
// plane then recovers.
constexpr double kHitRadiusM = 0.05;

// Calls visit(point) once for every point in the column at (x, z), radius r,
// with y in [y_low, y_high], slab by slab from the top down; visit returns
// false to stop after the current slab. Each slab is one sphere query that
// covers it; a point is taken by the slab its height falls in, so none is
// visited twice.
template <typename Visit>
void walk_column(const PointIndex& map, double x, double z, double y_low, double y_high, double r, Visit&& visit) {
  const double slab = r;
  const double sphere = std::sqrt(r * r + 0.25 * slab * slab) * (1.0 + 1e-9);
  const double r2 = r * r;
  for (double top = y_high; top >= y_low; top -= slab) {
    const double bottom = std::max(y_low, top - slab);
    bool go_on = true;
    map.visit_within(Eigen::Vector3d(x, 0.5 * (top + bottom), z), sphere, [&](const Eigen::Vector3f& p) {
      const double py = p.y();
      // [bottom, top) for every slab but the first, which includes y_high itself.
      if (py < bottom || py > top || (py == top && top != y_high)) return;
      const double dx = p.x() - x, dz = p.z() - z;
      if (dx * dx + dz * dz > r2) return;
      if (!visit(p)) go_on = false;
    });
    if (!go_on) return;
    if (bottom <= y_low) return;
  }
}

struct PlaneFit {
  bool ok = false;
  double a = 0.0, b = 0.0, c = 0.0;  // y = a dx + b dz + c
  std::uint32_t points = 0;
};

// Least squares y = a (x - x0) + b (z - z0) + c over the column's points in [y_low, y_high].
PlaneFit fit_plane(const PointIndex& map, double x0, double z0, double y_low, double y_high, double r) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  PlaneFit fit;
  walk_column(map, x0, z0, y_low, y_high, r, [&](const Eigen::Vector3f& p) {
    const Eigen::Vector3d u(p.x() - x0, p.z() - z0, 1.0);
    normal += u * u.transpose();
    rhs += u * static_cast<double>(p.y());
    ++fit.points;
    return true;
  });
  if (fit.points < 3) return fit;
  // A vertical surface (the points on a line in x, z) has no such plane:
  // its x-z spread is degenerate. Compared with the column's own area.
  const double n = static_cast<double>(fit.points);
  const double sxx = normal(0, 0) / n - std::pow(normal(0, 2) / n, 2);
  const double szz = normal(1, 1) / n - std::pow(normal(1, 2) / n, 2);
  const double sxz = normal(0, 1) / n - (normal(0, 2) / n) * (normal(1, 2) / n);
  const double area_scale = std::pow(0.05 * r * r, 2);
  if (!(sxx * szz - sxz * sxz > area_scale)) return fit;
  const Eigen::Vector3d abc = normal.ldlt().solve(rhs);
  if (!abc.allFinite()) return fit;
  fit.ok = true;
  fit.a = abc.x();
  fit.b = abc.y();
  fit.c = abc.z();
  return fit;
}

double rms_from_plane(const PointIndex& map, const PlaneFit& fit, double x0, double z0, double y_low, double y_high,
                      double r) {
  double sum = 0.0;
  std::uint32_t n = 0;
  walk_column(map, x0, z0, y_low, y_high, r, [&](const Eigen::Vector3f& p) {
    // Vertical residual, scaled to the distance from the plane.
    const double e = (p.y() - (fit.a * (p.x() - x0) + fit.b * (p.z() - z0) + fit.c)) /
                     std::sqrt(1.0 + fit.a * fit.a + fit.b * fit.b);
    sum += e * e;
    ++n;
    return true;
  });
  return n > 0 ? std::sqrt(sum / n) : 0.0;
}

}  // namespace

void validate(const FloorParams& p) {
  using param_checks::positive;
  if (!(positive(p.patch_radius_m) && p.patch_radius_m <= 2.0)) {
    throw std::invalid_argument("floor: patch_radius_m must be > 0 and <= 2");
  }
  if (!(std::isfinite(p.min_points) && p.min_points >= 3.0)) throw std::invalid_argument("floor: min_points must be >= 3");
  if (!(std::isfinite(p.max_slope_deg) && p.max_slope_deg >= 0.0 && p.max_slope_deg <= 89.0)) {
    throw std::invalid_argument("floor: max_slope_deg must be in [0, 89]");
  }
  if (!positive(p.plane_tolerance_m)) throw std::invalid_argument("floor: plane_tolerance_m must be > 0");
  if (!positive(p.head_room_m)) throw std::invalid_argument("floor: head_room_m must be > 0");
}

FloorSample floor_below(const PointIndex& map, double x, double z, double y_top, double depth,
                        const FloorParams& params) {
  FloorSample out;
  const double r = params.patch_radius_m;
  // The highest point in the column: the slabs go from the top down, so the
  // first slab with a point holds it.
  double highest = -std::numeric_limits<double>::infinity();
  walk_column(map, x, z, y_top - depth, y_top, r, [&](const Eigen::Vector3f& p) {
    highest = std::max(highest, static_cast<double>(p.y()));
    return false;
  });
  if (!std::isfinite(highest)) return out;  // Gap
  out.kind = FloorKind::NotFloor;
  // The patch under it: as deep as the steepest allowed plane falls across
  // the column, plus the scan's noise. Failing that, the top level alone: a
  // column over a step's edge holds two levels, neither a plane with the
  // other. A slab that thin looks flat whatever is in it (points spread
  // evenly through 2 t have an RMS of 0.58 t), so the top level must be
  // flat to half the tolerance: a floor's scan noise passes, rubble not.
  const double tol = params.plane_tolerance_m;
  const double full_band = 2.0 * r * std::tan(params.max_slope_deg * kDegToRad) + 3.0 * tol;
  for (auto [band, max_rms] : {std::pair{full_band, tol}, std::pair{2.0 * tol, 0.5 * tol}}) {
    const double low = std::max(highest - band, y_top - depth);
    const PlaneFit fit = fit_plane(map, x, z, low, highest, r);
    out.points = fit.points;
    if (!fit.ok) continue;
    out.slope_deg = std::atan(std::hypot(fit.a, fit.b)) / kDegToRad;
    if (static_cast<double>(fit.points) < params.min_points || out.slope_deg > params.max_slope_deg) continue;
    if (rms_from_plane(map, fit, x, z, low, highest, r) > max_rms) continue;
    out.kind = FloorKind::Floor;
    out.height = fit.c;
    out.gradient = {fit.a, fit.b};
    return out;
  }
  return out;
}

std::uint32_t points_in_column(const PointIndex& map, double x, double z, double y_low, double y_high, double radius) {
  std::uint32_t n = 0;
  walk_column(map, x, z, y_low, y_high, radius, [&](const Eigen::Vector3f& p) {
    if (p.y() > y_low) ++n;
    return true;
  });
  return n;
}

std::optional<Eigen::Vector3d> first_hit(const PointIndex& map, const Ray& ray, double max_range, double radius) {
  // Slabs of the ray, each covered by one sphere; a point counts for the slab
  // its projection on the ray falls in, so the first slab with a hit has the first hit.
  const double slab = radius;
  const double sphere = std::sqrt(radius * radius + 0.25 * slab * slab) * (1.0 + 1e-9);
  const double r2 = radius * radius;
  for (double t0 = 0.0; t0 < max_range; t0 += slab) {
    const double t1 = std::min(max_range, t0 + slab);
    double best_t = std::numeric_limits<double>::infinity();
    Eigen::Vector3d best = Eigen::Vector3d::Zero();
    map.visit_within(ray.origin + ray.direction * (0.5 * (t0 + t1)), sphere, [&](const Eigen::Vector3f& p) {
      const Eigen::Vector3d v = p.cast<double>() - ray.origin;
      const double t = v.dot(ray.direction);
      if (t < t0 || t >= t1 || !(t < best_t)) return;
      if ((v - t * ray.direction).squaredNorm() > r2) return;
      best_t = t;
      best = p.cast<double>();
    });
    if (std::isfinite(best_t)) return best;
  }
  return std::nullopt;
}

bool ray_meets_floor(const PointIndex& map, const Ray& ray, double max_range, const FloorParams& params) {
  const std::optional<Eigen::Vector3d> hit = first_hit(map, ray, max_range, kHitRadiusM);
  if (!hit) return false;
  const double top = hit->y() + kHitRadiusM;
  return floor_below(map, hit->x(), hit->z(), top, top - hit->y() + params.patch_radius_m, params).kind ==
         FloorKind::Floor;
}

std::optional<LandingSpot> landing_spot(const PointIndex& map, const Ray& ray, double max_range,
                                        const FloorParams& params) {
  const std::optional<Eigen::Vector3d> hit = first_hit(map, ray, max_range, kHitRadiusM);
  if (!hit) return std::nullopt;
  // The floor where it hit, its plane, and where the ray meets that plane;
  // then the same from there, until the spot stops moving (a grazing ray's
  // hit lies well short of where it meets the floor: 0.6 m at 15 m).
  const double r = params.patch_radius_m;
  Eigen::Vector3d spot = *hit;
  FloorSample there;
  for (int pass = 0; pass < 4; ++pass) {
    const double top = spot.y() + (pass == 0 ? kHitRadiusM : kStepClearanceM);
    there = floor_below(map, spot.x(), spot.z(), top, top - spot.y() + r, params);
    if (there.kind != FloorKind::Floor) return std::nullopt;
    const Eigen::Vector3d on_plane(spot.x(), there.height, spot.z());
    const Eigen::Vector3d n(-there.gradient.x(), 1.0, -there.gradient.y());
    const double denom = n.dot(ray.direction);
    spot = on_plane;
    if (!(denom < -1e-9)) break;  // the ray runs along the floor: its column is the spot
    const double t = n.dot(on_plane - ray.origin) / denom;
    const Eigen::Vector3d meet = ray.origin + t * ray.direction;
    const double moved = std::hypot(meet.x() - spot.x(), meet.z() - spot.z());
    if (!(t >= 0.0 && t <= max_range) || moved > 2.0) break;
    spot = meet;
    if (moved < 1e-4) break;
  }
  there = floor_below(map, spot.x(), spot.z(), spot.y() + kStepClearanceM, kStepClearanceM + r, params);
  if (there.kind != FloorKind::Floor) return std::nullopt;
  spot.y() = there.height;
  // Head room: at most two stray points between a step's height and head height.
  if (points_in_column(map, spot.x(), spot.z(), spot.y() + kStepClearanceM, spot.y() + params.head_room_m, r) > 2) {
    return std::nullopt;
  }
  return LandingSpot{spot, there.slope_deg};
}

}  // namespace handloco
