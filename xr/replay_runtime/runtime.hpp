#pragma once
// The replay runtime's state: one instance (OpenXR allows a runtime to refuse
// a second), its system, at most one session, its spaces, hand trackers,
// swapchains and (inert) actions.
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
#include <string_view>
#include <utility>
#include <vector>

#include "capture_timeline.hpp"
#include "openxr_includes.hpp"

namespace handloco::replay_runtime {

struct Action;
struct Space {
  XrReferenceSpaceType type = XR_REFERENCE_SPACE_TYPE_LOCAL;
  Pose offset;                // poseInReferenceSpace (or poseInActionSpace)
  bool action_space = false;  // a recording has no controllers: never locatable
  Action* action = nullptr;   // an action space's action (destroying it drops the space)
};

struct HandTracker {
  Hand hand = Hand::Right;
};

// The app's Vulkan objects from XrGraphicsBindingVulkan2KHR, and the
// runtime's own command pool, command buffer and fence on the app's queue
// (for the swapchains' first layout transition and the frame read-back).
// Destroying it frees the runtime's objects; the app's stay the app's.
struct VulkanContext {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  std::uint32_t queue_family = 0;
  VkQueue queue = VK_NULL_HANDLE;
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandBuffer commands = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;

  VulkanContext() = default;
  VulkanContext(const VulkanContext&) = delete;
  VulkanContext& operator=(const VulkanContext&) = delete;
  ~VulkanContext();
  // Records `record` into the command buffer, submits it on the queue and waits
  // for it (fence). False (after a message on stderr) when a Vulkan call fails.
  template <typename Record>
  bool submit_and_wait(Record record);
  bool begin_commands();
  bool end_submit_wait();
  // A memory type among `type_bits` with `flags`; nullopt when none.
  std::optional<std::uint32_t> memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags flags) const;
  // Allocates `needs.size` bytes of memory type `type` into `out`; false (after
  // a message on stderr) when vkAllocateMemory fails.
  bool allocate(const VkMemoryRequirements& needs, std::uint32_t type, VkDeviceMemory& out) const;
};

// Creates the pool, command buffer and fence; nullptr (after a message) on failure.
std::unique_ptr<VulkanContext> make_vulkan_context(const XrGraphicsBindingVulkanKHR& binding);
// Prints a failed Vulkan call on stderr (the runtime's only way to say why).
void vulkan_failed(const char* call, VkResult result);

struct SwapchainImage {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
};

struct Swapchain {
  VkDevice device = VK_NULL_HANDLE;  // for the destructor
  VkFormat format = VK_FORMAT_UNDEFINED;
  bool depth = false;
  std::uint32_t width = 0, height = 0, array_size = 1;
  std::vector<SwapchainImage> images;
  std::deque<std::uint32_t> acquired;  // acquire order; front is the next to wait/release
  bool front_waited = false;           // acquired.front() has been waited
  std::uint32_t next_acquire = 0;      // round robin
  std::optional<std::uint32_t> last_released;

  Swapchain() = default;
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;
  ~Swapchain();
};

struct ActionSet {
  std::string name;
  std::map<Action*, std::unique_ptr<Action>> actions;
  bool attached = false;
};
struct Action {
  ActionSet* set = nullptr;
  std::string name;
  XrActionType type = XR_ACTION_TYPE_BOOLEAN_INPUT;
};

struct Session {
  XrSessionState state = XR_SESSION_STATE_UNKNOWN;
  bool running = false;
  bool stopping_sent = false;
  bool restart_after_stop = false;  // HANDLOCO_REPLAY_STOP_AT's stop: READY again, not EXITING
  bool stop_at_done = false;        // STOP_AT stops once
  bool attached = false;            // xrAttachSessionActionSets called
  std::int64_t frame_index = 0;     // the next frame xrWaitFrame hands out
  std::int64_t waited_index = 0;    // the frame the last xrWaitFrame handed out
  std::int64_t begun_index = 0;     // the frame begun (xrBeginFrame)
  bool frame_waited = false;        // a waited frame not yet begun
  bool frame_begun = false;         // a begun frame not yet ended
  // Graphics sessions only; declared first so that it outlives the swapchains.
  std::unique_ptr<VulkanContext> vulkan;
  // Owned by the session: destroying it destroys them (as OpenXR says).
  std::map<Space*, std::unique_ptr<Space>> spaces;
  std::map<HandTracker*, std::unique_ptr<HandTracker>> trackers;
  std::map<Swapchain*, std::unique_ptr<Swapchain>> swapchains;
};

struct Instance {
  CaptureTimeline timeline{{}, {}, {}};
  double rate_hz = 72.0;
  // XrTime = capture t_ns + time_offset: 0 for a capture in XrTime already
  // (t_ns > 0), else the capture starts at 1 s (XrTime must be positive).
  std::int64_t time_offset = 0;
  bool hand_tracking = false;  // XR_EXT_hand_tracking enabled
  bool hand_tracking_aim = false;  // XR_FB_hand_tracking_aim enabled (needs hand_tracking)
  bool headless = false;       // XR_MND_headless enabled
  bool vulkan_enable2 = false; // XR_KHR_vulkan_enable2 enabled
  bool graphics_requirements_called = false;  // xrGetVulkanGraphicsRequirements2KHR (xrCreateSession needs it)
  // The VkInstance and VkPhysicalDevice xrGetVulkanGraphicsDevice2KHR saw:
  // xrCreateVulkanDeviceKHR needs the instance to look up vkCreateDevice.
  VkInstance vk_instance = VK_NULL_HANDLE;
  VkPhysicalDevice vk_physical_device = VK_NULL_HANDLE;
  // HANDLOCO_REPLAY_VIEW_SIZE: each view's recommended image size.
  std::uint32_t view_width = 512, view_height = 512;
  // HANDLOCO_REPLAY_FRAMES_DIR (empty: none) and _EVERY.
  std::filesystem::path frames_dir;
  std::int64_t frames_every = 1;
  // HANDLOCO_REPLAY_STOP_AT in ns of capture time after its first row (nullopt: unset).
  std::optional<std::int64_t> stop_at_ns;
  // HANDLOCO_REPLAY_SYSTEM_GESTURE=S1-S2: [begin, end) in ns of capture time
  // after its first row, when an active hand's aim state has
  // XR_HAND_TRACKING_AIM_SYSTEM_GESTURE_BIT_FB (nullopt: unset, never).
  std::optional<std::pair<std::int64_t, std::int64_t>> system_gesture_ns;
  // The path table: XrPath p names paths[p - 1].
  std::vector<std::string> paths;
  std::map<std::string, XrPath> path_ids;
  std::map<ActionSet*, std::unique_ptr<ActionSet>> action_sets;
  std::deque<XrEventDataBuffer> events;
  // After the action sets: a session's action spaces name their actions.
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
Swapchain* find_swapchain(XrSwapchain handle);
ActionSet* find_action_set(XrActionSet handle);
Action* find_action(XrAction handle);

// Handles out: `owner` keeps `object` (keyed by its address) and the app gets
// that address as the handle, which the find_* above check.
template <typename Handle, typename T>
void hand_out(std::map<T*, std::unique_ptr<T>>& owner, std::unique_ptr<T> object, Handle* out) {
  T* raw = object.get();
  owner.emplace(raw, std::move(object));
  *out = reinterpret_cast<Handle>(raw);
}

// xrDestroy* of what the session owns (spaces, hand trackers, swapchains):
// XR_ERROR_HANDLE_INVALID unless `find` knows the handle, else the session's
// `owned` map drops (and so destroys) the object.
template <typename Handle, auto find, auto owned>
XrResult XRAPI_CALL destroy_session_object(Handle handle) {
  std::lock_guard<std::mutex> lock(runtime_mutex());
  auto* object = find(handle);
  if (object == nullptr) return XR_ERROR_HANDLE_INVALID;
  (current_instance()->session.get()->*owned).erase(object);
  return XR_SUCCESS;
}

// Capture-space pose of a space at XrTime t (nullopt: not locatable then).
std::optional<Pose> locate_in_capture(const Instance& instance, const Space& space, XrTime t);
XrPosef to_xr(const Pose& pose);
Pose from_xr(const XrPosef& pose);
Pose compose(const Pose& a, const Pose& b);  // a * b
Pose inverse(const Pose& pose);

// Reads the environment and the capture for xrCreateInstance; on failure prints
// why on stderr and returns nullptr.
std::unique_ptr<Instance> make_instance_from_environment();

// The two-call idiom for an array of `count` items.
template <typename T, typename Fill>
XrResult two_call(uint32_t capacity, uint32_t* count_out, T* items, uint32_t count, Fill fill) {
  if (count_out == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  *count_out = count;
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < count) return XR_ERROR_SIZE_INSUFFICIENT;
  if (items == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  for (uint32_t i = 0; i < count; ++i) fill(items[i], i);
  return XR_SUCCESS;
}

// xrEndFrame's layers: XR_SUCCESS (with the first projection layer, or null)
// or the error the spec names (frame_layers.cpp).
XrResult check_layers(const Session& session, const XrFrameEndInfo& info,
                      const XrCompositionLayerProjection** projection);

// Reads back the projection layer of the frame being ended and writes its PNG
// (frame_readback.cpp); XR_SUCCESS or XR_ERROR_RUNTIME_FAILURE.
XrResult write_frame(const Instance& instance, Session& session, const XrCompositionLayerProjection& layer,
                     std::int64_t frame);

template <typename F>
PFN_xrVoidFunction as_void(F f) {
  return reinterpret_cast<PFN_xrVoidFunction>(f);
}
struct NamedFunction {
  std::string_view name;
  PFN_xrVoidFunction function;
};
#define HANDLOCO_FUNCTION(name, impl) NamedFunction{#name, as_void(static_cast<PFN_##name>(impl))}
template <typename Table>
PFN_xrVoidFunction find_function(const Table& table, std::string_view name) {
  for (const NamedFunction& entry : table) {
    if (entry.name == name) return entry.function;
  }
  return nullptr;
}

// The entry points of each concept's file, by name (null: not there).
PFN_xrVoidFunction vulkan_graphics_function(std::string_view name);
PFN_xrVoidFunction swapchain_function(std::string_view name);
PFN_xrVoidFunction view_function(std::string_view name);
PFN_xrVoidFunction action_function(std::string_view name);

XrResult XRAPI_CALL get_instance_proc_addr(XrInstance instance, const char* name, PFN_xrVoidFunction* function);

template <typename Record>
bool VulkanContext::submit_and_wait(Record record) {
  if (!begin_commands()) return false;
  record(commands);
  return end_submit_wait();
}

}  // namespace handloco::replay_runtime
