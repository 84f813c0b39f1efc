#include "handloco/pipe/pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "handloco/io/input_error.hpp"
#include "param_checks.hpp"

namespace handloco {
namespace {

constexpr std::size_t index_of(Hand hand) { return static_cast<std::size_t>(hand); }

// A pose locomotion can use (finite, normalisable), normalised; nullopt if not.
std::optional<Pose> usable(const Pose& pose) {
  if (!pose.position.allFinite() || !pose.orientation.coeffs().allFinite()) return std::nullopt;
  const double n = pose.orientation.norm();
  if (!std::isfinite(n) || !(n > 1e-6)) return std::nullopt;
  Pose out = pose;
  out.orientation.coeffs() /= n;
  return out;
}

bool wrist_untracked(const HandFrame& frame) {
  const std::uint32_t tracked = location_flags::kPositionTracked | location_flags::kOrientationTracked;
  return (frame[Joint::Wrist].flags & tracked) != tracked;
}

}  // namespace

GestureClasses GestureClasses::of(const GestureModel& model, const std::string& source_name) {
  GestureClasses classes{model.class_index("fist"), model.class_index("pointing"),
                         model.class_index("unknown")};
  for (auto [index, name] : {std::pair{classes.fist, "fist"}, std::pair{classes.pointing, "pointing"},
                             std::pair{classes.unknown, "unknown"}}) {
    if (index < 0) {
      throw InputError(source_name, 0,
                       std::string("model has no class '") + name +
                           "': a locomotion model needs fist, pointing and unknown");
    }
  }
  return classes;
}

Mode mode_for_gesture(int gesture, const GestureClasses& classes) {
  if (gesture == classes.fist) return Mode::Translation;
  if (gesture == classes.pointing) return Mode::Rotation;
  return Mode::Fixed;
}

std::string_view hand_choice_name(HandChoice choice) {
  if (choice.is_either()) return "either";
  return hand_name(*choice.only());
}

std::optional<HandChoice> hand_choice_from_name(std::string_view name) {
  if (name == "either") return HandChoice::either();
  if (auto hand = hand_from_name(name)) return HandChoice(*hand);
  return std::nullopt;
}

void validate(const PipelineParams& params) {
  validate(params.locomotion);
  params.interlock.validate();
  validate(params.filter);
  validate(params.comfort);
  validate(params.collision);
  validate(params.orbit);
  validate(params.home);
  validate(params.floor);
  validate(params.teleport);
  validate(params.ground);
  validate(params.robot);
  using param_checks::positive;
  for (const OneEuroParams& p : {params.smoothing.position, params.smoothing.orientation}) {
    if (!positive(p.min_cutoff_hz) || !positive(p.derivative_cutoff_hz) || !(std::isfinite(p.beta) && p.beta >= 0.0)) {
      throw std::invalid_argument("smoothing: cutoffs must be > 0 and beta >= 0");
    }
  }
  if (!positive(params.timing.max_frame_gap_ms)) throw std::invalid_argument("timing: max_frame_gap_ms must be > 0");
  if (!(std::isfinite(params.handover_ms) && params.handover_ms >= 0.0)) {
    throw std::invalid_argument("handover_ms must be >= 0");
  }
}

Pose wrist_pose(const HandFrame& frame) {
  const JointPose& wrist = frame[Joint::Wrist];
  Pose pose;
  pose.position = wrist.position.cast<double>();
  pose.orientation = wrist.orientation.cast<double>();
  return pose;
}

namespace {
const PipelineParams& validated(const PipelineParams& params) {
  validate(params);
  return params;
}
}  // namespace

Pipeline::Pipeline(GestureModel model, const std::string& model_name, PipelineParams params,
                   Pose initial_view, std::shared_ptr<const PointIndex> map)
    : model_(std::move(model)),
      classes_(GestureClasses::of(model_, model_name)),
      features_(model_.feature_set),
      params_(validated(params)),
      channels_{Channel(params_), Channel(params_)},
      locomotion_(params_.locomotion, initial_view),
      smoother_(params_.smoothing),
      comfort_(params_.comfort, locomotion_.view()),
      map_(std::move(map)),
      home_gesture_(params_.home),
      teleport_(params_.teleport, params_.floor),
      ground_(params_.ground, params_.floor),
      home_view_(locomotion_.view()),
      feature_buffer_(features_.width()),
      probability_buffer_(model_.classes.size()) {
  if (map_ && params_.collision.enabled) collision_.emplace(params_.collision, map_);
  if (params_.home.view) set_home(*params_.home.view);
  result_.view = locomotion_.view();
}

void Pipeline::set_map(std::shared_ptr<const PointIndex> map) {
  map_ = std::move(map);
  collision_.reset();
  if (map_ && params_.collision.enabled) collision_.emplace(params_.collision, map_);
  // An orbit under way keeps its target: the point is where it was in the world,
  // and the next pointing picks in the new map.
}

void Pipeline::set_home(const Pose& view) {
  home_view_ = checked_view(view);  // as usable as a start view
}

void Pipeline::pick_orbit_target(const HandFrame* frame, Mode requested, bool gated) {
  // A gated frame (a tracking glitch the filter resumes from) neither ends the
  // engagement nor starts a new one: the target holds through it.
  if (gated) return;
  const bool new_pointing = requested == Mode::Rotation && previous_requested_ != Mode::Rotation;
  previous_requested_ = requested;
  if (requested != Mode::Rotation) orbit_target_.reset();
  if (!new_pointing || params_.orbit.pivot != RotationPivot::Pointed || !map_ || frame == nullptr) return;
  const std::optional<Ray> ray = pointing_ray(*frame);
  if (!ray) return;
  // Aimed in the world the operator sees: through the view shown last frame.
  const Pose& v = result_.view;
  orbit_target_ = pick_target(*map_, Ray{v.position + v.orientation * ray->origin, v.orientation * ray->direction},
                              params_.orbit);
}

std::optional<Pose> Pipeline::home_target(const Pose* head) const {
  if (params_.home.target == HomeTarget::View) return home_view_;
  if (!result_.robot) return std::nullopt;
  // The pose as known now, stale or not: the operator asked for where the robot was last seen.
  const std::optional<Pose> behind = view_behind_robot(result_.robot->pose.base, head, params_.home);
  if (!behind) return std::nullopt;
  return checked_view(*behind);  // normalised as the pipe shows a view, so the glide ends on it bit for bit
}

Pipeline::TeleportStep Pipeline::aim_teleport(const HandFrame* frame, const Pose* wrist, Mode commanded, bool gated,
                                              bool drop_aim, std::int64_t t_ns) {
  TeleportStep step;
  result_.teleport_marker.reset();
  result_.teleported = false;
  result_.fade = 0.0;
  if (!params_.teleport.enabled || !map_) return step;
  if (drop_aim) teleport_.reset();  // a tracking gap, or another hand: an aim is the hand's that made it
  const std::optional<Ray> ray = frame != nullptr ? pointing_ray(*frame) : std::nullopt;
  const TeleportOutput& out =
      teleport_.update(*map_, TeleportEvidence{commanded, gated, wrist, ray ? &*ray : nullptr, &result_.view, t_ns});
  if (out.committed) home_gesture_.reset();  // the squeeze is no first half of a home
  result_.teleport_marker = out.marker;
  result_.fade = out.fade;
  step.holds_view = out.holds_view;
  step.jump_to = out.jump_to;
  return step;
}

void Pipeline::place_on_floor(const Pose& shown, const Pose* head, double dt_s,
                              const std::optional<Eigen::Vector3d>& jump_to) {
  // Both move what comfort shows and what locomotion continues from, as collision's pushes do.
  const auto move_shown = [this](const Eigen::Vector3d& push) {
    locomotion_.displace(push);
    comfort_.displace(push);  // `shown` is comfort's output: now moved
  };
  result_.ground_followed = false;
  const bool ground_on = params_.ground.enabled && map_;
  if (ground_on) {
    const GroundOutput& ground = ground_.update(*map_, shown, head, dt_s);
    if (ground.lift_m != 0.0) move_shown(Eigen::Vector3d(0.0, ground.lift_m, 0.0));
    result_.ground_followed = ground.on_floor;
  }
  if (!jump_to) return;
  // The eye lands at the spot plus its standing height, or its height over the floor under it now.
  const Eigen::Vector3d eye = eye_in_world(shown, head);
  double above = params_.ground.eye_height_m;
  if (ground_on) {
    above = ground_.eye_above_feet(head);
    ground_.land(jump_to->y());
  } else {
    const FloorSample under =
        floor_below(*map_, eye.x(), eye.z(), eye.y(), eye.y() - map_->bounds().min.y() + 1.0, params_.floor);
    if (under.kind == FloorKind::Floor) above = eye.y() - under.height;
  }
  move_shown(*jump_to + Eigen::Vector3d(0.0, above, 0.0) - eye);
  if (collision_) collision_->reset();  // a jump, not a sweep through the map
  result_.teleported = true;
}

void Pipeline::classify(const HandInput& input, Hand hand, std::int64_t t_ns) {
  HandStep& out = result_.hands[index_of(hand)];
  Channel& channel = channels_[index_of(hand)];
  out = HandStep{};
  out.present = input.frame != nullptr;

  GestureEvidence evidence;
  evidence.t_ns = t_ns;
  if (input.frame != nullptr) {
    const HandFrame& frame = *input.frame;
    out.features = features_.extract(frame, feature_buffer_.data());
    out.classified = out.features == FeatureStatus::Ok;
    if (out.classified) {
      model_.predict(feature_buffer_.data(), probability_buffer_.data());
      const auto best = std::max_element(probability_buffer_.begin(), probability_buffer_.end());
      out.gesture = static_cast<int>(std::distance(probability_buffer_.begin(), best));
      out.probabilities = {probability_buffer_[static_cast<std::size_t>(classes_.fist)],
                           probability_buffer_[static_cast<std::size_t>(classes_.pointing)],
                           probability_buffer_[static_cast<std::size_t>(classes_.unknown)]};
    }
    evidence.features = out.features;
    evidence.low_confidence =
        input.low_confidence || (params_.untracked_wrist_is_low_confidence && wrist_untracked(frame));
  }
  evidence.probabilities = out.probabilities;
  // No trustworthy hand: the safe state is fixed, never motion.
  evidence.argmax = out.classified ? mode_for_gesture(out.gesture, classes_) : Mode::Fixed;
  channel.previous_mode = channel.applied_mode;
  out.decision = channel.filter.update(evidence);
  // The interlock holds an onset the filter makes (a new mode, from fixed or
  // the other motion) until the fingers show it; a motion under way is the
  // filter's to end, also when the filter resumes it after a tracking gap.
  // Holding after the filter's dwell, not vetoing the frames in it, costs no
  // latency where the fingers agree by the time the dwell is over, and one
  // loose frame inside a long fist cannot cut it in two. The fingers are read
  // on every frame, since an onset needs them steady over the interlock's own
  // dwell (SteadyVerdict), not on its frame alone.
  const bool gated = out.decision.state == FilterState::Gated;
  InterlockVerdict fingers{false, false};  // no usable hand: no motion starts
  if (params_.interlock.enabled && input.frame != nullptr && !gated) {
    fingers = interlock_verdict(*input.frame, params_.interlock);
  }
  const Mode held =
      channel.onset_hold.apply(out.decision.mode, t_ns, gated, params_.interlock.enabled ? &fingers : nullptr);
  out.interlocked = held != out.decision.mode;
  out.decision.mode = held;
  channel.applied_mode = out.decision.mode;
}

std::optional<Hand> Pipeline::arbitrate(double dt_ms) {
  if (holder_) {
    const Mode mode = result_.hands[index_of(*holder_)].decision.mode;
    if (mode != Mode::Fixed) {
      holder_fixed_ms_ = -1.0;  // engaged: the release clock is not running
    } else {
      holder_fixed_ms_ = holder_fixed_ms_ < 0.0 ? 0.0 : holder_fixed_ms_ + dt_ms;
      if (holder_fixed_ms_ >= params_.handover_ms) holder_.reset();
    }
  }
  if (!holder_) {
    // Only an onset takes locomotion: a hand already in a mode (say the robot
    // hand holding a fist) does not grab it the moment the other lets go.
    std::optional<Hand> taker;
    float taker_p = -1.0f;
    for (Hand hand : {Hand::Right, Hand::Left}) {
      const HandStep& h = result_.hands[index_of(hand)];
      const Channel& channel = channels_[index_of(hand)];
      const bool onset = h.decision.mode != Mode::Fixed && channel.previous_mode == Mode::Fixed;
      if (!onset) continue;
      const float p = h.probabilities[h.decision.mode == Mode::Rotation ? 1 : 0];
      if (p > taker_p) {
        taker = hand;
        taker_p = p;
      }
    }
    if (taker) {
      holder_ = taker;
      holder_fixed_ms_ = -1.0;
    }
  }
  return holder_;
}

const StepResult& Pipeline::step(const HandFrame& frame, const Pose* head) {
  StepInput input;
  (frame.hand == Hand::Left ? input.left : input.right).frame = &frame;
  input.head = head;
  const std::int64_t t_ns = frame.t_ns;
  result_.robot.reset();
  classify(frame.hand == Hand::Left ? input.left : input.right, frame.hand, t_ns);
  drive(frame.hand, &frame, head, t_ns, false);
  return result_;
}

const StepResult& Pipeline::step(const HandFrame* left, const HandFrame* right, const Pose* head) {
  StepInput input;
  input.left.frame = left;
  input.right.frame = right;
  input.head = head;
  return step(input);
}

const StepResult& Pipeline::step(const StepInput& input) {
  if (input.left.frame == nullptr && input.right.frame == nullptr) {
    throw std::invalid_argument("Pipeline::step: no frame of either hand");
  }
  std::int64_t t_ns = std::numeric_limits<std::int64_t>::min();
  for (const HandInput* h : {&input.left, &input.right}) {
    if (h->frame != nullptr) t_ns = std::max(t_ns, h->frame->t_ns);
  }
  result_.robot = input.robot != nullptr ? std::optional<RobotObservation>(*input.robot) : std::nullopt;
  const HandChoice choice = params_.hand;
  for (Hand hand : {Hand::Left, Hand::Right}) {
    const HandInput& h = hand == Hand::Left ? input.left : input.right;
    if (choice.allows(hand)) {
      classify(h, hand, t_ns);
    } else {
      result_.hands[index_of(hand)] = HandStep{};
      result_.hands[index_of(hand)].present = h.frame != nullptr;
    }
  }
  if (const auto only = choice.only()) {
    const HandInput& h = *only == Hand::Left ? input.left : input.right;
    drive(*only, h.frame, input.head, t_ns, false);
  } else {
    double dt_ms = 0.0;
    if (previous_t_ns_) dt_ms = std::clamp(static_cast<double>(t_ns - *previous_t_ns_) * 1e-6, 0.0,
                                           params_.timing.max_frame_gap_ms);
    const std::optional<Hand> holder = arbitrate(dt_ms);
    const Hand hand = holder.value_or(result_.holder.value_or(result_.hand));
    const HandInput& h = hand == Hand::Left ? input.left : input.right;
    drive(hand, h.frame, input.head, t_ns, true);
  }
  return result_;
}

void Pipeline::drive(Hand hand, const HandFrame* frame, const Pose* head_in, std::int64_t t_ns, bool arbitrated) {
  // Time since the previous step: clamped for integration; a long gap is a loss.
  double raw_ms = 0.0;
  if (previous_t_ns_) raw_ms = static_cast<double>(t_ns - *previous_t_ns_) * 1e-6;
  previous_t_ns_ = t_ns;
  const bool gap = raw_ms > params_.timing.max_frame_gap_ms;
  const double dt_s = std::clamp(raw_ms, 0.0, params_.timing.max_frame_gap_ms) * 1e-3;

  const HandStep& h = result_.hands[index_of(hand)];
  result_.hand = hand;
  result_.features = h.features;
  result_.classified = h.classified;
  result_.probabilities = h.probabilities;
  result_.gesture = h.classified ? h.gesture : -1;
  result_.interlocked = h.interlocked;
  result_.raw_mode = h.classified ? mode_for_gesture(h.gesture, classes_) : Mode::Fixed;
  result_.filter_state = h.decision.state;
  result_.holder = arbitrated ? holder_ : std::optional<Hand>(hand);
  // With `either` and nobody holding, locomotion holds still.
  const bool drives = !arbitrated || holder_.has_value();
  const Mode requested = drives ? h.decision.mode : Mode::Fixed;
  // A new hand taking over locomotion starts from its own wrist.
  const bool handed_over = drives && driven_ && *driven_ != hand;
  const bool reanchor = drives && (h.decision.reacquired || gap || handed_over);
  if (drives) driven_ = hand;

  std::optional<Pose> head;
  if (head_in != nullptr) head = usable(*head_in);
  const Pose* head_or_null = head ? &*head : nullptr;
  Eigen::Vector3d pivot =
      head && params_.locomotion.pivot_about_head ? head->position : Eigen::Vector3d::Zero();
  const std::optional<Pose> wrist = frame != nullptr ? usable(wrist_pose(*frame)) : std::nullopt;

  // Home: the gesture fires on the driving hand; then the view glides home and
  // the hand's gestures wait until it is there.
  if (gap) home_gesture_.reset();
  result_.homed = false;
  result_.home_missed_robot = false;
  const HomeEvidence evidence{requested, h.decision.state == FilterState::Gated, h.probabilities[0],
                              wrist ? &wrist->position : nullptr, t_ns};
  if (!glide_.active() && drives && home_gesture_.update(evidence)) {
    const std::optional<Pose> target = home_target(head_or_null);
    if (target) {
      result_.homed = true;
      glide_.start(result_.view, *target, head ? &head->position : nullptr, params_.home, params_.comfort);
    } else {
      result_.home_missed_robot = true;
    }
  }
  result_.homing = glide_.active();
  Mode commanded = result_.homing ? Mode::Fixed : requested;

  // Teleport: aiming rides on pointing; armed, squeezing and blinking hold the view.
  const bool gated = evidence.gated;
  const TeleportStep teleport = aim_teleport(frame, wrist ? &*wrist : nullptr, commanded, gated, gap || handed_over, t_ns);
  const bool aiming_held = teleport.holds_view && requested != Mode::Fixed;  // the arm still holds its gesture
  if (teleport.holds_view) commanded = Mode::Fixed;

  // Orbit: a new pointing engagement picks its target, and every rotation
  // onset of that engagement (a re-anchor too) pivots about it.
  pick_orbit_target(frame, commanded, gated);
  if (orbit_target_ && (reanchor || locomotion_.onset_pending(Mode::Rotation))) {
    orbit_pivot_ = result_.view.orientation.conjugate() * (*orbit_target_ - result_.view.position);
  }
  if (orbit_target_) pivot = orbit_pivot_;

  Mode shown_mode = Mode::Fixed;  // what comfort is told is engaged
  const Pose* target = nullptr;
  if (result_.homing) {
    // Locomotion holds the glide's view as its own, so that it continues from
    // home once the glide is over.
    smoother_.reset();
    locomotion_.continue_from(glide_.advance(dt_s));
    target = &locomotion_.view();
    shown_mode = Mode::Translation;  // the glide is commanded motion, for comfort's caps
  } else {
    // Smooth the wrist only while a mode uses it, from a fresh start at every onset.
    LocomotionInput in;
    in.mode = commanded;
    in.head = head_or_null;
    in.dt_s = dt_s;
    in.reanchor = reanchor;
    in.pivot = orbit_target_ ? &orbit_pivot_ : nullptr;
    in.wrist.position.setConstant(std::numeric_limits<double>::quiet_NaN());  // no frame: unusable
    if (wrist) {
      if (commanded != Mode::Fixed && params_.smoothing.enabled) {
        if (reanchor || locomotion_.onset_pending(commanded)) smoother_.reset();
        in.wrist = smoother_.filter(*wrist, dt_s);
      } else {
        smoother_.reset();
        in.wrist = *wrist;
      }
    } else {
      smoother_.reset();
      if (frame != nullptr) in.wrist = wrist_pose(*frame);  // locomotion holds on it and re-anchors later
    }
    target = &locomotion_.update(in);
    shown_mode = locomotion_.mode();
  }
  result_.reanchored = locomotion_.anchored();
  result_.mode = locomotion_.mode();
  result_.orbit_target = result_.mode == Mode::Rotation ? orbit_target_ : std::nullopt;
  const ComfortOutput& shown = comfort_.update(*target, shown_mode, pivot, dt_s);
  // Between comfort and collision: the floor and a teleport move the view, and the walls still stop it.
  place_on_floor(shown.view, head_or_null, dt_s, teleport.jump_to);
  result_.collision_limited = false;
  result_.clearance_m.reset();  // a map taken away (set_map) leaves no stale clearance
  if (collision_) {
    const CollisionOutput& kept = collision_->update(shown.view, head_or_null);
    if (kept.limited) {
      const Eigen::Vector3d push = kept.view.position - shown.view.position;
      locomotion_.displace(push);
      comfort_.displace(push);  // `shown` is comfort's output: now the constrained view
    }
    result_.collision_limited = kept.limited;
    result_.clearance_m = kept.clearance_m;
  }
  if (comfort_.resync_due()) {
    // The display diverged from the target and is now at rest: continue from what is shown.
    locomotion_.continue_from(shown.view);
    comfort_.resync();
  }
  result_.view = shown.view;
  result_.pivot = pivot;
  result_.linear_speed_mps = shown.linear_speed_mps;
  result_.angular_speed_dps = shown.angular_speed_dps;
  result_.vignette = std::max(shown.vignette, result_.fade * params_.teleport.fade_vignette);
  result_.comfort_limited = shown.limited;
  // An armed aim or a squeeze holds the arm up as a motion does, though the view holds.
  result_.arm_raised = (result_.mode != Mode::Fixed || aiming_held) && head && wrist &&
                       wrist->position.y() > head->position.y() - kArmRaisedBelowHeadM;
}

}  // namespace handloco
