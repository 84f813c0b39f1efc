#include "handloco/pipe/teleport.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "param_checks.hpp"

namespace handloco {
namespace {

double elapsed_ms(std::int64_t from_ns, std::int64_t to_ns) { return static_cast<double>(to_ns - from_ns) * 1e-6; }

// A tracking-space ray seen through the view (world-from-tracking).
Ray in_world(const Ray& r, const Pose& view) {
  return Ray{view.position + view.orientation * r.origin, (view.orientation * r.direction).normalized()};
}

}  // namespace

void validate(const TeleportParams& p) {
  using param_checks::positive;
  for (auto [value, name] : {std::pair{p.dwell_ms, "dwell_ms"}, std::pair{p.max_aim_turn_deg, "max_aim_turn_deg"},
                             std::pair{p.max_aim_travel_m, "max_aim_travel_m"},
                             std::pair{p.commit_window_ms, "commit_window_ms"}, std::pair{p.max_fist_ms, "max_fist_ms"},
                             std::pair{p.max_fist_travel_m, "max_fist_travel_m"}, std::pair{p.max_range_m, "max_range_m"}}) {
    if (!positive(value)) throw std::invalid_argument(std::string("teleport: ") + name + " must be > 0");
  }
  if (!(std::isfinite(p.max_slope_deg) && p.max_slope_deg >= 0.0 && p.max_slope_deg <= 89.0)) {
    throw std::invalid_argument("teleport: max_slope_deg must be in [0, 89]");
  }
  if (!(std::isfinite(p.fade_ms) && p.fade_ms >= 0.0 && p.fade_ms <= 5000.0)) {
    throw std::invalid_argument("teleport: fade_ms must be in [0, 5000]");
  }
  if (!(std::isfinite(p.fade_vignette) && p.fade_vignette >= 0.0 && p.fade_vignette <= 1.0)) {
    throw std::invalid_argument("teleport: fade_vignette must be in [0, 1]");
  }
}

namespace {
PoseSmoothingParams aim_low_pass() {
  PoseSmoothingParams p;
  p.enabled = true;
  p.position = {kAimCutoffHz, 0.0, 1.0};
  p.orientation = {kAimCutoffHz, 0.0, 1.0};
  return p;
}
}  // namespace

Teleport::Teleport(TeleportParams params, FloorParams floor)
    : params_(params), floor_(floor), wrist_smoother_(aim_low_pass()) {
  floor_.max_slope_deg = params_.max_slope_deg;
}

bool Teleport::smooth(const TeleportEvidence& e) {
  if (e.wrist == nullptr || e.index_ray == nullptr) {
    smoothing_ = false;
    return false;
  }
  const Eigen::Quaterniond to_wrist = e.wrist->orientation.conjugate();
  const Ray local{to_wrist * (e.index_ray->origin - e.wrist->position), to_wrist * e.index_ray->direction};
  if (!smoothing_) {
    wrist_smoother_.reset();
    wrist_ = wrist_smoother_.filter(*e.wrist, 0.0);
    local_ray_ = local;
    smoothing_ = true;
  } else {
    const double dt = std::max(0.0, static_cast<double>(e.t_ns - last_ns_) * 1e-9);
    wrist_ = wrist_smoother_.filter(*e.wrist, dt);
    const double alpha = 1.0 - std::exp(-2.0 * std::numbers::pi * kAimCutoffHz * dt);
    local_ray_.origin += alpha * (local.origin - local_ray_.origin);
    local_ray_.direction = (local_ray_.direction + alpha * (local.direction - local_ray_.direction)).normalized();
  }
  last_ns_ = e.t_ns;
  return true;
}

bool Teleport::steady(const Pose& wrist, const Pose& reference, double max_turn_deg, double max_travel_m) const {
  const double w = std::min(1.0, std::abs((reference.orientation.conjugate() * wrist.orientation).normalized().w()));
  const double turn_deg = 2.0 * std::acos(w) * 180.0 / std::numbers::pi;
  return turn_deg <= max_turn_deg && (wrist.position - reference.position).norm() <= max_travel_m;
}

std::optional<LandingSpot> Teleport::aim(const PointIndex& map, const Ray& r, const Pose& view) const {
  return landing_spot(map, in_world(r, view), params_.max_range_m, floor_);
}

void Teleport::cancel() { phase_ = TeleportPhase::Idle; }

void Teleport::reset() {
  if (phase_ != TeleportPhase::Blinking) cancel();
}

const TeleportOutput& Teleport::update(const PointIndex& map, const TeleportEvidence& e) {
  const std::int64_t t = e.t_ns;
  out_ = TeleportOutput{};
  const auto finish = [this]() -> const TeleportOutput& {
    out_.phase = phase_;
    out_.holds_view = phase_ == TeleportPhase::Armed || phase_ == TeleportPhase::Released ||
                      phase_ == TeleportPhase::Squeezing || phase_ == TeleportPhase::Blinking;
    const bool shown = out_.holds_view && !(phase_ == TeleportPhase::Blinking && jumped_);
    if (shown) out_.marker = spot_;
    return out_;
  };
  const auto start_blink = [&] {
    out_.committed = true;
    phase_ = TeleportPhase::Blinking;
    since_ns_ = t;
    jumped_ = false;
  };

  if (phase_ == TeleportPhase::Blinking) {
    const double ms = elapsed_ms(since_ns_, t);
    const double half = 0.5 * params_.fade_ms;
    if (!jumped_ && ms >= half) {
      out_.jump_to = spot_;
      jumped_ = true;
    }
    out_.fade = half > 0.0 ? std::clamp(ms < half ? ms / half : 1.0 - (ms - half) / half, 0.0, 1.0) : 0.0;
    if (jumped_ && ms >= params_.fade_ms) phase_ = TeleportPhase::Idle;
    return finish();
  }
  if (e.gated) return finish();  // no evidence either way: the phase and its clocks hold

  const bool pointing = e.requested == Mode::Rotation;
  const bool fist = e.requested == Mode::Translation;
  // The low pass runs while the hand points (aiming, armed); a fist's curled
  // index is no aim, and the next pointing starts it afresh.
  const bool aiming_phase = phase_ == TeleportPhase::Idle || phase_ == TeleportPhase::Aiming ||
                            phase_ == TeleportPhase::Armed || phase_ == TeleportPhase::Released;
  if (phase_ == TeleportPhase::Idle && !pointing) smoothing_ = false;
  const bool have_aim = pointing && aiming_phase && smooth(e);
  switch (phase_) {
    case TeleportPhase::Idle:
    case TeleportPhase::Aiming: {
      if (!pointing) {
        phase_ = TeleportPhase::Idle;
        break;
      }
      const bool usable = have_aim && e.view;
      const Ray tracking_ray{wrist_.position + wrist_.orientation * local_ray_.origin,
                             wrist_.orientation * local_ray_.direction};
      const std::optional<LandingSpot> spot = usable ? aim(map, tracking_ray, *e.view) : std::nullopt;
      const bool held = phase_ == TeleportPhase::Aiming && spot &&
                        steady(wrist_, wrist_ref_, params_.max_aim_turn_deg, params_.max_aim_travel_m);
      if (!held) {
        // The dwell (re)starts here: from this wrist, if the aim lands.
        phase_ = spot ? TeleportPhase::Aiming : TeleportPhase::Idle;  // Idle: tried again next step
        since_ns_ = t;
        wrist_ref_ = wrist_;
        break;
      }
      if (elapsed_ms(since_ns_, t) >= params_.dwell_ms) {
        phase_ = TeleportPhase::Armed;
        spot_ = spot->point;
        wrist_ref_ = wrist_;
        armed_view_ = *e.view;
        ray_in_wrist_ = local_ray_;
      }
      break;
    }
    case TeleportPhase::Armed:
    case TeleportPhase::Released: {
      if (fist) {
        if (phase_ == TeleportPhase::Armed) released_ns_ = t;  // straight from the point to the fist
        phase_ = TeleportPhase::Squeezing;
        since_ns_ = t;
        if (e.wrist) squeeze_wrist_ = *e.wrist;
        squeeze_has_wrist_ = e.wrist != nullptr;
        break;
      }
      if (pointing) {
        // Held (or back after a flicker of the filter): the wrist and its ray must stay on the aim.
        bool kept = have_aim && steady(wrist_, wrist_ref_, params_.max_aim_turn_deg, params_.max_aim_travel_m);
        if (kept) {
          const Ray carried{wrist_.position + wrist_.orientation * ray_in_wrist_.origin,
                            wrist_.orientation * ray_in_wrist_.direction};
          kept = ray_meets_floor(map, in_world(carried, armed_view_), params_.max_range_m, floor_);
        }
        if (!kept) {
          cancel();
          break;
        }
        phase_ = TeleportPhase::Armed;
        break;
      }
      if (phase_ == TeleportPhase::Armed) {
        phase_ = TeleportPhase::Released;
        released_ns_ = t;
      } else if (elapsed_ms(released_ns_, t) > params_.commit_window_ms) {
        cancel();
      }
      break;
    }
    case TeleportPhase::Squeezing: {
      if (fist) {
        const bool still = !squeeze_has_wrist_ || !e.wrist ||
                           (e.wrist->position - squeeze_wrist_.position).norm() <= params_.max_fist_travel_m;
        if (elapsed_ms(since_ns_, t) > params_.max_fist_ms || !still) cancel();  // a working fist
        break;
      }
      if (elapsed_ms(released_ns_, t) <= params_.commit_window_ms) {
        start_blink();
        if (params_.fade_ms <= 0.0) {
          out_.jump_to = spot_;
          jumped_ = true;
          phase_ = TeleportPhase::Idle;
        }
      } else {
        cancel();
      }
      break;
    }
    case TeleportPhase::Blinking:
      break;
  }
  return finish();
}

}  // namespace handloco
