#pragma once
// Home: one deliberate sequence on the existing classes brings the view back
// to its home (the start view unless the app saved another) in one move.
//
// The gesture is two short fists with the wrist still (a double "squeeze"):
// each fist holds Translation (as the gesture filter decides it) for at most
// max_fist_ms, with the wrist within max_wrist_travel_m of where that fist
// began, the hand released in between (Fixed, never Rotation), and the whole
// sequence, first fist's onset to second fist's release, inside window_ms;
// and each fist a clear one (its median fist probability >= min_median_fist_probability).
// It fires on the second release. Frames the filter gates (a glitch in
// tracking, after which it resumes the suspended mode) are no evidence either
// way: a working fist that flickers through one is still one long fist. Why this shape: a fist that translates is
// long (operators move for a second or more) and moves the wrist, so a
// working fist cannot pass for half of it, and two short ones in 0.8 s do not
// happen by chance (measured on the synthesizer's random sessions and the
// demo: docs/locomotion.md, "Home").
//
// The glide: from the view shown when the gesture fired to the home view, the
// eye (the head's world position) moves along a straight line with a
// minimum-jerk profile s(τ) = 10τ³ − 15τ⁴ + 6τ⁵, τ = t / T, while the
// orientation turns by slerp(s). T is glide_ms or longer, so that the glide's
// peak speed (1.875 d / T), peak acceleration (5.77 d / T²) and peak turn
// rate (1.875 θ / T) stay under the comfort caps it is given (with a margin),
// so comfort never has to cut it and the glide ends exactly at home.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "handloco/hand/hand_frame.hpp"
#include "handloco/pipe/comfort.hpp"
#include "handloco/pipe/locomotion.hpp"

namespace handloco {

// Where the home gesture takes the view: home (the start view, or
// locomotion.home.view), or behind and above the robot looking along its
// heading (robot_link.hpp gives the robot; without one the gesture moves nothing).
enum class HomeTarget : std::uint8_t { View, Robot };
std::string_view home_target_name(HomeTarget target);  // "view", "robot"
std::optional<HomeTarget> home_target_from_name(std::string_view name);

struct HomeParams {
  bool enabled = false;              // config: locomotion.home (default_config() turns it on)
  double max_fist_ms = 400.0;        // > 0: each fist at most this long
  double window_ms = 800.0;          // > 0: first onset to second release
  double max_wrist_travel_m = 0.03;  // > 0: the wrist stays this close to each fist's start
  double glide_ms = 1000.0;          // > 0: the glide's shortest duration
  // (0, 1]: each fist's median fist probability over its engaged frames. A
  // deliberate fist is a clear one; a hand the classifier is unsure of (a
  // hard negative near the fist boundary that the filter let through) is not.
  // The median, not the mean: the frames of closing and opening (and an exit
  // dwell) pull a mean down however clear the fist between them.
  double min_median_fist_probability = 0.9;
  // Where home is (world-from-tracking, as the start view); nullopt: the
  // start view. Config: locomotion.home.view {position, orientation}.
  std::optional<Pose> view;
  HomeTarget target = HomeTarget::View;  // config: locomotion.home.target
  // With target robot: the eye ends this far behind the robot's base along its
  // heading and this high above it (docs/robot.md, "Home to the robot").
  double robot_behind_m = 1.5;  // >= 0
  double robot_above_m = 1.6;   // >= 0
};

// The view that puts the eye robot_behind_m behind and robot_above_m above the
// robot's base, looking along its heading, level: world-from-tracking, for a
// head at `head` in tracking space (null: the view's origin looks along −Z).
// nullopt when the base has no heading (its +X straight up or down).
std::optional<Pose> view_behind_robot(const Pose& robot_base, const Pose* head, const HomeParams& params);

// Throws std::invalid_argument for a duration or travel <= 0 or non-finite.
void validate(const HomeParams& params);

// What the gesture is read from, each step.
struct HomeEvidence {
  Mode requested = Mode::Fixed;  // the mode the gesture filter asks for
  // The filter gated this frame (unusable: a tracking glitch, which neither
  // releases a fist nor starts one: the filter resumes the mode after it).
  bool gated = false;
  double p_fist = 0.0;                     // the classifier's fist probability
  const Eigen::Vector3d* wrist = nullptr;  // tracking space; null: no usable wrist this step
  std::int64_t t_ns = 0;
};

// Watches the locomotion hand's requested mode and wrist for the gesture.
class HomeGesture {
 public:
  explicit HomeGesture(HomeParams params = {});

  // One call per step; true on the step the gesture completes.
  bool update(const HomeEvidence& evidence);
  // Forget any partial gesture (a tracking gap, the glide starting).
  void reset();

 private:
  enum class Phase : std::uint8_t { Idle, FirstFist, Between, SecondFist, Spoiled };
  void begin_fist(Phase phase, const HomeEvidence& e);
  void add_fist_frame(double p_fist);
  bool clear_fist();
  bool within_window(std::int64_t t_ns) const;

  HomeParams params_;
  Phase phase_ = Phase::Idle;
  std::int64_t first_onset_ns_ = 0;
  std::int64_t fist_onset_ns_ = 0;
  Eigen::Vector3d fist_wrist_ = Eigen::Vector3d::Zero();
  // The fist's probabilities over its engaged (ungated) frames; a fist longer
  // than this many frames is spoiled by its length at any rate up to 320 Hz.
  std::array<double, 128> fist_p_{};
  std::size_t fist_frames_ = 0;
};

// The glide home (see above).
class HomeGlide {
 public:
  // Starts a glide of the view `from` to `to`; `head` (tracking, may be null)
  // is the point whose world position travels the straight line (no head: the
  // view's origin). The caps stretch the duration when comfort is enabled.
  void start(const Pose& from, const Pose& to, const Eigen::Vector3d* head, const HomeParams& params,
             const ComfortParams& caps);
  bool active() const { return active_; }
  // Advances by dt_s and returns the view; the last step returns `to` exactly
  // and ends the glide.
  Pose advance(double dt_s);
  double duration_s() const { return duration_s_; }

 private:
  bool active_ = false;
  Pose from_, to_, home_;
  Eigen::Vector3d head_ = Eigen::Vector3d::Zero();
  double duration_s_ = 0.0;
  double elapsed_s_ = 0.0;
};

}  // namespace handloco
