#include "xr_vulkan_device.hpp"

#include <iostream>
#include <stdexcept>
#include <string>

#include "xr_check.hpp"

namespace handloco::xr {
namespace {

std::string version_text(XrVersion v) {
  return std::to_string(XR_VERSION_MAJOR(v)) + "." + std::to_string(XR_VERSION_MINOR(v));
}

// xrCreateVulkan{Instance,Device}KHR hand back the Vulkan call's own result:
// VulkanUnavailable unless it succeeded.
void check_vulkan_result(VkResult result, const std::string& call) {
  if (result != VK_SUCCESS) {
    throw vulkan::VulkanUnavailable(call + " failed (VkResult " + std::to_string(result) + ")");
  }
}

// A Vulkan instance or device made by the runtime: `create` is xrCreateVulkanInstanceKHR or
// xrCreateVulkanDeviceKHR, `call` names both calls for the error.
template <typename Handle, typename Create, typename Info>
Handle created_by_runtime(Create create, XrInstance xr_instance, const Info& info, const std::string& call) {
  Handle handle = VK_NULL_HANDLE;
  VkResult vk_result = VK_SUCCESS;
  check_result(create(xr_instance, &info, &handle, &vk_result), call.c_str(), __FILE__, __LINE__);
  check_vulkan_result(vk_result, call);
  return handle;
}

}  // namespace

std::shared_ptr<const vulkan::DeviceHooks> runtime_device_hooks(const Instance& instance) {
  const XrInstance xr_instance = instance.handle();
  const XrSystemId system = instance.system();
  const auto requirements_call =
      instance_function<PFN_xrGetVulkanGraphicsRequirements2KHR>(xr_instance, "xrGetVulkanGraphicsRequirements2KHR");
  const auto create_instance = instance_function<PFN_xrCreateVulkanInstanceKHR>(xr_instance, "xrCreateVulkanInstanceKHR");
  const auto graphics_device = instance_function<PFN_xrGetVulkanGraphicsDevice2KHR>(xr_instance, "xrGetVulkanGraphicsDevice2KHR");
  const auto create_device = instance_function<PFN_xrCreateVulkanDeviceKHR>(xr_instance, "xrCreateVulkanDeviceKHR");

  // The spec requires this call before a session; it also says which Vulkan the runtime takes.
  auto requirements = xr_struct<XrGraphicsRequirementsVulkan2KHR>(XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN2_KHR);
  HANDLOCO_XR_CHECK(requirements_call(xr_instance, system, &requirements));
  const XrVersion wanted = XR_MAKE_VERSION(1, 2, 0);  // the renderer's VK_API_VERSION_1_2
  const auto major_minor = [](XrVersion v) { return XR_MAKE_VERSION(XR_VERSION_MAJOR(v), XR_VERSION_MINOR(v), 0); };
  if (major_minor(requirements.minApiVersionSupported) > wanted) {
    throw std::runtime_error("the OpenXR runtime needs Vulkan " + version_text(requirements.minApiVersionSupported) +
                             " or newer; handloco's renderer uses Vulkan 1.2");
  }
  if (major_minor(requirements.maxApiVersionSupported) < wanted) {
    // The maximum is what the runtime was tested with, not a hard limit (the spec).
    std::cerr << "handloco xr: the runtime was tested with Vulkan up to "
              << version_text(requirements.maxApiVersionSupported) << "; the renderer uses 1.2\n";
  }

  auto hooks = std::make_shared<vulkan::DeviceHooks>();
  hooks->create_instance = [=](const VkInstanceCreateInfo& info) {
    auto create = xr_struct<XrVulkanInstanceCreateInfoKHR>(XR_TYPE_VULKAN_INSTANCE_CREATE_INFO_KHR);
    create.systemId = system;
    create.pfnGetInstanceProcAddr = &vkGetInstanceProcAddr;
    create.vulkanCreateInfo = &info;
    return created_by_runtime<VkInstance>(create_instance, xr_instance, create,
                                          "vkCreateInstance through xrCreateVulkanInstanceKHR");
  };
  hooks->physical_device = [=](VkInstance vk_instance) {
    auto info = xr_struct<XrVulkanGraphicsDeviceGetInfoKHR>(XR_TYPE_VULKAN_GRAPHICS_DEVICE_GET_INFO_KHR);
    info.systemId = system;
    info.vulkanInstance = vk_instance;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    HANDLOCO_XR_CHECK(graphics_device(xr_instance, &info, &physical));
    return physical;
  };
  hooks->create_device = [=](VkPhysicalDevice physical, const VkDeviceCreateInfo& info) {
    auto create = xr_struct<XrVulkanDeviceCreateInfoKHR>(XR_TYPE_VULKAN_DEVICE_CREATE_INFO_KHR);
    create.systemId = system;
    create.pfnGetInstanceProcAddr = &vkGetInstanceProcAddr;
    create.vulkanPhysicalDevice = physical;
    create.vulkanCreateInfo = &info;
    return created_by_runtime<VkDevice>(create_device, xr_instance, create,
                                        "vkCreateDevice through xrCreateVulkanDeviceKHR");
  };
  return hooks;
}

XrGraphicsBindingVulkan2KHR graphics_binding(const vulkan::DeviceHandles& handles) {
  auto binding = xr_struct<XrGraphicsBindingVulkan2KHR>(XR_TYPE_GRAPHICS_BINDING_VULKAN2_KHR);
  binding.instance = handles.instance;
  binding.physicalDevice = handles.physical;
  binding.device = handles.device;
  binding.queueFamilyIndex = handles.queue_family;
  binding.queueIndex = handles.queue_index;
  return binding;
}

}  // namespace handloco::xr
