#pragma once
// The per-frame pipe for one operator:
//   HandFrame → features → classifier (MLP) → gesture filter → interlock → mode
//   wrist → One Euro smoothing → locomotion (gain, axes, pivot) → comfort
//         → collision and tether (only with a map) → view.
// Beside the pipe, aids read the same filtered mode: the home gesture
// (home.hpp: two short still fists glide the view home, and the hand's
// gestures wait until it is there) and, with a map and rotation_pivot =
// pointed, the orbit target (orbit.hpp: a pointing onset picks the map point
// the index finger aims at, and the turn pivots about it); with a map,
// teleport (teleport.hpp: aim at floor, hold, squeeze, the eye lands there)
// and ground following (ground.hpp: the eye a standing height above the
// floor under it), the last between comfort and collision.
// Collision comes last so that nothing after it can move the eye into the
// map; what it changes is fed back to comfort and locomotion (displace()), so
// both continue from the view that is shown (collision.hpp).
// `handloco replay` and `handloco xr` both drive Pipeline::step, which is what
// makes a replay a faithful test of the headset path.
//
// Handedness: the locomotion hand is left, right or either. With `either`
// both hands are classified and filtered every step; the first whose filter
// ENGAGES a mode (an onset, not a mode it was already in) while no hand holds
// locomotion takes it and holds it until it has been in Fixed for
// handover_ms; the other hand is ignored by locomotion (free for the robot).
//
// Time comes from the frames (t_ns). dt = t − t_prev clamped to
// [0, timing.max_frame_gap_ms]; a larger forward gap counts as a tracking
// loss (the filter suspends its mode, locomotion re-anchors, smoothing
// resets), so a clock that repeats or jumps never moves the view by itself.
//
// PipelineParams{} is the bare reference pipe (argmax rule, raw wrist, no
// caps); the recommended settings are config.hpp's default_config(), which is
// what `handloco replay` uses unless told otherwise.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "handloco/pipe/collision.hpp"
#include "handloco/pipe/comfort.hpp"
#include "handloco/pipe/features.hpp"
#include "handloco/pipe/floor.hpp"
#include "handloco/pipe/gesture_filter.hpp"
#include "handloco/pipe/ground.hpp"
#include "handloco/pipe/home.hpp"
#include "handloco/hand/hand_frame.hpp"
#include "handloco/pipe/interlock.hpp"
#include "handloco/pipe/locomotion.hpp"
#include "handloco/pipe/model_file.hpp"
#include "handloco/pipe/one_euro.hpp"
#include "handloco/pipe/orbit.hpp"
#include "handloco/pipe/teleport.hpp"
#include "handloco/robot/robot_pose.hpp"

namespace handloco {

// Which of a model's outputs mean fist, pointing and unknown. A model used for
// locomotion must name all three classes (other extra classes act as unknown).
struct GestureClasses {
  int fist = -1;
  int pointing = -1;
  int unknown = -1;

  // Throws InputError(source_name, 0, ...) if a class is missing.
  static GestureClasses of(const GestureModel& model, const std::string& source_name);
};

// The gesture → mode rule of the reference design: fist → translation,
// pointing → rotation, anything else → fixed.
Mode mode_for_gesture(int gesture, const GestureClasses& classes);

// The locomotion hand: left, right, or either (the first to engage holds it).
// A Hand converts to the choice of that hand.
class HandChoice {
 public:
  constexpr HandChoice(Hand hand) : value_(static_cast<std::uint8_t>(hand)) {}  // implicit: a hand is a choice
  static constexpr HandChoice either() { return HandChoice(kEither); }

  constexpr bool is_either() const { return value_ == kEither; }
  constexpr bool allows(Hand hand) const { return is_either() || value_ == static_cast<std::uint8_t>(hand); }
  // The one hand, or nullopt for either.
  constexpr std::optional<Hand> only() const {
    if (is_either()) return std::nullopt;
    return static_cast<Hand>(value_);
  }
  friend constexpr bool operator==(HandChoice, HandChoice) = default;

 private:
  static constexpr std::uint8_t kEither = 2;
  constexpr explicit HandChoice(std::uint8_t value) : value_(value) {}
  std::uint8_t value_;
};

std::string_view hand_choice_name(HandChoice choice);  // "left", "right", "either"
std::optional<HandChoice> hand_choice_from_name(std::string_view name);

struct TimingParams {
  double max_frame_gap_ms = 100.0;  // > 0: a longer gap is a tracking loss
};

struct PipelineParams {
  LocomotionParams locomotion{};
  InterlockParams interlock{};      // disabled: the MLP alone decides
  GestureFilterParams filter{};     // disabled: the argmax rule
  PoseSmoothingParams smoothing{};  // disabled: the raw wrist
  ComfortParams comfort{};          // disabled: no caps, no vignette
  CollisionParams collision{};      // config: locomotion.collision; acts only with a map
  OrbitParams orbit{};              // config: locomotion.rotation_pivot, locomotion.orbit; needs a map
  HomeParams home{};                // config: locomotion.home; off here, on in default_config()
  FloorParams floor{};              // config: locomotion.floor: what teleport and ground call floor
  TeleportParams teleport{};        // config: locomotion.teleport; off (needs a map)
  GroundParams ground{};            // config: locomotion.ground; off (needs a map)
  TimingParams timing{};
  // config: robot.*: the robot source's frames, staleness, footprint and the published view (docs/robot.md)
  RobotParams robot{};
  // config: map.axes: how the map's frame (the cloud's, the robot's) sits in the world (robot_pose.hpp)
  MapAxes map_axes = MapAxes::YUp;
  HandChoice hand = Hand::Right;    // for the two-hand step()
  double handover_ms = 1000.0;      // >= 0: with `either`, how long a released hand still holds
  // Treat a wrist whose position or orientation is valid but not TRACKED (the
  // runtime inferred it) as a low-confidence frame for the quality gate.
  bool untracked_wrist_is_low_confidence = false;
};

// Throws std::invalid_argument for any parameter out of range (each stage's validate()).
void validate(const PipelineParams& params);

// One hand's view of a step.
struct HandStep {
  bool present = false;                  // a frame of this hand came in
  FeatureStatus features = FeatureStatus::HandInactive;
  bool classified = false;               // false: features not Ok; probabilities unset
  std::array<float, 3> probabilities{};  // p_fist, p_pointing, p_unknown
  int gesture = -1;                      // argmax class index into the model's classes
  bool interlocked = false;              // the interlock held back the onset the filter made
  GestureDecision decision{};            // its gesture filter's output, the interlock's hold applied
};

struct StepResult {
  // The locomotion hand's classification (with `either`: the holder, or the
  // last holder, or the right hand before anyone held).
  Hand hand = Hand::Right;
  FeatureStatus features = FeatureStatus::HandInactive;
  bool classified = false;                 // false: features not Ok; probabilities unset
  std::array<float, 3> probabilities{};    // p_fist, p_pointing, p_unknown
  int gesture = -1;                        // argmax class index into the model's classes
  bool interlocked = false;                // the interlock held back the onset the filter made
  Mode raw_mode = Mode::Fixed;             // the argmax rule on this frame (what --no-filter applies)
  FilterState filter_state = FilterState::Idle;
  Mode mode = Mode::Fixed;                 // the mode locomotion applied
  bool reanchored = false;                 // locomotion took new anchors this frame
  std::optional<Hand> holder;              // with `either`: the hand holding locomotion
  Pose view;                               // world-from-tracking after this frame, as displayed
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();  // rotation pivot (tracking): the head, or the origin
  double linear_speed_mps = 0.0;           // of the pivot in the world, this frame
  double angular_speed_dps = 0.0;
  double vignette = 0.0;                   // 0..1, for the renderer
  bool comfort_limited = false;            // a comfort cap changed this frame's motion
  bool collision_limited = false;          // collision or tether changed this frame's view
  std::optional<double> clearance_m;       // eye to the map's nearest point; nullopt: no collision map
  // World point the rotation pivots about (locomotion.rotation_pivot = pointed):
  // the map point the index finger picked at the pointing onset; nullopt: the head.
  std::optional<Eigen::Vector3d> orbit_target;
  bool homed = false;                      // the home gesture fired on this frame (the view glides home)
  bool homing = false;                     // the view is gliding home (gestures wait)
  // locomotion.home.target = robot: the gesture fired with no robot known (or
  // one without a heading), so the view stayed where it was.
  bool home_missed_robot = false;
  // The robot as this step was told it (StepInput::robot), world frame; nullopt: none.
  std::optional<RobotObservation> robot;
  // Teleport (locomotion.teleport): the armed landing spot (world), shown
  // until the jump; the jump's frame; the blink's darkness (0..1).
  std::optional<Eigen::Vector3d> teleport_marker;
  bool teleported = false;
  double fade = 0.0;
  // Ground following (locomotion.ground): a floor was found under the eye and
  // the eye's height followed it this frame (false: off, or held over a gap).
  bool ground_followed = false;
  // A mode is engaged (or the hand holds a teleport's aim or squeeze) and the
  // locomotion wrist is higher than the head minus kArmRaisedBelowHeadM (the
  // "gorilla arm" measure); false without a head pose.
  bool arm_raised = false;
  std::array<HandStep, 2> hands{};         // indexed by Hand
};

// The arm counts as raised (StepResult::arm_raised) with the wrist above this
// far below the head: a hand held near eye height tires the shoulder within
// minutes (the "gorilla arm"; docs/locomotion.md).
inline constexpr double kArmRaisedBelowHeadM = 0.2;

// A frame of one hand plus what the runtime says about it.
struct HandInput {
  const HandFrame* frame = nullptr;  // null: no frame of this hand this step
  bool low_confidence = false;       // the runtime's own low-confidence flag
};

struct StepInput {
  HandInput left;
  HandInput right;
  const Pose* head = nullptr;  // head (view) pose in TRACKING space; null: unknown
  // The robot on this frame (world; robot_link.hpp), null: none. Home to the
  // robot reads it; the result carries it for the outputs and the renderer.
  const RobotObservation* robot = nullptr;
};

class Pipeline {
 public:
  // Copies the model: the pipeline owns its inference scratch space. Throws
  // InputError for a model without the three classes, std::invalid_argument
  // for bad params. With a map (and params.collision.enabled) the eye is kept
  // out of the map's points and inside its bounds plus the tether margin, and
  // with rotation_pivot = pointed the map gives the orbit targets. The home
  // view is params.home.view if set, else the initial view, until set_home().
  Pipeline(GestureModel model, const std::string& model_name, PipelineParams params = {},
           Pose initial_view = {}, std::shared_ptr<const PointIndex> map = nullptr);

  // One step with both hands' frames (either may be null, not both: throws
  // std::invalid_argument), the head pose in tracking space (may be null).
  // Handedness as configured. No allocation.
  const StepResult& step(const StepInput& input);
  const StepResult& step(const HandFrame* left, const HandFrame* right, const Pose* head = nullptr);
  // The locomotion hand's frame alone, whichever side it is (no handedness
  // arbitration): the single-hand pipe of the reference design.
  const StepResult& step(const HandFrame& frame, const Pose* head = nullptr);

  // A new map (the live map, --watch) from the next step on, for collision and
  // orbit alike; null: none. The eye, wherever the old map left it, is pushed
  // out of the new one's points on the next step if it is inside them.
  void set_map(std::shared_ptr<const PointIndex> map);
  const std::shared_ptr<const PointIndex>& map() const { return map_; }

  // Where the home gesture takes the view (validated and normalised as the
  // initial view; throws std::invalid_argument for an unusable pose).
  void set_home(const Pose& view);
  const Pose& home() const { return home_view_; }

  const StepResult& last() const { return result_; }
  const GestureModel& model() const { return model_; }
  const PipelineParams& params() const { return params_; }

 private:
  struct Channel {
    explicit Channel(const PipelineParams& params)
        : filter(params.filter, params.timing.max_frame_gap_ms),
          onset_hold(params.interlock.dwell_ms, params.timing.max_frame_gap_ms) {}
    GestureFilter filter;
    Mode previous_mode = Mode::Fixed;  // the mode applied on the step before
    Mode applied_mode = Mode::Fixed;   // the filter's mode once the interlock has had its say
    // The interlock's hold on onsets; it compares with the mode applied at the
    // last frame the filter could use, so that a motion the filter resumes
    // after a tracking gap is no new onset (gated frames are fixed but end
    // nothing), and wants the fingers steady over the interlock's dwell.
    OnsetHold onset_hold;
  };
  void classify(const HandInput& input, Hand hand, std::int64_t t_ns);
  void drive(Hand hand, const HandFrame* frame, const Pose* head, std::int64_t t_ns, bool arbitrated);
  void pick_orbit_target(const HandFrame* frame, Mode requested, bool gated);
  struct TeleportStep {
    bool holds_view = false;                 // locomotion holds the view (armed, squeezing, blinking)
    std::optional<Eigen::Vector3d> jump_to;  // world: the eye lands there this step
  };
  // The teleport's step (teleport.hpp; nothing without a map or with it off): its marker and fade into result_.
  TeleportStep aim_teleport(const HandFrame* frame, const Pose* wrist, Mode commanded, bool gated, bool drop_aim,
                            std::int64_t t_ns);
  // Ground following's lift and a teleport's landing, on the view comfort shows.
  void place_on_floor(const Pose& shown, const Pose* head, double dt_s, const std::optional<Eigen::Vector3d>& jump_to);
  std::optional<Hand> arbitrate(double dt_ms);
  // Where the home gesture glides to: home, or behind the robot (nullopt: no robot known, or no heading).
  std::optional<Pose> home_target(const Pose* head) const;

  GestureModel model_;
  GestureClasses classes_;
  FeatureExtractor features_;
  PipelineParams params_;
  std::array<Channel, 2> channels_;
  LocomotionController locomotion_;
  PoseSmoother smoother_;
  ComfortLimiter comfort_;
  std::shared_ptr<const PointIndex> map_;
  std::optional<CollisionConstraint> collision_;  // engaged only with a map
  HomeGesture home_gesture_;
  HomeGlide glide_;
  Teleport teleport_;
  GroundFollower ground_;
  Pose home_view_;
  std::optional<Eigen::Vector3d> orbit_target_;  // world; held while its pointing engagement lasts
  Eigen::Vector3d orbit_pivot_ = Eigen::Vector3d::Zero();  // the target in tracking space, from the onset view
  Mode previous_requested_ = Mode::Fixed;
  std::vector<float> feature_buffer_;
  std::vector<float> probability_buffer_;
  std::optional<std::int64_t> previous_t_ns_;
  std::optional<Hand> holder_;
  double holder_fixed_ms_ = 0.0;
  std::optional<Hand> driven_;  // the hand whose wrist locomotion followed last
  StepResult result_;
};

// The wrist joint's pose in tracking space, in double precision.
Pose wrist_pose(const HandFrame& frame);

}  // namespace handloco
