// The One Euro filter; see one_euro.hpp for the equations.

#include "handloco/pipe/one_euro.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace handloco {

double one_euro_alpha(double cutoff_hz, double dt_s) {
  const double tau = 1.0 / (2.0 * std::numbers::pi * cutoff_hz);
  return 1.0 / (1.0 + tau / dt_s);
}

Eigen::Vector3d quaternion_log(const Eigen::Quaterniond& q_in) {
  // The shortest arc: q and -q are one rotation; take the one with w >= 0.
  const Eigen::Quaterniond q = q_in.w() < 0.0 ? Eigen::Quaterniond(-q_in.coeffs()) : q_in;
  const Eigen::Vector3d v = q.vec();
  const double n = v.norm();
  if (n < 1e-12) return 2.0 * v / std::max(q.w(), 1e-300);  // angle ~ 2 n / w
  return v * (2.0 * std::atan2(n, q.w()) / n);
}

Eigen::Quaterniond quaternion_exp(const Eigen::Vector3d& r) {
  const double angle = r.norm();
  // sin(angle/2)/angle, with its series near 0 (no 0/0).
  const double k = angle < 1e-8 ? 0.5 - angle * angle / 48.0 : std::sin(0.5 * angle) / angle;
  Eigen::Quaterniond q;
  q.w() = std::cos(0.5 * angle);
  q.vec() = k * r;
  return q.normalized();
}

PoseSmoother::PoseSmoother(PoseSmoothingParams params)
    : params_(params), position_(params.position), orientation_(params.orientation) {}

const Pose& PoseSmoother::filter(const Pose& raw, double dt_s) {
  if (!params_.enabled) {
    out_ = raw;
    return out_;
  }
  out_.position = position_.filter(raw.position, dt_s);
  out_.orientation = orientation_.filter(raw.orientation, dt_s);
  return out_;
}

void PoseSmoother::reset() {
  position_.reset();
  orientation_.reset();
}

}  // namespace handloco
