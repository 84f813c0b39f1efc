// The OpenXR functions the replay runtime implements, and xrGetInstanceProcAddr.
//
// The loader fills its dispatch table with EVERY core function, so all 55 of
// OpenXR 1.0 (openxr.h, XR_VERSION_1_0) are answered: those here in the table
// below, views (views.cpp), swapchains (swapchains.cpp) and actions
// (actions.cpp) from their own files.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <thread>
#include <vector>

#include "runtime.hpp"

namespace handloco::replay_runtime {
namespace {

using Lock = std::lock_guard<std::mutex>;

// The first kHandExtensions are hand tracking's (hidden together by
// HANDLOCO_REPLAY_NO_HAND_TRACKING=1).
constexpr std::size_t kHandExtensions = 2;
constexpr std::array<XrExtensionProperties, 4> kExtensions = {{
    {XR_TYPE_EXTENSION_PROPERTIES, nullptr, XR_EXT_HAND_TRACKING_EXTENSION_NAME, XR_EXT_hand_tracking_SPEC_VERSION},
    {XR_TYPE_EXTENSION_PROPERTIES, nullptr, XR_FB_HAND_TRACKING_AIM_EXTENSION_NAME,
     XR_FB_hand_tracking_aim_SPEC_VERSION},
    {XR_TYPE_EXTENSION_PROPERTIES, nullptr, XR_MND_HEADLESS_EXTENSION_NAME, XR_MND_headless_SPEC_VERSION},
    {XR_TYPE_EXTENSION_PROPERTIES, nullptr, XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME, XR_KHR_vulkan_enable2_SPEC_VERSION},
}};

constexpr std::array<XrReferenceSpaceType, 3> kSpaces = {
    XR_REFERENCE_SPACE_TYPE_VIEW, XR_REFERENCE_SPACE_TYPE_LOCAL, XR_REFERENCE_SPACE_TYPE_STAGE};

bool valid_pose(const XrPosef& pose) {
  const auto& q = pose.orientation;
  const float norm = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  return norm > 0.99f && norm < 1.01f;
}

// --- instance ---

// HANDLOCO_REPLAY_NO_HAND_TRACKING=1 hides XR_EXT_hand_tracking (and
// XR_FB_hand_tracking_aim, which needs it): how the tests meet a runtime
// without hand tracking.
bool offers_hand_tracking() {
  const char* value = std::getenv("HANDLOCO_REPLAY_NO_HAND_TRACKING");
  return value == nullptr || std::string_view(value) != "1";
}

// XR_FB_hand_tracking_aim is offered only with HANDLOCO_REPLAY_HAND_AIM=1: Debian's
// 1.0.20 core validation layer rejects the aim struct where the spec chains it
// (XrHandJointLocationsEXT::next; its registry had it on the locate info), so an app
// that uses the extension correctly cannot run clean under that layer.
bool offers_hand_aim() {
  const char* value = std::getenv("HANDLOCO_REPLAY_HAND_AIM");
  return offers_hand_tracking() && value != nullptr && std::string_view(value) == "1";
}

XrResult XRAPI_CALL enumerate_instance_extension_properties(const char* layerName, uint32_t capacity,
                                                            uint32_t* count, XrExtensionProperties* properties) {
  if (layerName != nullptr) return XR_ERROR_API_LAYER_NOT_PRESENT;
  std::vector<const XrExtensionProperties*> offered;
  for (std::size_t i = 0; i < kExtensions.size(); ++i) {
    if (i < kHandExtensions && !offers_hand_tracking()) continue;
    if (std::string_view(kExtensions[i].extensionName) == XR_FB_HAND_TRACKING_AIM_EXTENSION_NAME && !offers_hand_aim()) {
      continue;
    }
    offered.push_back(&kExtensions[i]);
  }
  return two_call(capacity, count, properties, static_cast<uint32_t>(offered.size()),
                  [&](XrExtensionProperties& out, uint32_t i) {
                    std::memcpy(out.extensionName, offered[i]->extensionName, sizeof(out.extensionName));
                    out.extensionVersion = offered[i]->extensionVersion;
                  });
}

XrResult XRAPI_CALL enumerate_api_layer_properties(uint32_t capacity, uint32_t* count, XrApiLayerProperties* props) {
  return two_call(capacity, count, props, 0u, [](XrApiLayerProperties&, uint32_t) {});
}

XrResult XRAPI_CALL create_instance(const XrInstanceCreateInfo* info, XrInstance* out) {
  if (info == nullptr || out == nullptr || info->type != XR_TYPE_INSTANCE_CREATE_INFO) {
    return XR_ERROR_VALIDATION_FAILURE;
  }
  if (XR_VERSION_MAJOR(info->applicationInfo.apiVersion) != 1) return XR_ERROR_API_VERSION_UNSUPPORTED;
  bool hand_tracking = false, hand_tracking_aim = false, headless = false, vulkan_enable2 = false;
  for (uint32_t i = 0; i < info->enabledExtensionCount; ++i) {
    const std::string_view name = info->enabledExtensionNames[i];
    if (name == XR_EXT_HAND_TRACKING_EXTENSION_NAME && offers_hand_tracking()) {
      hand_tracking = true;
    } else if (name == XR_FB_HAND_TRACKING_AIM_EXTENSION_NAME && offers_hand_aim()) {
      hand_tracking_aim = true;
    } else if (name == XR_MND_HEADLESS_EXTENSION_NAME) {
      headless = true;
    } else if (name == XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME) {
      vulkan_enable2 = true;
    } else {
      return XR_ERROR_EXTENSION_NOT_PRESENT;
    }
  }
  // XR_FB_hand_tracking_aim requires XR_EXT_hand_tracking. The 1.0.20 headers
  // have no XR_ERROR_EXTENSION_DEPENDENCY_NOT_ENABLED (later versions' code for this).
  if (hand_tracking_aim && !hand_tracking) return XR_ERROR_VALIDATION_FAILURE;
  Lock lock(runtime_mutex());
  if (current_instance()) return XR_ERROR_LIMIT_REACHED;  // one instance per process
  auto instance = make_instance_from_environment();
  if (!instance) return XR_ERROR_RUNTIME_FAILURE;
  instance->hand_tracking = hand_tracking;
  instance->hand_tracking_aim = hand_tracking_aim;
  instance->headless = headless;
  instance->vulkan_enable2 = vulkan_enable2;
  current_instance() = std::move(instance);
  *out = reinterpret_cast<XrInstance>(current_instance().get());
  return XR_SUCCESS;
}

XrResult XRAPI_CALL destroy_instance(XrInstance handle) {
  Lock lock(runtime_mutex());
  if (find_instance(handle) == nullptr) return XR_ERROR_HANDLE_INVALID;
  current_instance().reset();  // with its session, spaces and trackers
  return XR_SUCCESS;
}

XrResult XRAPI_CALL get_instance_properties(XrInstance handle, XrInstanceProperties* properties) {
  Lock lock(runtime_mutex());
  if (find_instance(handle) == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (properties == nullptr || properties->type != XR_TYPE_INSTANCE_PROPERTIES) return XR_ERROR_VALIDATION_FAILURE;
  properties->runtimeVersion = XR_MAKE_VERSION(0, 1, 0);
  std::strncpy(properties->runtimeName, "handloco replay runtime", XR_MAX_RUNTIME_NAME_SIZE - 1);
  return XR_SUCCESS;
}

XrResult XRAPI_CALL poll_event(XrInstance handle, XrEventDataBuffer* event) {
  Lock lock(runtime_mutex());
  Instance* instance = find_instance(handle);
  if (instance == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (event == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  if (instance->events.empty()) return XR_EVENT_UNAVAILABLE;
  *event = instance->events.front();
  instance->events.pop_front();
  return XR_SUCCESS;
}

// The enumerant's name from the registry's list, or null for a value not in it.
#define HANDLOCO_NAME_CASE(n, v) \
  case n:                        \
    return #n;
const char* enum_name(XrResult value) {
  switch (value) {
    XR_LIST_ENUM_XrResult(HANDLOCO_NAME_CASE)
    default:
      return nullptr;
  }
}
const char* enum_name(XrStructureType value) {
  switch (value) {
    XR_LIST_ENUM_XrStructureType(HANDLOCO_NAME_CASE)
    default:
      return nullptr;
  }
}
#undef HANDLOCO_NAME_CASE

XrResult XRAPI_CALL result_to_string(XrInstance handle, XrResult value, char buffer[XR_MAX_RESULT_STRING_SIZE]) {
  Lock lock(runtime_mutex());
  if (find_instance(handle) == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (const char* name = enum_name(value); name != nullptr) {
    std::strncpy(buffer, name, XR_MAX_RESULT_STRING_SIZE - 1);
  } else {
    std::snprintf(buffer, XR_MAX_RESULT_STRING_SIZE, "XR_%s_%d", value < 0 ? "UNKNOWN_FAILURE" : "UNKNOWN_SUCCESS",
                  static_cast<int>(value));
  }
  buffer[XR_MAX_RESULT_STRING_SIZE - 1] = '\0';
  return XR_SUCCESS;
}

XrResult XRAPI_CALL structure_type_to_string(XrInstance handle, XrStructureType value,
                                             char buffer[XR_MAX_STRUCTURE_NAME_SIZE]) {
  Lock lock(runtime_mutex());
  if (find_instance(handle) == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (const char* name = enum_name(value); name != nullptr) {
    std::strncpy(buffer, name, XR_MAX_STRUCTURE_NAME_SIZE - 1);
  } else {
    std::snprintf(buffer, XR_MAX_STRUCTURE_NAME_SIZE, "XR_UNKNOWN_STRUCTURE_TYPE_%d", static_cast<int>(value));
  }
  buffer[XR_MAX_STRUCTURE_NAME_SIZE - 1] = '\0';
  return XR_SUCCESS;
}

// --- system ---

XrResult XRAPI_CALL get_system(XrInstance handle, const XrSystemGetInfo* info, XrSystemId* system) {
  Lock lock(runtime_mutex());
  if (find_instance(handle) == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || system == nullptr || info->type != XR_TYPE_SYSTEM_GET_INFO) {
    return XR_ERROR_VALIDATION_FAILURE;
  }
  if (info->formFactor != XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY) return XR_ERROR_FORM_FACTOR_UNSUPPORTED;
  *system = kSystemId;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL get_system_properties(XrInstance handle, XrSystemId system, XrSystemProperties* properties) {
  Lock lock(runtime_mutex());
  Instance* instance = find_instance(handle);
  if (instance == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (system != kSystemId) return XR_ERROR_SYSTEM_INVALID;
  if (properties == nullptr || properties->type != XR_TYPE_SYSTEM_PROPERTIES) return XR_ERROR_VALIDATION_FAILURE;
  properties->systemId = kSystemId;
  properties->vendorId = 0;
  std::strncpy(properties->systemName, "handloco replay (recorded capture)", XR_MAX_SYSTEM_NAME_SIZE - 1);
  properties->graphicsProperties = {0, 0, 0};
  properties->trackingProperties = {XR_TRUE, XR_TRUE};
  for (auto* next = static_cast<XrBaseOutStructure*>(properties->next); next != nullptr; next = next->next) {
    if (next->type == XR_TYPE_SYSTEM_HAND_TRACKING_PROPERTIES_EXT) {
      reinterpret_cast<XrSystemHandTrackingPropertiesEXT*>(next)->supportsHandTracking =
          instance->hand_tracking ? XR_TRUE : XR_FALSE;
    }
  }
  return XR_SUCCESS;
}

XrResult XRAPI_CALL enumerate_environment_blend_modes(XrInstance handle, XrSystemId system,
                                                      XrViewConfigurationType, uint32_t capacity, uint32_t* count,
                                                      XrEnvironmentBlendMode* modes) {
  Lock lock(runtime_mutex());
  if (find_instance(handle) == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (system != kSystemId) return XR_ERROR_SYSTEM_INVALID;
  return two_call(capacity, count, modes, 1u,
                  [](XrEnvironmentBlendMode& out, uint32_t) { out = XR_ENVIRONMENT_BLEND_MODE_OPAQUE; });
}

// --- session ---

XrResult XRAPI_CALL create_session(XrInstance handle, const XrSessionCreateInfo* info, XrSession* out) {
  Lock lock(runtime_mutex());
  Instance* instance = find_instance(handle);
  if (instance == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || out == nullptr || info->type != XR_TYPE_SESSION_CREATE_INFO) {
    return XR_ERROR_VALIDATION_FAILURE;
  }
  if (info->systemId != kSystemId) return XR_ERROR_SYSTEM_INVALID;
  const XrGraphicsBindingVulkanKHR* binding = nullptr;
  for (auto* next = static_cast<const XrBaseInStructure*>(info->next); next != nullptr; next = next->next) {
    if (next->type == XR_TYPE_GRAPHICS_BINDING_VULKAN2_KHR) {
      binding = reinterpret_cast<const XrGraphicsBindingVulkanKHR*>(next);
    }
  }
  if (binding == nullptr && !instance->headless) return XR_ERROR_GRAPHICS_DEVICE_INVALID;
  if (binding != nullptr) {
    if (!instance->vulkan_enable2) return XR_ERROR_GRAPHICS_DEVICE_INVALID;
    if (!instance->graphics_requirements_called) return XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING;
    if (binding->instance == VK_NULL_HANDLE || binding->physicalDevice == VK_NULL_HANDLE ||
        binding->device == VK_NULL_HANDLE) {
      return XR_ERROR_GRAPHICS_DEVICE_INVALID;
    }
    // The binding must name the device xrGetVulkanGraphicsDevice2KHR chose (when it was asked).
    if (instance->vk_physical_device != VK_NULL_HANDLE && binding->physicalDevice != instance->vk_physical_device) {
      return XR_ERROR_GRAPHICS_DEVICE_INVALID;
    }
  }
  if (instance->session) return XR_ERROR_LIMIT_REACHED;
  auto session = std::make_unique<Session>();
  if (binding != nullptr) {
    session->vulkan = make_vulkan_context(*binding);
    if (!session->vulkan) return XR_ERROR_GRAPHICS_DEVICE_INVALID;
  } else if (!instance->frames_dir.empty()) {
    std::fprintf(stderr, "handloco replay runtime: HANDLOCO_REPLAY_FRAMES_DIR is set, but this session is "
                         "headless (no graphics): no frames can be written\n");
  }
  instance->session = std::move(session);
  const XrTime now = instance->frame_time(0);
  instance->queue_state(XR_SESSION_STATE_IDLE, now);
  instance->queue_state(XR_SESSION_STATE_READY, now);
  *out = reinterpret_cast<XrSession>(instance->session.get());
  return XR_SUCCESS;
}

XrResult XRAPI_CALL destroy_session(XrSession handle) {
  Lock lock(runtime_mutex());
  if (find_session(handle) == nullptr) return XR_ERROR_HANDLE_INVALID;
  Instance& instance = *current_instance();
  instance.session.reset();
  // Its events die with it.
  std::erase_if(instance.events, [&](const XrEventDataBuffer& e) {
    return e.type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED &&
           reinterpret_cast<const XrEventDataSessionStateChanged*>(&e)->session == handle;
  });
  return XR_SUCCESS;
}

XrResult XRAPI_CALL begin_session(XrSession handle, const XrSessionBeginInfo* info) {
  Lock lock(runtime_mutex());
  Session* session = find_session(handle);
  if (session == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || info->type != XR_TYPE_SESSION_BEGIN_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (session->running) return XR_ERROR_SESSION_RUNNING;
  if (session->state != XR_SESSION_STATE_READY) return XR_ERROR_SESSION_NOT_READY;
  // Headless: primaryViewConfigurationType is ignored (there are no views);
  // a graphics session has only PRIMARY_STEREO.
  if (session->vulkan && !current_instance()->headless &&
      info->primaryViewConfigurationType != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO) {
    return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
  }
  session->running = true;
  Instance& instance = *current_instance();
  const XrTime now = instance.frame_time(session->frame_index);
  instance.queue_state(XR_SESSION_STATE_SYNCHRONIZED, now);
  instance.queue_state(XR_SESSION_STATE_VISIBLE, now);
  instance.queue_state(XR_SESSION_STATE_FOCUSED, now);
  return XR_SUCCESS;
}

void queue_stopping(Instance& instance, Session& session) {
  if (session.stopping_sent) return;
  session.stopping_sent = true;
  const XrTime now = instance.frame_time(session.frame_index);
  // A well-behaved runtime steps down through the states it went up.
  if (session.state == XR_SESSION_STATE_FOCUSED) instance.queue_state(XR_SESSION_STATE_VISIBLE, now);
  if (session.state == XR_SESSION_STATE_VISIBLE) instance.queue_state(XR_SESSION_STATE_SYNCHRONIZED, now);
  instance.queue_state(XR_SESSION_STATE_STOPPING, now);
}

XrResult XRAPI_CALL end_session(XrSession handle) {
  Lock lock(runtime_mutex());
  Session* session = find_session(handle);
  if (session == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (!session->running) return XR_ERROR_SESSION_NOT_RUNNING;
  if (session->state != XR_SESSION_STATE_STOPPING) return XR_ERROR_SESSION_NOT_STOPPING;
  session->running = false;
  session->frame_waited = session->frame_begun = false;
  Instance& instance = *current_instance();
  const XrTime now = instance.frame_time(session->frame_index);
  instance.queue_state(XR_SESSION_STATE_IDLE, now);
  if (session->restart_after_stop) {
    // HANDLOCO_REPLAY_STOP_AT: the headset was taken off, and is put on again:
    // READY, and the next xrBeginSession goes on from the same frame.
    session->restart_after_stop = false;
    session->stopping_sent = false;
    instance.queue_state(XR_SESSION_STATE_READY, now);
  } else {
    // The capture is over (or the app asked to exit): nothing to restart.
    instance.queue_state(XR_SESSION_STATE_EXITING, now);
  }
  return XR_SUCCESS;
}

XrResult XRAPI_CALL request_exit_session(XrSession handle) {
  Lock lock(runtime_mutex());
  Session* session = find_session(handle);
  if (session == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (!session->running) return XR_ERROR_SESSION_NOT_RUNNING;
  session->restart_after_stop = false;  // the app wants out: EXITING after xrEndSession
  queue_stopping(*current_instance(), *session);
  return XR_SUCCESS;
}

// --- frames (virtual clock: no sleeping) ---

XrResult XRAPI_CALL wait_frame(XrSession handle, const XrFrameWaitInfo* info, XrFrameState* state) {
  Lock lock(runtime_mutex());
  Session* session = find_session(handle);
  if (session == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (state == nullptr || state->type != XR_TYPE_FRAME_STATE || (info != nullptr && info->type != XR_TYPE_FRAME_WAIT_INFO)) {
    return XR_ERROR_VALIDATION_FAILURE;
  }
  if (!session->running) return XR_ERROR_SESSION_NOT_RUNNING;
  const Instance& instance = *current_instance();
  state->predictedDisplayTime = instance.frame_time(session->frame_index);
  state->predictedDisplayPeriod = std::llround(1e9 / instance.rate_hz);
  state->shouldRender = session->state == XR_SESSION_STATE_VISIBLE || session->state == XR_SESSION_STATE_FOCUSED
                            ? XR_TRUE : XR_FALSE;
  if (instance.realtime) {
    // Frame k is due k periods after frame 0; a frame that is late is not waited for.
    const auto now = std::chrono::steady_clock::now();
    if (session->frame_index == 0) current_instance()->pace_origin = now;
    const auto due = instance.pace_origin + std::chrono::nanoseconds(std::llround(
                                                static_cast<double>(session->frame_index) * 1e9 / instance.rate_hz));
    if (due > now) std::this_thread::sleep_for(due - now);
  }
  session->waited_index = session->frame_index++;
  session->frame_waited = true;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL begin_frame(XrSession handle, const XrFrameBeginInfo* info) {
  Lock lock(runtime_mutex());
  Session* session = find_session(handle);
  if (session == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info != nullptr && info->type != XR_TYPE_FRAME_BEGIN_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (!session->running) return XR_ERROR_SESSION_NOT_RUNNING;
  if (!session->frame_waited) return XR_ERROR_CALL_ORDER_INVALID;
  session->frame_waited = false;
  const bool discarded = session->frame_begun;  // the previous begun frame is dropped
  session->frame_begun = true;
  session->begun_index = session->waited_index;
  if (discarded) return XR_FRAME_DISCARDED;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL end_frame(XrSession handle, const XrFrameEndInfo* info) {
  Lock lock(runtime_mutex());
  Session* session = find_session(handle);
  if (session == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || info->type != XR_TYPE_FRAME_END_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (!session->running) return XR_ERROR_SESSION_NOT_RUNNING;
  if (!session->frame_begun) return XR_ERROR_CALL_ORDER_INVALID;
  if (info->displayTime <= 0) return XR_ERROR_TIME_INVALID;
  if (info->environmentBlendMode != XR_ENVIRONMENT_BLEND_MODE_OPAQUE) {
    return XR_ERROR_ENVIRONMENT_BLEND_MODE_UNSUPPORTED;
  }
  Instance& instance = *current_instance();
  const XrCompositionLayerProjection* projection = nullptr;
  if (const XrResult checked = check_layers(*session, *info, &projection); XR_FAILED(checked)) return checked;
  session->frame_begun = false;
  const std::int64_t k = session->begun_index;
  XrResult result = XR_SUCCESS;
  if (projection != nullptr && !instance.frames_dir.empty() && k % instance.frames_every == 0) {
    result = write_frame(instance, *session, *projection, k);
  }
  if (instance.frame_time(session->frame_index) > instance.last_time()) {
    // The capture ends after its last row's frame: the next frame would be past it.
    session->restart_after_stop = false;
    queue_stopping(instance, *session);
  } else if (instance.stop_at_ns && !session->stop_at_done &&
             instance.frame_time(k) >= instance.timeline.first_t_ns() + instance.time_offset + *instance.stop_at_ns) {
    // HANDLOCO_REPLAY_STOP_AT: the headset is taken off once; the session is to come back.
    session->stop_at_done = true;
    session->restart_after_stop = true;
    queue_stopping(instance, *session);
  }
  return result;
}

// --- spaces ---

XrResult XRAPI_CALL enumerate_reference_spaces(XrSession handle, uint32_t capacity, uint32_t* count,
                                               XrReferenceSpaceType* spaces) {
  Lock lock(runtime_mutex());
  if (find_session(handle) == nullptr) return XR_ERROR_HANDLE_INVALID;
  return two_call(capacity, count, spaces, static_cast<uint32_t>(kSpaces.size()),
                  [](XrReferenceSpaceType& out, uint32_t i) { out = kSpaces[i]; });
}

XrResult XRAPI_CALL create_reference_space(XrSession handle, const XrReferenceSpaceCreateInfo* info, XrSpace* out) {
  Lock lock(runtime_mutex());
  Session* session = find_session(handle);
  if (session == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || out == nullptr || info->type != XR_TYPE_REFERENCE_SPACE_CREATE_INFO) {
    return XR_ERROR_VALIDATION_FAILURE;
  }
  if (std::find(kSpaces.begin(), kSpaces.end(), info->referenceSpaceType) == kSpaces.end()) {
    return XR_ERROR_REFERENCE_SPACE_UNSUPPORTED;
  }
  if (!valid_pose(info->poseInReferenceSpace)) return XR_ERROR_POSE_INVALID;
  auto space = std::make_unique<Space>();
  space->type = info->referenceSpaceType;
  space->offset = from_xr(info->poseInReferenceSpace);
  space->offset.orientation.normalize();
  hand_out(session->spaces, std::move(space), out);
  return XR_SUCCESS;
}

XrResult XRAPI_CALL get_reference_space_bounds_rect(XrSession handle, XrReferenceSpaceType type, XrExtent2Df* bounds) {
  Lock lock(runtime_mutex());
  if (find_session(handle) == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (bounds == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  if (std::find(kSpaces.begin(), kSpaces.end(), type) == kSpaces.end()) return XR_ERROR_REFERENCE_SPACE_UNSUPPORTED;
  *bounds = {0.0f, 0.0f};
  return XR_SPACE_BOUNDS_UNAVAILABLE;  // a recording knows no play area
}

XrResult XRAPI_CALL locate_space(XrSpace space_handle, XrSpace base_handle, XrTime time, XrSpaceLocation* location) {
  Lock lock(runtime_mutex());
  Space* space = find_space(space_handle);
  Space* base = find_space(base_handle);
  if (space == nullptr || base == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (location == nullptr || location->type != XR_TYPE_SPACE_LOCATION) return XR_ERROR_VALIDATION_FAILURE;
  if (time <= 0) return XR_ERROR_TIME_INVALID;
  const Instance& instance = *current_instance();
  const auto a = locate_in_capture(instance, *space, time);
  const auto b = locate_in_capture(instance, *base, time);
  for (auto* next = static_cast<XrBaseOutStructure*>(location->next); next != nullptr; next = next->next) {
    if (next->type == XR_TYPE_SPACE_VELOCITY) reinterpret_cast<XrSpaceVelocity*>(next)->velocityFlags = 0;
  }
  if (!a || !b) {
    location->locationFlags = 0;
    location->pose = {{0, 0, 0, 1}, {0, 0, 0}};
    return XR_SUCCESS;
  }
  location->pose = to_xr(compose(inverse(*b), *a));
  location->locationFlags = XR_SPACE_LOCATION_ORIENTATION_VALID_BIT | XR_SPACE_LOCATION_POSITION_VALID_BIT |
                            XR_SPACE_LOCATION_ORIENTATION_TRACKED_BIT | XR_SPACE_LOCATION_POSITION_TRACKED_BIT;
  return XR_SUCCESS;
}

constexpr auto destroy_space = destroy_session_object<XrSpace, find_space, &Session::spaces>;

// --- XR_EXT_hand_tracking ---

XrResult XRAPI_CALL create_hand_tracker(XrSession handle, const XrHandTrackerCreateInfoEXT* info,
                                        XrHandTrackerEXT* out) {
  Lock lock(runtime_mutex());
  Session* session = find_session(handle);
  if (session == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || out == nullptr || info->type != XR_TYPE_HAND_TRACKER_CREATE_INFO_EXT ||
      (info->hand != XR_HAND_LEFT_EXT && info->hand != XR_HAND_RIGHT_EXT) ||
      info->handJointSet != XR_HAND_JOINT_SET_DEFAULT_EXT) {
    return XR_ERROR_VALIDATION_FAILURE;
  }
  auto tracker = std::make_unique<HandTracker>();
  tracker->hand = info->hand == XR_HAND_LEFT_EXT ? Hand::Left : Hand::Right;
  hand_out(session->trackers, std::move(tracker), out);
  return XR_SUCCESS;
}

constexpr auto destroy_hand_tracker = destroy_session_object<XrHandTrackerEXT, find_tracker, &Session::trackers>;

XrResult XRAPI_CALL locate_hand_joints(XrHandTrackerEXT handle, const XrHandJointsLocateInfoEXT* info,
                                       XrHandJointLocationsEXT* locations) {
  Lock lock(runtime_mutex());
  HandTracker* tracker = find_tracker(handle);
  if (tracker == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || locations == nullptr || info->type != XR_TYPE_HAND_JOINTS_LOCATE_INFO_EXT ||
      locations->type != XR_TYPE_HAND_JOINT_LOCATIONS_EXT || locations->jointCount != XR_HAND_JOINT_COUNT_EXT ||
      locations->jointLocations == nullptr) {
    return XR_ERROR_VALIDATION_FAILURE;
  }
  Space* base = find_space(info->baseSpace);
  if (base == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info->time <= 0) return XR_ERROR_TIME_INVALID;
  const Instance& instance = *current_instance();
  XrHandJointVelocitiesEXT* velocities = nullptr;
  for (auto* next = static_cast<XrBaseOutStructure*>(locations->next); next != nullptr; next = next->next) {
    if (next->type == XR_TYPE_HAND_JOINT_VELOCITIES_EXT) velocities = reinterpret_cast<XrHandJointVelocitiesEXT*>(next);
  }
  if (velocities != nullptr) {
    if (velocities->jointCount != XR_HAND_JOINT_COUNT_EXT || velocities->jointVelocities == nullptr) {
      return XR_ERROR_VALIDATION_FAILURE;
    }
    for (uint32_t j = 0; j < velocities->jointCount; ++j) velocities->jointVelocities[j] = {0, {0, 0, 0}, {0, 0, 0}};
  }
  const HandFrame frame = instance.timeline.hand(tracker->hand, info->time - instance.time_offset);
  const auto base_pose = locate_in_capture(instance, *base, info->time);
  locations->isActive = frame.active && base_pose ? XR_TRUE : XR_FALSE;
  const Pose base_from_capture = base_pose ? inverse(*base_pose) : Pose{};
  for (std::size_t j = 0; j < kJointCount; ++j) {
    XrHandJointLocationEXT& out = locations->jointLocations[j];
    out = {0, {{0, 0, 0, 1}, {0, 0, 0}}, 0.0f};
    if (locations->isActive == XR_FALSE) continue;  // an inactive hand: every joint invalid
    const JointPose& joint = frame.joints[j];
    Pose pose;
    pose.position = joint.position.cast<double>();
    pose.orientation = joint.orientation.cast<double>();
    const XrPosef located = to_xr(compose(base_from_capture, pose));
    if (joint.position_valid()) out.pose.position = located.position;
    if (joint.orientation_valid()) out.pose.orientation = located.orientation;
    // Each half moves into the base space on its own (a position needs only
    // the base's pose), so a joint valid in one half only stays that way.
    out.locationFlags = joint.flags;
    out.radius = joint.radius;
  }
  if (instance.hand_tracking_aim) {
    // XR_FB_hand_tracking_aim: the aim is the index tip (no pinch: a recording
    // has no pinch strengths), and HANDLOCO_REPLAY_SYSTEM_GESTURE's window
    // raises the system gesture on an active hand.
    XrHandTrackingAimFlagsFB status = 0;
    XrPosef aim{{0, 0, 0, 1}, {0, 0, 0}};
    if (locations->isActive == XR_TRUE) {
      status = XR_HAND_TRACKING_AIM_COMPUTED_BIT_FB | XR_HAND_TRACKING_AIM_VALID_BIT_FB;
      aim = locations->jointLocations[XR_HAND_JOINT_INDEX_TIP_EXT].pose;  // identity where invalid
      const std::int64_t since_first = info->time - instance.time_offset - instance.timeline.first_t_ns();
      if (instance.system_gesture_ns && since_first >= instance.system_gesture_ns->first &&
          since_first < instance.system_gesture_ns->second) {
        status |= XR_HAND_TRACKING_AIM_SYSTEM_GESTURE_BIT_FB;
      }
    }
    const auto fill = [&](XrHandTrackingAimStateFB& state) {
      state.status = status;
      state.aimPose = aim;
      state.pinchStrengthIndex = state.pinchStrengthMiddle = state.pinchStrengthRing = state.pinchStrengthLittle =
          0.0f;
    };
    // The spec chains it on the locations; the 1.0.20 header's comment says
    // on the locate info (const there, but an output all the same).
    for (auto* next = static_cast<XrBaseOutStructure*>(locations->next); next != nullptr; next = next->next) {
      if (next->type == XR_TYPE_HAND_TRACKING_AIM_STATE_FB) fill(*reinterpret_cast<XrHandTrackingAimStateFB*>(next));
    }
    for (auto* next = static_cast<const XrBaseInStructure*>(info->next); next != nullptr; next = next->next) {
      if (next->type == XR_TYPE_HAND_TRACKING_AIM_STATE_FB) {
        fill(*reinterpret_cast<XrHandTrackingAimStateFB*>(const_cast<XrBaseInStructure*>(next)));
      }
    }
  }
  return XR_SUCCESS;
}

// --- the dispatch table ---

struct Entry {
  std::string_view name;
  PFN_xrVoidFunction function;
  const char* extension;  // null: core (only XR_EXT_hand_tracking's are listed here)
};

#define HANDLOCO_IMPL(name, impl) Entry{#name, as_void(static_cast<PFN_##name>(impl)), nullptr}
#define HANDLOCO_EXT(name, impl, ext) Entry{#name, as_void(static_cast<PFN_##name>(impl)), ext}

XrResult XRAPI_CALL get_instance_proc_addr_impl(XrInstance, const char*, PFN_xrVoidFunction*);

const std::array<Entry, 28>& entries() {
  static const std::array<Entry, 28> table = {
      // OpenXR 1.0's session, space and frame functions (views, swapchains and
      // actions: their own files).
      HANDLOCO_IMPL(xrGetInstanceProcAddr, get_instance_proc_addr_impl),
      HANDLOCO_IMPL(xrEnumerateApiLayerProperties, enumerate_api_layer_properties),
      HANDLOCO_IMPL(xrEnumerateInstanceExtensionProperties, enumerate_instance_extension_properties),
      HANDLOCO_IMPL(xrCreateInstance, create_instance),
      HANDLOCO_IMPL(xrDestroyInstance, destroy_instance),
      HANDLOCO_IMPL(xrGetInstanceProperties, get_instance_properties),
      HANDLOCO_IMPL(xrPollEvent, poll_event),
      HANDLOCO_IMPL(xrResultToString, result_to_string),
      HANDLOCO_IMPL(xrStructureTypeToString, structure_type_to_string),
      HANDLOCO_IMPL(xrGetSystem, get_system),
      HANDLOCO_IMPL(xrGetSystemProperties, get_system_properties),
      HANDLOCO_IMPL(xrEnumerateEnvironmentBlendModes, enumerate_environment_blend_modes),
      HANDLOCO_IMPL(xrCreateSession, create_session),
      HANDLOCO_IMPL(xrDestroySession, destroy_session),
      HANDLOCO_IMPL(xrEnumerateReferenceSpaces, enumerate_reference_spaces),
      HANDLOCO_IMPL(xrCreateReferenceSpace, create_reference_space),
      HANDLOCO_IMPL(xrGetReferenceSpaceBoundsRect, get_reference_space_bounds_rect),
      HANDLOCO_IMPL(xrLocateSpace, locate_space),
      HANDLOCO_IMPL(xrDestroySpace, destroy_space),
      HANDLOCO_IMPL(xrBeginSession, begin_session),
      HANDLOCO_IMPL(xrEndSession, end_session),
      HANDLOCO_IMPL(xrRequestExitSession, request_exit_session),
      HANDLOCO_IMPL(xrWaitFrame, wait_frame),
      HANDLOCO_IMPL(xrBeginFrame, begin_frame),
      HANDLOCO_IMPL(xrEndFrame, end_frame),
      // XR_EXT_hand_tracking, only once enabled.
      HANDLOCO_EXT(xrCreateHandTrackerEXT, create_hand_tracker, XR_EXT_HAND_TRACKING_EXTENSION_NAME),
      HANDLOCO_EXT(xrDestroyHandTrackerEXT, destroy_hand_tracker, XR_EXT_HAND_TRACKING_EXTENSION_NAME),
      HANDLOCO_EXT(xrLocateHandJointsEXT, locate_hand_joints, XR_EXT_HAND_TRACKING_EXTENSION_NAME),
  };
  return table;
}

XrResult XRAPI_CALL get_instance_proc_addr_impl(XrInstance instance_handle, const char* name,
                                                PFN_xrVoidFunction* function) {
  if (name == nullptr || function == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  *function = nullptr;
  Lock lock(runtime_mutex());
  const Instance* instance = nullptr;
  if (instance_handle != XR_NULL_HANDLE) {
    instance = find_instance(instance_handle);
    if (instance == nullptr) return XR_ERROR_HANDLE_INVALID;
  }
  for (const Entry& entry : entries()) {
    if (entry.name != name) continue;
    // Extension functions exist only on an instance that enabled the extension.
    if (entry.extension != nullptr && (instance == nullptr || !instance->hand_tracking)) {
      return XR_ERROR_FUNCTION_UNSUPPORTED;
    }
    *function = entry.function;
    return XR_SUCCESS;
  }
  const std::string_view wanted = name;
  for (const auto lookup : {view_function, swapchain_function, action_function}) {
    if (const PFN_xrVoidFunction found = lookup(wanted); found != nullptr) {
      *function = found;
      return XR_SUCCESS;
    }
  }
  if (const PFN_xrVoidFunction found = vulkan_graphics_function(wanted); found != nullptr) {
    if (instance == nullptr || !instance->vulkan_enable2) return XR_ERROR_FUNCTION_UNSUPPORTED;
    *function = found;
    return XR_SUCCESS;
  }
  return XR_ERROR_FUNCTION_UNSUPPORTED;
}

}  // namespace

XrResult XRAPI_CALL get_instance_proc_addr(XrInstance instance, const char* name, PFN_xrVoidFunction* function) {
  return get_instance_proc_addr_impl(instance, name, function);
}

}  // namespace handloco::replay_runtime
