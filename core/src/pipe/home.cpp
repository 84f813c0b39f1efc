#include "handloco/pipe/home.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "param_checks.hpp"

namespace handloco {
namespace {

constexpr double kNsPerMs = 1e6;
// The minimum-jerk profile's peaks per unit distance: speed 1.875 / T,
// acceleration 10 / √3 / T² (at τ = 1/2 ∓ √3/6).
constexpr double kPeakSpeed = 1.875;
constexpr double kPeakAcceleration = 5.7735;
// The glide stays this far under each cap, so that rounding and comfort's own
// measurement at the pivot never make a cap bind.
constexpr double kCapMargin = 0.8;

double minimum_jerk(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
}

}  // namespace

void validate(const HomeParams& params) {
  using param_checks::positive;
  if (!positive(params.max_fist_ms) || !positive(params.window_ms) || !positive(params.glide_ms)) {
    throw std::invalid_argument("home: max_fist_ms, window_ms and glide_ms must be > 0");
  }
  if (!positive(params.max_wrist_travel_m)) throw std::invalid_argument("home: max_wrist_travel_m must be > 0");
  if (!(positive(params.min_median_fist_probability) && params.min_median_fist_probability <= 1.0)) {
    throw std::invalid_argument("home: min_median_fist_probability must be in (0, 1]");
  }
  const auto non_negative = [](double x) { return std::isfinite(x) && x >= 0.0; };
  if (!non_negative(params.robot_behind_m) || !non_negative(params.robot_above_m)) {
    throw std::invalid_argument("home: robot_behind_m and robot_above_m must be >= 0");
  }
}

std::string_view home_target_name(HomeTarget target) { return target == HomeTarget::Robot ? "robot" : "view"; }

std::optional<HomeTarget> home_target_from_name(std::string_view name) {
  if (name == "view") return HomeTarget::View;
  if (name == "robot") return HomeTarget::Robot;
  return std::nullopt;
}

namespace {

// `v` laid flat (y = 0) and of unit length; nullopt when it is (nearly) vertical.
std::optional<Eigen::Vector3d> flat(Eigen::Vector3d v) {
  v.y() = 0.0;
  const double length = v.norm();
  if (!(length > 1e-6)) return std::nullopt;
  return v / length;
}

}  // namespace

std::optional<Pose> view_behind_robot(const Pose& robot_base, const Pose* head, const HomeParams& params) {
  Eigen::Vector3d heading = robot_base.orientation * Eigen::Vector3d::UnitX();
  const std::optional<Eigen::Vector3d> forward = flat(heading);
  if (!forward) return std::nullopt;
  const Eigen::Vector3d eye =
      robot_base.position - params.robot_behind_m * *forward + params.robot_above_m * Eigen::Vector3d::UnitY();
  // The head's own gaze, laid flat, is turned onto the heading; a head looking
  // straight down or up keeps its tracking space's −Z as its gaze.
  const Eigen::Vector3d gaze = head ? flat(head->orientation * -Eigen::Vector3d::UnitZ()).value_or(-Eigen::Vector3d::UnitZ())
                                    : -Eigen::Vector3d::UnitZ();
  const double yaw = std::atan2(gaze.z() * forward->x() - gaze.x() * forward->z(),  // about +Y, gaze -> forward
                                gaze.x() * forward->x() + gaze.z() * forward->z());
  Pose view;
  view.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d head_position = head ? head->position : Eigen::Vector3d::Zero();
  view.position = eye - view.orientation * head_position;
  return view;
}

HomeGesture::HomeGesture(HomeParams params) : params_(params) { validate(params_); }

void HomeGesture::reset() { phase_ = Phase::Idle; }

void HomeGesture::begin_fist(Phase phase, const HomeEvidence& e) {
  phase_ = phase;
  fist_onset_ns_ = e.t_ns;
  fist_wrist_ = *e.wrist;
  fist_frames_ = 0;
  add_fist_frame(e.p_fist);
  if (phase == Phase::FirstFist) first_onset_ns_ = e.t_ns;
}

bool HomeGesture::within_window(std::int64_t t_ns) const {
  return static_cast<double>(t_ns - first_onset_ns_) <= params_.window_ms * kNsPerMs;
}

void HomeGesture::add_fist_frame(double p_fist) {
  if (fist_frames_ < fist_p_.size()) fist_p_[fist_frames_++] = p_fist;
}

bool HomeGesture::clear_fist() {
  if (fist_frames_ == 0) return false;
  // The lower median (in place: the frames are not needed afterwards).
  const auto middle = fist_p_.begin() + static_cast<std::ptrdiff_t>((fist_frames_ - 1) / 2);
  std::nth_element(fist_p_.begin(), middle, fist_p_.begin() + static_cast<std::ptrdiff_t>(fist_frames_));
  return *middle >= params_.min_median_fist_probability;
}

bool HomeGesture::update(const HomeEvidence& e) {
  if (!params_.enabled) return false;
  const bool in_fist = phase_ == Phase::FirstFist || phase_ == Phase::SecondFist;
  if (e.gated) {
    // No evidence; only the clock runs (a fist still ends up too long, a window still closes).
    if (in_fist && static_cast<double>(e.t_ns - fist_onset_ns_) > params_.max_fist_ms * kNsPerMs) {
      phase_ = Phase::Spoiled;
    }
    return false;
  }
  const bool fist = e.requested == Mode::Translation;
  switch (phase_) {
    case Phase::Idle:
      if (fist && e.wrist != nullptr) begin_fist(Phase::FirstFist, e);
      return false;
    case Phase::Spoiled:
      // A long or moving fist is a working fist: wait for the hand to let go of it.
      if (!fist) phase_ = Phase::Idle;
      return false;
    case Phase::FirstFist:
    case Phase::SecondFist: {
      if (fist) {
        const bool still = e.wrist != nullptr && (*e.wrist - fist_wrist_).norm() <= params_.max_wrist_travel_m;
        const bool short_fist = static_cast<double>(e.t_ns - fist_onset_ns_) <= params_.max_fist_ms * kNsPerMs;
        if (!still || !short_fist || !within_window(e.t_ns)) phase_ = Phase::Spoiled;
        add_fist_frame(e.p_fist);
        return false;
      }
      // Released: into pointing, too late, or an unclear fist ends the attempt.
      if (e.requested == Mode::Rotation || !within_window(e.t_ns) || !clear_fist()) {
        phase_ = Phase::Idle;
        return false;
      }
      if (phase_ == Phase::FirstFist) {
        phase_ = Phase::Between;
        return false;
      }
      phase_ = Phase::Idle;
      return true;  // the second short, still, clear fist let go in time
    }
    case Phase::Between:
      if (e.requested == Mode::Rotation) {
        phase_ = Phase::Idle;
      } else if (fist && e.wrist != nullptr) {
        // Too late for a second fist: this one may be the first of a new pair.
        begin_fist(within_window(e.t_ns) ? Phase::SecondFist : Phase::FirstFist, e);
      } else if (!within_window(e.t_ns)) {
        phase_ = Phase::Idle;
      }
      return false;
  }
  return false;
}

void HomeGlide::start(const Pose& from, const Pose& to, const Eigen::Vector3d* head, const HomeParams& params,
                      const ComfortParams& caps) {
  from_ = from;
  to_ = to;
  home_ = to;
  if (to_.orientation.coeffs().dot(from_.orientation.coeffs()) < 0.0) to_.orientation.coeffs() *= -1.0;  // short way
  head_ = head != nullptr && head->allFinite() ? *head : Eigen::Vector3d::Zero();
  const double distance = ((to_.position + to_.orientation * head_) - (from_.position + from_.orientation * head_)).norm();
  const double angle = from_.orientation.angularDistance(to_.orientation);
  double duration = params.glide_ms * 1e-3;
  if (caps.enabled) {
    duration = std::max({duration, kPeakSpeed * distance / (kCapMargin * caps.max_linear_speed_mps),
                         std::sqrt(kPeakAcceleration * distance / (kCapMargin * caps.max_linear_acceleration_mps2)),
                         kPeakSpeed * angle / (kCapMargin * caps.max_angular_speed_dps * std::numbers::pi / 180.0)});
  }
  duration_s_ = duration;
  elapsed_s_ = 0.0;
  active_ = true;
}

Pose HomeGlide::advance(double dt_s) {
  elapsed_s_ += std::isfinite(dt_s) ? std::max(dt_s, 0.0) : 0.0;
  if (elapsed_s_ >= duration_s_) {
    active_ = false;
    return home_;  // as given, bit for bit (to_ may be its sign-flipped twin)
  }
  const double s = minimum_jerk(elapsed_s_ / duration_s_);
  const Eigen::Vector3d eye_from = from_.position + from_.orientation * head_;
  const Eigen::Vector3d eye_to = to_.position + to_.orientation * head_;
  Pose view;
  view.orientation = from_.orientation.slerp(s, to_.orientation).normalized();
  view.position = eye_from + s * (eye_to - eye_from) - view.orientation * head_;
  return view;
}

}  // namespace handloco
