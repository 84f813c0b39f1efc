// The runtime's process-wide state: creating it from the environment, handle
// lookup, the virtual clock and the event queue.

#include "runtime.hpp"

#include <charconv>
#include <string_view>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>

#include "handloco/io/environment.hpp"
#include "handloco/io/utf8_path.hpp"

namespace handloco::replay_runtime {
namespace {

void fail_message(const std::string& what) { std::cerr << "handloco replay runtime: " << what << '\n'; }

// HANDLOCO_REPLAY_VIEW_SIZE=WxH, each 16 to 4096.
bool read_view_size(Instance& instance) {
  const char* size = std::getenv("HANDLOCO_REPLAY_VIEW_SIZE");
  if (size == nullptr || *size == '\0') return true;
  const char* end = size + std::strlen(size);
  std::uint32_t w = 0, h = 0;
  const auto [x, ec1] = std::from_chars(size, end, w);
  bool ok = ec1 == std::errc() && x != end && *x == 'x';
  if (ok) {
    const auto [ptr, ec2] = std::from_chars(x + 1, end, h);
    ok = ec2 == std::errc() && ptr == end && x + 1 != end;
  }
  if (!ok || w < 16 || w > 4096 || h < 16 || h > 4096) {
    fail_message(std::string("HANDLOCO_REPLAY_VIEW_SIZE='") + size + "': must be WxH, each 16 to 4096");
    return false;
  }
  instance.view_width = w;
  instance.view_height = h;
  return true;
}

// HANDLOCO_REPLAY_FRAMES_DIR (created if missing, and proved writable now, so
// that a bad directory is an error at once rather than a frame later) and
// HANDLOCO_REPLAY_FRAMES_EVERY.
bool read_frames(Instance& instance) {
  if (const char* every = std::getenv("HANDLOCO_REPLAY_FRAMES_EVERY"); every != nullptr && *every != '\0') {
    std::int64_t n = 0;
    const char* end = every + std::strlen(every);
    const auto [ptr, ec] = std::from_chars(every, end, n);
    if (ec != std::errc() || ptr != end || n < 1) {
      fail_message(std::string("HANDLOCO_REPLAY_FRAMES_EVERY='") + every + "': must be an integer >= 1");
      return false;
    }
    instance.frames_every = n;
  }
  // Paths through the UTF-8 seams: a folder named in any script works on Windows too.
  const std::string frames = environment_variable("HANDLOCO_REPLAY_FRAMES_DIR").value_or("");
  if (frames.empty()) return true;
  const std::filesystem::path dir = path_from_utf8(frames);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  const std::filesystem::path probe = dir / ".handloco_replay_probe";
  bool writable = !error && std::filesystem::is_directory(dir, error);
  if (writable) {
    writable = static_cast<bool>(std::ofstream(probe, std::ios::binary));  // a path, not a char*: Windows too
    std::filesystem::remove(probe, error);
  }
  if (!writable) {
    fail_message(std::string("HANDLOCO_REPLAY_FRAMES_DIR='") + frames + "': cannot create or write that directory");
    return false;
  }
  instance.frames_dir = dir;
  return true;
}

// HANDLOCO_REPLAY_STOP_AT=S: seconds of capture time after its first row, > 0.
bool read_stop_at(Instance& instance) {
  const char* stop = std::getenv("HANDLOCO_REPLAY_STOP_AT");
  if (stop == nullptr || *stop == '\0') return true;
  double value = 0.0;
  const char* end = stop + std::strlen(stop);
  const auto [ptr, ec] = std::from_chars(stop, end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value) || value <= 0.0 || value > 1e6) {
    fail_message(std::string("HANDLOCO_REPLAY_STOP_AT='") + stop +
                 "': must be a time in seconds after the capture's first row, > 0");
    return false;
  }
  instance.stop_at_ns = std::llround(value * 1e9);
  return true;
}

// HANDLOCO_REPLAY_SYSTEM_GESTURE=S1-S2: seconds of capture time after its
// first row, 0 <= S1 < S2: the window of XR_FB_hand_tracking_aim's system gesture.
bool read_system_gesture(Instance& instance) {
  const char* gesture = std::getenv("HANDLOCO_REPLAY_SYSTEM_GESTURE");
  if (gesture == nullptr || *gesture == '\0') return true;
  const char* end = gesture + std::strlen(gesture);
  double begin_s = 0.0, end_s = 0.0;
  const auto [dash, ec1] = std::from_chars(gesture, end, begin_s);
  bool ok = ec1 == std::errc() && dash != end && *dash == '-';
  if (ok) {
    const auto [ptr, ec2] = std::from_chars(dash + 1, end, end_s);
    ok = ec2 == std::errc() && ptr == end && dash + 1 != end;
  }
  if (!ok || !std::isfinite(begin_s) || !std::isfinite(end_s) || begin_s < 0.0 || end_s <= begin_s || end_s > 1e6) {
    fail_message(std::string("HANDLOCO_REPLAY_SYSTEM_GESTURE='") + gesture +
                 "': must be S1-S2, seconds after the capture's first row, 0 <= S1 < S2");
    return false;
  }
  instance.system_gesture_ns = std::pair{std::llround(begin_s * 1e9), std::llround(end_s * 1e9)};
  return true;
}

bool read_graphics_environment(Instance& instance) {
  return read_view_size(instance) && read_frames(instance) && read_stop_at(instance) && read_system_gesture(instance);
}

}  // namespace

std::mutex& runtime_mutex() {
  static std::mutex mutex;
  return mutex;
}

std::unique_ptr<Instance>& current_instance() {
  static std::unique_ptr<Instance> instance;
  return instance;
}

namespace {

// What the session owns (spaces, swapchains, hand trackers): the object a
// handle names when the session's `owned` map holds it, else null.
template <typename T, typename Handle>
T* find_in_session(Handle handle, std::map<T*, std::unique_ptr<T>> Session::*owned) {
  Instance* instance = current_instance().get();
  if (instance == nullptr || !instance->session) return nullptr;
  auto* object = reinterpret_cast<T*>(handle);
  return (instance->session.get()->*owned).count(object) != 0 ? object : nullptr;
}

}  // namespace

Instance* find_instance(XrInstance handle) {
  Instance* live = current_instance().get();
  return live != nullptr && reinterpret_cast<Instance*>(handle) == live ? live : nullptr;
}

Session* find_session(XrSession handle) {
  Instance* instance = current_instance().get();
  if (instance == nullptr || !instance->session) return nullptr;
  return reinterpret_cast<Session*>(handle) == instance->session.get() ? instance->session.get() : nullptr;
}

Space* find_space(XrSpace handle) { return find_in_session(handle, &Session::spaces); }

Swapchain* find_swapchain(XrSwapchain handle) { return find_in_session(handle, &Session::swapchains); }

ActionSet* find_action_set(XrActionSet handle) {
  Instance* instance = current_instance().get();
  if (instance == nullptr) return nullptr;
  auto* set = reinterpret_cast<ActionSet*>(handle);
  return instance->action_sets.count(set) != 0 ? set : nullptr;
}

Action* find_action(XrAction handle) {
  Instance* instance = current_instance().get();
  if (instance == nullptr) return nullptr;
  auto* action = reinterpret_cast<Action*>(handle);
  for (const auto& [set, owned] : instance->action_sets) {
    if (owned->actions.count(action) != 0) return action;
  }
  return nullptr;
}

HandTracker* find_tracker(XrHandTrackerEXT handle) { return find_in_session(handle, &Session::trackers); }

XrTime Instance::frame_time(std::int64_t k) const {
  return timeline.first_t_ns() + time_offset + std::llround(static_cast<double>(k) * 1e9 / rate_hz);
}

void Instance::queue_state(XrSessionState state, XrTime time) {
  XrEventDataBuffer buffer{};
  auto* event = reinterpret_cast<XrEventDataSessionStateChanged*>(&buffer);
  event->type = XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED;
  event->next = nullptr;
  event->session = reinterpret_cast<XrSession>(session.get());
  event->state = state;
  event->time = time;
  events.push_back(buffer);
  session->state = state;
}

std::unique_ptr<Instance> make_instance_from_environment() {
  const std::string capture = environment_variable("HANDLOCO_REPLAY_CAPTURE").value_or("");
  if (capture.empty()) {
    fail_message("HANDLOCO_REPLAY_CAPTURE is not set: set it to the capture CSV v1 file to replay");
    return nullptr;
  }
  auto instance = std::make_unique<Instance>();
  if (const char* pace = std::getenv("HANDLOCO_REPLAY_PACE"); pace != nullptr && *pace != '\0') {
    if (std::string_view(pace) != "realtime" && std::string_view(pace) != "virtual") {
      fail_message(std::string("HANDLOCO_REPLAY_PACE='") + pace + "': must be realtime or virtual");
      return nullptr;
    }
    instance->realtime = std::string_view(pace) == "realtime";
  }
  if (const char* rate = std::getenv("HANDLOCO_REPLAY_RATE"); rate != nullptr && *rate != '\0') {
    double value = 0.0;
    const char* end = rate + std::strlen(rate);
    const auto [ptr, ec] = std::from_chars(rate, end, value);
    if (ec != std::errc() || ptr != end || !std::isfinite(value) || value < 1.0 || value > 10000.0) {
      fail_message(std::string("HANDLOCO_REPLAY_RATE='") + rate + "': must be a frame rate in Hz, 1 to 10000");
      return nullptr;
    }
    instance->rate_hz = value;
  }
  if (!read_graphics_environment(*instance)) return nullptr;
  try {
    instance->timeline = CaptureTimeline::load(path_from_utf8(capture));
  } catch (const std::exception& error) {
    fail_message(std::string("HANDLOCO_REPLAY_CAPTURE: ") + error.what());
    return nullptr;
  }
  if (instance->timeline.empty()) {
    fail_message(std::string("HANDLOCO_REPLAY_CAPTURE: ") + capture + ": the capture has no rows");
    return nullptr;
  }
  const std::int64_t first = instance->timeline.first_t_ns();
  instance->time_offset = first > 0 ? 0 : 1'000'000'000 - first;
  return instance;
}

}  // namespace handloco::replay_runtime
