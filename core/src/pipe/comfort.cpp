// The comfort stage; comfort.hpp has the rules, docs/comfort.md the defaults.

#include "handloco/pipe/comfort.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>

#include "handloco/pipe/one_euro.hpp"
#include "param_checks.hpp"

namespace handloco {
namespace {

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

bool same_bits(const Pose& a, const Pose& b) {
  return std::memcmp(a.position.data(), b.position.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(a.orientation.coeffs().data(), b.orientation.coeffs().data(), 4 * sizeof(double)) == 0;
}

double ramp(double x, double start, double full) { return std::clamp((x - start) / (full - start), 0.0, 1.0); }

Pose checked(const Pose& view) {
  const double n = view.orientation.norm();
  if (!view.position.allFinite() || !view.orientation.coeffs().allFinite() || !(n > 1e-6) || !std::isfinite(n)) {
    throw std::invalid_argument("comfort: view pose is non-finite or has a degenerate orientation");
  }
  Pose out = view;
  out.orientation.coeffs() /= n;
  return out;
}

}  // namespace

void validate(const ComfortParams& p) {
  using param_checks::positive;
  const auto fail = [](const std::string& what) { throw std::invalid_argument("comfort: " + what); };
  if (!positive(p.max_linear_speed_mps)) fail("max_linear_speed_mps must be > 0");
  if (!positive(p.max_linear_acceleration_mps2)) fail("max_linear_acceleration_mps2 must be > 0");
  if (!positive(p.max_angular_speed_dps)) fail("max_angular_speed_dps must be > 0");
  const VignetteParams& v = p.vignette;
  param_checks::check_speed_ramp("vignette ", v.start_linear_speed_mps, "start_linear_speed_mps",
                                 v.full_linear_speed_mps, "full_linear_speed_mps", fail);
  param_checks::check_speed_ramp("vignette ", v.start_angular_speed_dps, "start_angular_speed_dps",
                                 v.full_angular_speed_dps, "full_angular_speed_dps", fail);
}

double vignette_strength(const VignetteParams& p, double linear_speed_mps, double angular_speed_dps) {
  if (!p.enabled) return 0.0;
  const double linear = ramp(linear_speed_mps, p.start_linear_speed_mps, p.full_linear_speed_mps);
  const double angular = ramp(angular_speed_dps, p.start_angular_speed_dps, p.full_angular_speed_dps);
  const double s = std::max(linear, angular);
  return std::isfinite(s) ? s : 1.0;
}

ComfortLimiter::ComfortLimiter(ComfortParams params, Pose initial_view) : params_(params) {
  validate(params_);
  reset(initial_view);
}

void ComfortLimiter::reset(const Pose& view) {
  out_ = {};
  out_.view = checked(view);
  previous_target_ = out_.view;
  velocity_.setZero();
  in_sync_ = true;
  resting_ = true;
}

void ComfortLimiter::resync() {
  previous_target_ = out_.view;
  in_sync_ = true;
}

void ComfortLimiter::displace(const Eigen::Vector3d& offset) {
  out_.view.position += offset;
  previous_target_.position += offset;
  const double length = offset.norm();
  if (!(length > 0.0)) return;
  const Eigen::Vector3d push = offset / length;
  const double against = velocity_.dot(push);
  if (against < 0.0) velocity_ -= against * push;
}

const ComfortOutput& ComfortLimiter::update(const Pose& target, Mode mode, const Eigen::Vector3d& pivot, double dt_s) {
  out_.limited = false;
  const bool engaged = mode != Mode::Fixed;
  const bool target_moved = !same_bits(target, previous_target_);
  const Eigen::Vector3d p = pivot.allFinite() ? pivot : Eigen::Vector3d::Zero();
  const double dt = std::isfinite(dt_s) ? std::max(dt_s, 0.0) : 0.0;

  // The target's motion this frame, in tracking axes: u at the pivot, r the turn.
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
  bool turned = false;
  if (target_moved && (engaged || !params_.enabled)) {
    const Eigen::Vector3d h_now = target.position + target.orientation * p;
    const Eigen::Vector3d h_before = previous_target_.position + previous_target_.orientation * p;
    u = previous_target_.orientation.conjugate() * (h_now - h_before);
    if (!same_bits(Pose{Eigen::Vector3d::Zero(), target.orientation},
                   Pose{Eigen::Vector3d::Zero(), previous_target_.orientation})) {
      r = (previous_target_.orientation.conjugate() * target.orientation).normalized();
      turned = true;
    }
  }
  const double turn = turned ? quaternion_log(r).norm() : 0.0;  // radians

  if (!params_.enabled) {
    // Pass-through: measure only.
    if (dt > 0.0) {
      out_.linear_speed_mps = u.norm() / dt;
      out_.angular_speed_dps = turn / dt * kDegreesPerRadian;
    }
    out_.view = target;
    previous_target_ = target;
    out_.vignette = 0.0;
    resting_ = !engaged;
    return out_;
  }

  previous_target_ = target;
  if (!(dt > 0.0)) {
    // No time passes: nothing may move. What the target did is dropped.
    if (target_moved && engaged) {
      in_sync_ = false;
      out_.limited = true;
    }
    return out_;
  }

  // Linear: the commanded pivot velocity, through the displayed orientation.
  const Eigen::Vector3d commanded = (out_.view.orientation * u) / dt;
  Eigen::Vector3d desired = commanded;
  const double vmax = params_.max_linear_speed_mps;
  if (desired.norm() > vmax) desired *= vmax / desired.norm();
  Eigen::Vector3d velocity;
  if (!engaged && !params_.decelerate_on_stop) {
    velocity.setZero();
  } else {
    Eigen::Vector3d dv = desired - velocity_;
    const double dv_max = params_.max_linear_acceleration_mps2 * dt;
    if (dv.norm() > dv_max) dv *= dv_max / dv.norm();
    velocity = velocity_ + dv;
    if (dv.norm() >= (desired - velocity_).norm()) velocity = desired;  // reached: no rounding residue
  }
  // Angular: cut the turn to the cap.
  const double turn_max = params_.max_angular_speed_dps / kDegreesPerRadian * dt;
  double applied_turn = turn;
  if (turn > turn_max) {
    r = quaternion_exp(quaternion_log(r) * (turn_max / turn));
    applied_turn = turn_max;
  }

  const bool linear_exact = velocity == commanded;
  const bool angular_exact = applied_turn == turn;
  // In Fixed the target's own motion is never shown (nothing is commanded).
  const bool target_shown = engaged || !target_moved;
  if (in_sync_ && target_shown && linear_exact && angular_exact) {
    // No cap binds: show the target itself, bit for bit.
    out_.view = target;
  } else {
    out_.limited = true;
    in_sync_ = false;
    const bool rotate = turned && applied_turn > 0.0;
    const bool move = velocity.squaredNorm() > 0.0;
    if (rotate || move) {
      // Integrate about the pivot: H_D' = H_D + v dt, q_D' = q_D r, P_D' = H_D' − R_D' p.
      const Eigen::Vector3d h = out_.view.position + out_.view.orientation * p + velocity * dt;
      const Eigen::Quaterniond q = rotate ? (out_.view.orientation * r).normalized() : out_.view.orientation;
      const Eigen::Vector3d position = h - q * p;
      if (position.allFinite() && q.coeffs().allFinite()) {  // absurd inputs: hold rather than poison
        out_.view.position = position;
        out_.view.orientation = q;
      } else {
        velocity.setZero();
      }
    }
  }
  velocity_ = velocity;
  resting_ = !engaged && velocity_.squaredNorm() == 0.0;
  out_.linear_speed_mps = velocity_.norm();
  out_.angular_speed_dps = applied_turn / dt * kDegreesPerRadian;
  out_.vignette = vignette_strength(params_.vignette, out_.linear_speed_mps, out_.angular_speed_dps);
  return out_;
}

}  // namespace handloco
