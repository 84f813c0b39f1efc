#pragma once
// The replay runtime's state: one instance (OpenXR allows a runtime to refuse
// a second), its system, at most one session, its spaces and hand trackers.
// Handles are pointers to these objects, checked against the live sets before
// use, so a stale or foreign handle is XR_ERROR_HANDLE_INVALID, not a crash.
//
// The clock is virtual: frame k is displayed at origin + round(k * 1e9 / rate)
// (the synthesizer's own formula, so at the capture's rate every frame falls
// on a recorded row). xrWaitFrame never sleeps.

#include <cstdint>
#include <chrono>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <map>
#include <string>

#include "capture_timeline.hpp"
#include "openxr_includes.hpp"

namespace handloco::replay_runtime {

struct Space {
  XrReferenceSpaceType type = XR_REFERENCE_SPACE_TYPE_LOCAL;
  Pose offset;  // poseInReferenceSpace
};

struct HandTracker {
  Hand hand = Hand::Right;
};

struct Session {
  XrSessionState state = XR_SESSION_STATE_UNKNOWN;
  bool running = false;
  bool stopping_sent = false;
  std::int64_t frame_index = 0;     // the next frame xrWaitFrame hands out
  bool frame_waited = false;        // a waited frame not yet begun
  bool frame_begun = false;         // a begun frame not yet ended
  // Owned by the session: destroying it destroys them (as OpenXR says).
  std::map<Space*, std::unique_ptr<Space>> spaces;
  std::map<HandTracker*, std::unique_ptr<HandTracker>> trackers;
};

struct Instance {
  CaptureTimeline timeline;
  double rate_hz = 72.0;
  // XrTime = capture t_ns + time_offset: 0 for a capture in XrTime already
  // (t_ns > 0), else the capture starts at 1 s (XrTime must be positive).
  std::int64_t time_offset = 0;
  bool hand_tracking = false;  // XR_EXT_hand_tracking enabled
  bool headless = false;       // XR_MND_headless enabled
  std::deque<XrEventDataBuffer> events;
  std::unique_ptr<Session> session;
  // HANDLOCO_REPLAY_PACE=realtime: xrWaitFrame waits for each frame's wall-clock
  // time (a desktop session one can watch, or interrupt mid-way in a test);
  // unset, the clock is virtual and frames come as fast as the app asks.
  bool realtime = false;
  std::chrono::steady_clock::time_point pace_origin{};  // wall time of frame 0

  XrTime frame_time(std::int64_t k) const;
  XrTime last_time() const { return timeline.last_t_ns() + time_offset; }
  void queue_state(XrSessionState state, XrTime time);
};

inline constexpr XrSystemId kSystemId = 1;

// The process-wide state and its lock (every entry point takes it).
std::mutex& runtime_mutex();
std::unique_ptr<Instance>& current_instance();

// Handle checks: the object, or null when the handle is not live.
Instance* find_instance(XrInstance handle);
Session* find_session(XrSession handle);
Space* find_space(XrSpace handle);
HandTracker* find_tracker(XrHandTrackerEXT handle);

// Capture-space pose of a space at XrTime t (nullopt: not locatable then).
std::optional<Pose> locate_in_capture(const Instance& instance, const Space& space, XrTime t);
XrPosef to_xr(const Pose& pose);
Pose from_xr(const XrPosef& pose);
Pose compose(const Pose& a, const Pose& b);  // a * b
Pose inverse(const Pose& pose);

// Reads the environment and the capture for xrCreateInstance; on failure prints
// why on stderr and returns nullptr.
std::unique_ptr<Instance> make_instance_from_environment();

XrResult XRAPI_CALL get_instance_proc_addr(XrInstance instance, const char* name, PFN_xrVoidFunction* function);

}  // namespace handloco::replay_runtime
