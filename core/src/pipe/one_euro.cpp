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

const Eigen::Vector3d& OneEuroVector3::filter(const Eigen::Vector3d& x, double dt_s) {
  if (!primed_) {
    x_hat_ = x;
    dx_hat_.setZero();
    primed_ = true;
    return x_hat_;
  }
  if (!(dt_s > 0.0)) return x_hat_;  // repeated or backwards time: nothing new to learn
  const Eigen::Vector3d dx = (x - x_hat_) / dt_s;
  dx_hat_ += one_euro_alpha(params_.derivative_cutoff_hz, dt_s) * (dx - dx_hat_);
  const double cutoff = params_.min_cutoff_hz + params_.beta * dx_hat_.norm();
  x_hat_ += one_euro_alpha(cutoff, dt_s) * (x - x_hat_);
  return x_hat_;
}

const Eigen::Quaterniond& OneEuroQuaternion::filter(const Eigen::Quaterniond& q, double dt_s) {
  if (!primed_) {
    q_hat_ = q;
    omega_hat_.setZero();
    primed_ = true;
    return q_hat_;
  }
  if (!(dt_s > 0.0)) return q_hat_;
  // The rotation still to go, in the previous output's body frame.
  const Eigen::Vector3d e = quaternion_log(q_hat_.conjugate() * q);
  const Eigen::Vector3d omega = e / dt_s;
  omega_hat_ += one_euro_alpha(params_.derivative_cutoff_hz, dt_s) * (omega - omega_hat_);
  const double cutoff = params_.min_cutoff_hz + params_.beta * omega_hat_.norm();
  q_hat_ = (q_hat_ * quaternion_exp(one_euro_alpha(cutoff, dt_s) * e)).normalized();
  return q_hat_;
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
