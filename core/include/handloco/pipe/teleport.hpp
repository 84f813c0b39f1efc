#pragma once
// Teleport (locomotion.teleport): aim with the index at a spot of floor, hold
// the aim, squeeze a short fist, and the eye lands there, behind a blink.
// One hand, and no gesture class beyond the reference's three.
//
//   aim     while the hand points (the filter's Rotation), the index finger's
//           ray (orbit.hpp's, through the view shown) is cast against the map
//           and lands only on floor a person could stand on (floor.hpp:
//           landing_spot, no steeper than max_slope_deg, within max_range_m);
//   steady  the wrist and the index's ray in the wrist's frame are low-passed
//           (kAimCutoffHz) from the pointing's onset: a tracked wrist jitters
//           by about 2 degrees from frame to frame (the synthesizer's tracker
//           noise), which is 10 cm on the floor 3 m ahead;
//   dwell   the aim is held for dwell_ms with the wrist turning less than
//           max_aim_turn_deg and moving less than max_aim_travel_m: an
//           ordinary pointing rotation turns the wrist far more, so it never
//           arms. A turn, a move or an aim off the floor restarts the dwell;
//   armed   the landing marker is shown and the view holds (the rotation
//           would carry the marker away). Turning or moving the wrist past
//           the same limits cancels, and so does the wrist-carried ray
//           leaving the floor (up a wall, off the map: ray_meets_floor; carried
//           by the wrist, not re-read from the index: the index curls on the
//           way to the fist, and its ray with it). The marker stays where it
//           armed;
//   commit  a short still fist (the "squeeze": Translation for at most
//           max_fist_ms, the wrist within max_fist_travel_m of its start)
//           released within commit_window_ms of the hand leaving pointing.
//           A longer or moving fist is a working fist: the aim is cancelled and
//           the fist translates as ever, from its own wrist. No squeeze within
//           the window (the hand opened, or paused) cancels;
//   blink   fade_ms: dark at its middle, where the jump happens; the view
//           holds before and after it until the squeeze's fist is released.
// The landing: the eye at the spot plus the current eye height (ground.hpp's
// standing height with ground following; without, the eye's height over the
// floor under it, or ground's eye_height_m where there is none), facing as
// before. docs/locomotion.md, "Teleport", has the measured figures.

#include <cstdint>
#include <optional>

#include "handloco/hand/hand_frame.hpp"
#include "handloco/pipe/floor.hpp"
#include "handloco/pipe/locomotion.hpp"
#include "handloco/pipe/one_euro.hpp"
#include "handloco/pipe/orbit.hpp"

namespace handloco {

struct TeleportParams {
  bool enabled = false;              // config: locomotion.teleport.enabled; needs a map
  double dwell_ms = 600.0;           // > 0: the aim held this long arms
  double max_aim_turn_deg = 5.0;     // > 0: the wrist's turn allowed while aiming and armed
  double max_aim_travel_m = 0.05;    // > 0: the wrist's travel allowed while aiming and armed
  double commit_window_ms = 1000.0;  // > 0: from leaving pointing to the squeeze's release
  double max_fist_ms = 400.0;        // > 0: the squeeze at most this long
  double max_fist_travel_m = 0.03;   // > 0: the wrist this close to where the squeeze began
  double max_range_m = 20.0;         // > 0: the farthest landing along the ray
  double max_slope_deg = 15.0;       // [0, 89]: the steepest floor landed on
  double fade_ms = 300.0;            // [0, 5000]: the blink; 0: a cut
  double fade_vignette = 1.0;        // [0, 1]: how far the comfort vignette closes with the blink
};

// Throws std::invalid_argument for a value out of the ranges above.
void validate(const TeleportParams& params);

enum class TeleportPhase : std::uint8_t { Idle, Aiming, Armed, Released, Squeezing, Blinking };

struct TeleportEvidence {
  Mode requested = Mode::Fixed;     // the gesture filter's mode (after the interlock)
  bool gated = false;               // a tracking glitch the filter resumes from: no evidence
  const Pose* wrist = nullptr;      // tracking; null: none usable this step
  const Ray* index_ray = nullptr;   // tracking (pointing_ray); null: none
  const Pose* view = nullptr;       // world-from-tracking, as shown last step
  std::int64_t t_ns = 0;
};

struct TeleportOutput {
  TeleportPhase phase = TeleportPhase::Idle;
  bool holds_view = false;                    // locomotion must hold the view this step
  std::optional<Eigen::Vector3d> marker;      // world; the armed landing spot (shown Armed .. Squeezing)
  std::optional<Eigen::Vector3d> jump_to;     // world; set on the step the eye is to land (the blink's middle)
  bool committed = false;                     // the squeeze was released this step
  double fade = 0.0;                          // 0..1: how dark the blink is
};

// The aim's low pass (One Euro without its speed term): 0.8 Hz, a time
// constant of 0.2 s, a third of the dwell.
inline constexpr double kAimCutoffHz = 0.8;

class Teleport {
 public:
  Teleport(TeleportParams params, FloorParams floor);

  const TeleportOutput& update(const PointIndex& map, const TeleportEvidence& evidence);
  // A tracking gap: any aim is dropped (a blink under way completes).
  void reset();

 private:
  bool steady(const Pose& wrist, const Pose& reference, double max_turn_deg, double max_travel_m) const;
  std::optional<LandingSpot> aim(const PointIndex& map, const Ray& tracking_ray, const Pose& view) const;
  void cancel();
  // Low-passes this step's wrist and index ray; false: none usable.
  bool smooth(const TeleportEvidence& e);

  TeleportParams params_;
  FloorParams floor_;
  TeleportPhase phase_ = TeleportPhase::Idle;
  std::int64_t since_ns_ = 0;   // the phase's start (the dwell's, the release's, the squeeze's, the blink's)
  std::int64_t released_ns_ = 0;
  Pose wrist_ref_;              // the dwell's reference wrist, then the armed one
  Pose squeeze_wrist_;          // where the squeeze began
  bool squeeze_has_wrist_ = false;
  Ray ray_in_wrist_;            // the armed ray, in the wrist's frame
  PoseSmoother wrist_smoother_;
  Pose wrist_;                  // low-passed, this step
  Ray local_ray_;               // the index's ray in the wrist's frame, low-passed
  bool smoothing_ = false;
  std::int64_t last_ns_ = 0;
  Pose armed_view_;
  Eigen::Vector3d spot_ = Eigen::Vector3d::Zero();
  bool jumped_ = false;
  TeleportOutput out_;
};

}  // namespace handloco
