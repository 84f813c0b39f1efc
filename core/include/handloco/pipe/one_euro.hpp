#pragma once
// The One Euro filter (Casiez, Roussel, Vogel: "1€ Filter: A Simple Speed-based
// Low-pass Filter for Noisy Input in Interactive Systems", CHI 2012) on the
// wrist pose that drives locomotion.
//
// A first-order low-pass whose cutoff rises with speed: a still hand is
// smoothed hard (no jitter), a fast one lightly (little lag). Per sample, with
// Te the time since the previous sample:
//   alpha(fc)  = 1 / (1 + tau / Te),  tau = 1 / (2 pi fc)
//   dx         = (x - x̂_prev) / Te                 raw speed against the last output
//   dx̂         = dx̂_prev + alpha(d_cutoff) (dx - dx̂_prev)
//   fc         = min_cutoff + beta |dx̂|
//   x̂          = x̂_prev + alpha(fc) (x - x̂_prev)
// Positions are filtered as one 3-vector (one cutoff from the speed |dx̂|, so
// the filter is isotropic). Orientations are filtered in the local log map of
// the previous output: e = log(q̂_prev⁻¹ q) is the rotation still to go (a
// 3-vector, radians), dx = e / Te the angular speed, and the update is
// q̂ = q̂_prev exp(alpha e), i.e. a slerp by alpha along the shortest arc (q
// is first put in q̂_prev's hemisphere). That is the scalar filter applied
// along the geodesic, never a component-wise average of quaternions.
//
// Time: a sample whose Te <= 0 (a repeated or backwards timestamp) changes
// nothing and returns the previous output. The caller resets the filter on
// every re-anchor and after a time gap (Pipeline does both), so a large Te
// never meets a stale state. No allocation; double precision.

#include <Eigen/Geometry>
#include <cstdint>
#include <type_traits>

#include "handloco/hand/hand_frame.hpp"

namespace handloco {

struct OneEuroParams {
  double min_cutoff_hz = 1.0;         // cutoff of a still signal (> 0)
  double beta = 0.0;                  // cutoff increase per unit of speed (>= 0): Hz per m/s or per rad/s
  double derivative_cutoff_hz = 1.0;  // cutoff of the speed estimate (> 0)
};

// alpha for cutoff `cutoff_hz` and sample interval `dt_s` (both > 0).
double one_euro_alpha(double cutoff_hz, double dt_s);

// The log and exp maps between unit quaternions and rotation vectors
// (axis * angle, radians), for the shortest arc (|angle| <= pi).
Eigen::Vector3d quaternion_log(const Eigen::Quaterniond& q);
Eigen::Quaterniond quaternion_exp(const Eigen::Vector3d& rotation_vector);

// What the filter needs of a value type: the 3-vector from one value to
// another (its norm per second is the speed), and a value moved by part of it.
namespace one_euro_detail {
inline Eigen::Vector3d difference(const Eigen::Vector3d& from, const Eigen::Vector3d& to) { return to - from; }
inline Eigen::Vector3d advanced(const Eigen::Vector3d& from, const Eigen::Vector3d& step) { return from + step; }
// The rotation still to go, in `from`'s body frame; the step is a slerp along it.
inline Eigen::Vector3d difference(const Eigen::Quaterniond& from, const Eigen::Quaterniond& to) {
  return quaternion_log(from.conjugate() * to);
}
inline Eigen::Quaterniond advanced(const Eigen::Quaterniond& from, const Eigen::Vector3d& step) {
  return (from * quaternion_exp(step)).normalized();
}
}  // namespace one_euro_detail

// One filter over positions (Eigen::Vector3d, speed in m/s) or unit
// orientations (Eigen::Quaterniond, speed in rad/s): the equations above,
// with dx = difference(x̂_prev, x) / Te and x̂ = advanced(x̂_prev, alpha dx Te).
template <typename Value>
class OneEuroFilter {
 public:
  explicit OneEuroFilter(OneEuroParams params = {}) : params_(params) {}
  // The first sample after construction or reset() is returned unchanged
  // (an orientation must be unit).
  const Value& filter(const Value& x, double dt_s) {
    if (!primed_) {
      x_hat_ = x;
      rate_hat_.setZero();
      primed_ = true;
      return x_hat_;
    }
    if (!(dt_s > 0.0)) return x_hat_;  // repeated or backwards time: nothing new to learn
    const Eigen::Vector3d to_go = one_euro_detail::difference(x_hat_, x);
    rate_hat_ += one_euro_alpha(params_.derivative_cutoff_hz, dt_s) * (to_go / dt_s - rate_hat_);
    const double cutoff = params_.min_cutoff_hz + params_.beta * rate_hat_.norm();
    x_hat_ = one_euro_detail::advanced(x_hat_, one_euro_alpha(cutoff, dt_s) * to_go);
    return x_hat_;
  }
  void reset() { primed_ = false; }
  bool primed() const { return primed_; }
  const Value& value() const { return x_hat_; }
  const OneEuroParams& params() const { return params_; }

 private:
  OneEuroParams params_;
  bool primed_ = false;
  // Before the first sample: the zero vector or the identity rotation.
  Value x_hat_ = [] {
    if constexpr (std::is_same_v<Value, Eigen::Quaterniond>) {
      return Value::Identity();
    } else {
      return Value(Value::Zero());
    }
  }();
  Eigen::Vector3d rate_hat_ = Eigen::Vector3d::Zero();  // m/s or rad/s
};

using OneEuroVector3 = OneEuroFilter<Eigen::Vector3d>;
using OneEuroQuaternion = OneEuroFilter<Eigen::Quaterniond>;

struct PoseSmoothingParams {
  bool enabled = false;  // off: the raw wrist drives locomotion (the reference design)
  OneEuroParams position{1.0, 0.0, 1.0};     // beta in Hz per m/s
  OneEuroParams orientation{1.0, 0.0, 1.0};  // beta in Hz per rad/s
};

// Position and orientation of one rigid pose (the wrist). The input must be
// usable (finite, unit orientation): Pipeline only smooths a sanitised wrist.
class PoseSmoother {
 public:
  explicit PoseSmoother(PoseSmoothingParams params = {});
  // Disabled: returns `raw` as is. Otherwise the filtered pose.
  const Pose& filter(const Pose& raw, double dt_s);
  void reset();
  const PoseSmoothingParams& params() const { return params_; }

 private:
  PoseSmoothingParams params_;
  OneEuroVector3 position_;
  OneEuroQuaternion orientation_;
  Pose out_;
};

}  // namespace handloco
