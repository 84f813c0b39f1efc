#include "test_replay_vulkan_client.hpp"

#include <cstdlib>
#include <cstring>
#include <iostream>

namespace handloco::xr_test {
namespace {

template <typename Pfn>
Pfn xr_function(XrInstance instance, const char* name) {
  PFN_xrVoidFunction function = nullptr;
  if (XR_FAILED(xrGetInstanceProcAddr(instance, name, &function))) return nullptr;
  return reinterpret_cast<Pfn>(function);
}

VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
                                          const VkDebugUtilsMessengerCallbackDataEXT* data, void*) {
  VulkanXrClient::messages().emplace_back(data != nullptr && data->pMessage != nullptr ? data->pMessage : "?");
  std::cerr << "vulkan validation: " << VulkanXrClient::messages().back() << '\n';
  return VK_FALSE;
}

VkDebugUtilsMessengerCreateInfoEXT messenger_info() {
  VkDebugUtilsMessengerCreateInfoEXT info{};
  info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = on_message;
  return info;
}

}  // namespace

void set_replay_environment() {
  setenv("XR_RUNTIME_JSON", HANDLOCO_REPLAY_RUNTIME_JSON, 1);
  setenv("HANDLOCO_REPLAY_CAPTURE", HANDLOCO_SOURCE_DIR "/assets/captures/demo.capture.csv", 1);
  setenv("HANDLOCO_REPLAY_RATE", "45", 1);
  setenv("VK_ICD_FILENAMES", HANDLOCO_LAVAPIPE_ICD, 1);
  for (const char* name : {"HANDLOCO_REPLAY_FRAMES_DIR", "HANDLOCO_REPLAY_FRAMES_EVERY", "HANDLOCO_REPLAY_VIEW_SIZE",
                           "HANDLOCO_REPLAY_STOP_AT", "HANDLOCO_REPLAY_PACE", "HANDLOCO_REPLAY_NO_HAND_TRACKING",
                           "HANDLOCO_REPLAY_SYSTEM_GESTURE", "HANDLOCO_REPLAY_HAND_AIM",
                           "XR_ENABLE_API_LAYERS"}) {
    unsetenv(name);
  }
}

XrResult create_test_instance(const char* application, const std::vector<const char*>& extensions,
                              XrInstance* instance) {
  XrInstanceCreateInfo info{};
  info.type = XR_TYPE_INSTANCE_CREATE_INFO;
  std::strncpy(info.applicationInfo.applicationName, application, XR_MAX_APPLICATION_NAME_SIZE - 1);
  info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.enabledExtensionNames = extensions.data();
  return xrCreateInstance(&info, instance);
}

bool wait_and_begin_frame(XrSession session, XrFrameState* frame) {
  *frame = {};
  frame->type = XR_TYPE_FRAME_STATE;
  return xrWaitFrame(session, nullptr, frame) == XR_SUCCESS && xrBeginFrame(session, nullptr) == XR_SUCCESS;
}

std::vector<std::string>& VulkanXrClient::messages() {
  static std::vector<std::string> list;
  return list;
}

XrResult VulkanXrClient::create_instance(bool headless) {
  std::vector<const char*> extensions = {XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME};
  if (headless) extensions.push_back(XR_MND_HEADLESS_EXTENSION_NAME);
  const XrResult result = create_test_instance("test_replay_vulkan", extensions, &instance);
  if (XR_FAILED(result)) return result;
  XrSystemGetInfo system_info{};
  system_info.type = XR_TYPE_SYSTEM_GET_INFO;
  system_info.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
  return xrGetSystem(instance, &system_info, &system);
}

bool VulkanXrClient::create_vulkan(bool requirements) {
  if (requirements) {
    auto get = xr_function<PFN_xrGetVulkanGraphicsRequirements2KHR>(instance, "xrGetVulkanGraphicsRequirements2KHR");
    XrGraphicsRequirementsVulkanKHR needs{};
    needs.type = XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN2_KHR;
    if (get == nullptr || XR_FAILED(get(instance, system, &needs))) return false;
  }
  auto create_instance_fn = xr_function<PFN_xrCreateVulkanInstanceKHR>(instance, "xrCreateVulkanInstanceKHR");
  auto get_device = xr_function<PFN_xrGetVulkanGraphicsDevice2KHR>(instance, "xrGetVulkanGraphicsDevice2KHR");
  auto create_device = xr_function<PFN_xrCreateVulkanDeviceKHR>(instance, "xrCreateVulkanDeviceKHR");
  if (create_instance_fn == nullptr || get_device == nullptr || create_device == nullptr) return false;

  const char* layer = "VK_LAYER_KHRONOS_validation";
  const char* extension = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
  VkApplicationInfo app{};
  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.pApplicationName = "test_replay_vulkan";
  app.apiVersion = VK_API_VERSION_1_1;
  const VkDebugUtilsMessengerCreateInfoEXT messenger_create = messenger_info();
  // Synchronization validation too: the runtime's barriers around its copies
  // must order them against the app's rendering, not only get layouts right.
  const VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features{};
  features.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT;
  features.pNext = &messenger_create;  // the messenger also sees vkCreateInstance itself
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = enables;
  VkInstanceCreateInfo vk_info{};
  vk_info.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  vk_info.pNext = &features;
  vk_info.pApplicationInfo = &app;
  vk_info.enabledLayerCount = 1;
  vk_info.ppEnabledLayerNames = &layer;
  vk_info.enabledExtensionCount = 1;
  vk_info.ppEnabledExtensionNames = &extension;
  XrVulkanInstanceCreateInfoKHR xr_info{};
  xr_info.type = XR_TYPE_VULKAN_INSTANCE_CREATE_INFO_KHR;
  xr_info.systemId = system;
  xr_info.pfnGetInstanceProcAddr = &vkGetInstanceProcAddr;
  xr_info.vulkanCreateInfo = &vk_info;
  VkResult vk_result = VK_ERROR_UNKNOWN;
  if (XR_FAILED(create_instance_fn(instance, &xr_info, &vk_instance, &vk_result)) || vk_result != VK_SUCCESS) {
    return false;
  }
  auto create_messenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(vk_instance, "vkCreateDebugUtilsMessengerEXT"));
  if (create_messenger == nullptr ||
      create_messenger(vk_instance, &messenger_create, nullptr, &messenger_) != VK_SUCCESS) {
    return false;
  }
  XrVulkanGraphicsDeviceGetInfoKHR get_info{};
  get_info.type = XR_TYPE_VULKAN_GRAPHICS_DEVICE_GET_INFO_KHR;
  get_info.systemId = system;
  get_info.vulkanInstance = vk_instance;
  if (XR_FAILED(get_device(instance, &get_info, &physical_device))) return false;

  std::uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device, &count, families.data());
  queue_family = count;
  for (std::uint32_t i = 0; i < count; ++i) {
    if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) != 0) {
      queue_family = i;
      break;
    }
  }
  if (queue_family == count) return false;
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{};
  queue_info.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
  queue_info.queueFamilyIndex = queue_family;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;
  VkDeviceCreateInfo device_info{};
  device_info.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
  device_info.queueCreateInfoCount = 1;
  device_info.pQueueCreateInfos = &queue_info;
  XrVulkanDeviceCreateInfoKHR xr_device{};
  xr_device.type = XR_TYPE_VULKAN_DEVICE_CREATE_INFO_KHR;
  xr_device.systemId = system;
  xr_device.pfnGetInstanceProcAddr = &vkGetInstanceProcAddr;
  xr_device.vulkanPhysicalDevice = physical_device;
  xr_device.vulkanCreateInfo = &device_info;
  if (XR_FAILED(create_device(instance, &xr_device, &device, &vk_result)) || vk_result != VK_SUCCESS) return false;
  vkGetDeviceQueue(device, queue_family, 0, &queue);

  VkCommandPoolCreateInfo pool_info{};
  pool_info.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
  pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool_info.queueFamilyIndex = queue_family;
  if (vkCreateCommandPool(device, &pool_info, nullptr, &pool_) != VK_SUCCESS) return false;
  VkCommandBufferAllocateInfo alloc{};
  alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  alloc.commandPool = pool_;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  if (vkAllocateCommandBuffers(device, &alloc, &commands_) != VK_SUCCESS) return false;
  VkFenceCreateInfo fence_info{};
  fence_info.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  return vkCreateFence(device, &fence_info, nullptr, &fence_) == VK_SUCCESS;
}

XrResult VulkanXrClient::create_session(bool with_binding) {
  XrGraphicsBindingVulkanKHR binding{};
  binding.type = XR_TYPE_GRAPHICS_BINDING_VULKAN2_KHR;
  binding.instance = vk_instance;
  binding.physicalDevice = physical_device;
  binding.device = device;
  binding.queueFamilyIndex = queue_family;
  binding.queueIndex = 0;
  XrSessionCreateInfo info{};
  info.type = XR_TYPE_SESSION_CREATE_INFO;
  info.next = with_binding ? &binding : nullptr;
  info.systemId = system;
  return xrCreateSession(instance, &info, &session);
}

bool VulkanXrClient::poll(XrSessionState* state) {
  XrEventDataBuffer event{};
  event.type = XR_TYPE_EVENT_DATA_BUFFER;
  if (xrPollEvent(instance, &event) != XR_SUCCESS) return false;
  if (event.type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED) {
    *state = reinterpret_cast<const XrEventDataSessionStateChanged*>(&event)->state;
  }
  return true;
}

bool VulkanXrClient::begin() {
  XrSessionState state = XR_SESSION_STATE_UNKNOWN;
  while (state != XR_SESSION_STATE_READY) {
    if (!poll(&state)) return false;
  }
  XrSessionBeginInfo begin_info{};
  begin_info.type = XR_TYPE_SESSION_BEGIN_INFO;
  begin_info.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  if (XR_FAILED(xrBeginSession(session, &begin_info))) return false;
  XrReferenceSpaceCreateInfo space{};
  space.type = XR_TYPE_REFERENCE_SPACE_CREATE_INFO;
  space.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_LOCAL;
  space.poseInReferenceSpace.orientation.w = 1.0f;
  return XR_SUCCEEDED(xrCreateReferenceSpace(session, &space, &local));
}

bool VulkanXrClient::begin_commands() {
  if (vkResetCommandBuffer(commands_, 0) != VK_SUCCESS) return false;
  VkCommandBufferBeginInfo begin_info{};
  begin_info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  begin_info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  return vkBeginCommandBuffer(commands_, &begin_info) == VK_SUCCESS;
}

bool VulkanXrClient::end_commands() {
  if (vkEndCommandBuffer(commands_) != VK_SUCCESS) return false;
  VkSubmitInfo submit_info{};
  submit_info.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  submit_info.commandBufferCount = 1;
  submit_info.pCommandBuffers = &commands_;
  if (vkQueueSubmit(queue, 1, &submit_info, fence_) != VK_SUCCESS) return false;
  if (vkWaitForFences(device, 1, &fence_, VK_TRUE, UINT64_MAX) != VK_SUCCESS) return false;
  return vkResetFences(device, 1, &fence_) == VK_SUCCESS;
}

VulkanXrClient::~VulkanXrClient() {
  for (XrSwapchain swapchain : swapchains) xrDestroySwapchain(swapchain);
  if (local != XR_NULL_HANDLE) xrDestroySpace(local);
  if (session != XR_NULL_HANDLE) xrDestroySession(session);  // before the device: it owns images on it
  if (device != VK_NULL_HANDLE) {
    vkDeviceWaitIdle(device);
    if (fence_ != VK_NULL_HANDLE) vkDestroyFence(device, fence_, nullptr);
    if (pool_ != VK_NULL_HANDLE) vkDestroyCommandPool(device, pool_, nullptr);
    vkDestroyDevice(device, nullptr);
  }
  if (messenger_ != VK_NULL_HANDLE) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(vk_instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy != nullptr) destroy(vk_instance, messenger_, nullptr);
  }
  if (vk_instance != VK_NULL_HANDLE) vkDestroyInstance(vk_instance, nullptr);
  if (instance != XR_NULL_HANDLE) xrDestroyInstance(instance);
}

}  // namespace handloco::xr_test
