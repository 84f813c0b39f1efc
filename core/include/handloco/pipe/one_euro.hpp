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

#include "handloco/hand/hand_frame.hpp"

namespace handloco {

struct OneEuroParams {
  double min_cutoff_hz = 1.0;         // cutoff of a still signal (> 0)
  double beta = 0.0;                  // cutoff increase per unit of speed (>= 0): Hz per m/s or per rad/s
  double derivative_cutoff_hz = 1.0;  // cutoff of the speed estimate (> 0)
};

// alpha for cutoff `cutoff_hz` and sample interval `dt_s` (both > 0).
double one_euro_alpha(double cutoff_hz, double dt_s);

class OneEuroVector3 {
 public:
  explicit OneEuroVector3(OneEuroParams params = {}) : params_(params) {}
  // The first sample after construction or reset() is returned unchanged.
  const Eigen::Vector3d& filter(const Eigen::Vector3d& x, double dt_s);
  void reset() { primed_ = false; }
  bool primed() const { return primed_; }
  const Eigen::Vector3d& value() const { return x_hat_; }
  const OneEuroParams& params() const { return params_; }

 private:
  OneEuroParams params_;
  bool primed_ = false;
  Eigen::Vector3d x_hat_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d dx_hat_ = Eigen::Vector3d::Zero();
};

class OneEuroQuaternion {
 public:
  explicit OneEuroQuaternion(OneEuroParams params = {}) : params_(params) {}
  // q must be unit. The first sample after construction or reset() is returned unchanged.
  const Eigen::Quaterniond& filter(const Eigen::Quaterniond& q, double dt_s);
  void reset() { primed_ = false; }
  bool primed() const { return primed_; }
  const Eigen::Quaterniond& value() const { return q_hat_; }
  const OneEuroParams& params() const { return params_; }

 private:
  OneEuroParams params_;
  bool primed_ = false;
  Eigen::Quaterniond q_hat_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_hat_ = Eigen::Vector3d::Zero();  // rad/s
};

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

// The log and exp maps between unit quaternions and rotation vectors
// (axis * angle, radians), for the shortest arc (|angle| <= pi).
Eigen::Vector3d quaternion_log(const Eigen::Quaterniond& q);
Eigen::Quaterniond quaternion_exp(const Eigen::Vector3d& rotation_vector);

}  // namespace handloco
