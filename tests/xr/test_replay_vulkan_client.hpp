#pragma once
// A small OpenXR + Vulkan client for the replay runtime's graphics tests: an
// XR_KHR_vulkan_enable2 session on lavapipe, made through the real OpenXR
// loader, with VK_LAYER_KHRONOS_validation on and a debug messenger that
// counts its warnings and errors (the tests require none).

#include <vulkan/vulkan.h>
#define XR_USE_GRAPHICS_API_VULKAN
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

#include <string>
#include <vector>

namespace handloco::xr_test {

// Sets the variables every case needs (runtime, capture, rate, lavapipe) and
// clears the runtime's optional ones; a case sets more after.
void set_replay_environment();

// xrCreateInstance for OpenXR 1.0 with `extensions`, named `application`.
XrResult create_test_instance(const char* application, const std::vector<const char*>& extensions,
                              XrInstance* instance);

// xrWaitFrame into *frame, then xrBeginFrame, on `session`; false if either fails.
bool wait_and_begin_frame(XrSession session, XrFrameState* frame);

class VulkanXrClient {
 public:
  VulkanXrClient() = default;
  VulkanXrClient(const VulkanXrClient&) = delete;
  VulkanXrClient& operator=(const VulkanXrClient&) = delete;
  ~VulkanXrClient();  // destroys everything, in OpenXR's and Vulkan's order

  // xrCreateInstance with XR_KHR_vulkan_enable2 (and XR_MND_headless if asked), xrGetSystem.
  XrResult create_instance(bool headless = false);
  // The Vulkan instance (with the validation layer and the messenger), the
  // physical device and the device, all through XR_KHR_vulkan_enable2.
  // `requirements`: call xrGetVulkanGraphicsRequirements2KHR first. False on failure.
  bool create_vulkan(bool requirements = true);
  // xrCreateSession with the Vulkan binding (or none: `with_binding` false).
  XrResult create_session(bool with_binding = true);
  // Polls events until READY, begins the session, creates a LOCAL space.
  bool begin();
  // Polls one event; false when none. The state of a state-change event in *state.
  bool poll(XrSessionState* state);

  // Records and submits `record` on the queue and waits for it.
  template <typename Record>
  bool submit(Record record) {
    if (!begin_commands()) return false;
    record(commands_);
    return end_commands();
  }

  XrInstance instance = XR_NULL_HANDLE;
  XrSystemId system = XR_NULL_SYSTEM_ID;
  XrSession session = XR_NULL_HANDLE;
  XrSpace local = XR_NULL_HANDLE;
  VkInstance vk_instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  std::uint32_t queue_family = 0;
  VkQueue queue = VK_NULL_HANDLE;
  std::vector<XrSwapchain> swapchains;  // destroyed before the session

  // The validation layer's warnings and errors so far.
  static std::vector<std::string>& messages();

 private:
  bool begin_commands();
  bool end_commands();
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer commands_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
};

}  // namespace handloco::xr_test
