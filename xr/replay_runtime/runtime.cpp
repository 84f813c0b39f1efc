// The runtime's process-wide state: creating it from the environment, handle
// lookup, the virtual clock and the event queue.

#include "runtime.hpp"

#include <charconv>
#include <string_view>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>

namespace handloco::replay_runtime {
namespace {

void fail_message(const std::string& what) { std::cerr << "handloco replay runtime: " << what << '\n'; }

}  // namespace

std::mutex& runtime_mutex() {
  static std::mutex mutex;
  return mutex;
}

std::unique_ptr<Instance>& current_instance() {
  static std::unique_ptr<Instance> instance;
  return instance;
}

Instance* find_instance(XrInstance handle) {
  Instance* live = current_instance().get();
  return live != nullptr && reinterpret_cast<Instance*>(handle) == live ? live : nullptr;
}

Session* find_session(XrSession handle) {
  Instance* instance = current_instance().get();
  if (instance == nullptr || !instance->session) return nullptr;
  return reinterpret_cast<Session*>(handle) == instance->session.get() ? instance->session.get() : nullptr;
}

Space* find_space(XrSpace handle) {
  Instance* instance = current_instance().get();
  if (instance == nullptr || !instance->session) return nullptr;
  auto* space = reinterpret_cast<Space*>(handle);
  return instance->session->spaces.count(space) != 0 ? space : nullptr;
}

HandTracker* find_tracker(XrHandTrackerEXT handle) {
  Instance* instance = current_instance().get();
  if (instance == nullptr || !instance->session) return nullptr;
  auto* tracker = reinterpret_cast<HandTracker*>(handle);
  return instance->session->trackers.count(tracker) != 0 ? tracker : nullptr;
}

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
  const char* capture = std::getenv("HANDLOCO_REPLAY_CAPTURE");
  if (capture == nullptr || *capture == '\0') {
    fail_message("HANDLOCO_REPLAY_CAPTURE is not set: set it to the capture CSV v1 file to replay");
    return nullptr;
  }
  auto instance =
      std::make_unique<Instance>(Instance{CaptureTimeline({}, {}, {}), 72.0, 0, false, false, {}, {}, false, {}});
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
  if (const char* frames = std::getenv("HANDLOCO_REPLAY_FRAMES_DIR"); frames != nullptr && *frames != '\0') {
    // Frames exist only in graphics sessions, which this runtime does not offer yet.
    fail_message("HANDLOCO_REPLAY_FRAMES_DIR is set, but this runtime has only headless sessions "
                 "(no XR_KHR_vulkan_enable2 yet): no frames will be written");
  }
  try {
    instance->timeline = CaptureTimeline::load(capture);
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
