// The runtime's own Vulkan objects in a graphics session: a command pool, one
// command buffer and a fence on the app's queue. Every use records, submits
// and waits for the fence before returning, so nothing of the runtime's is
// ever in flight when an OpenXR call returns (and the pool can be destroyed
// with the session without waiting).

#include <cstdio>
#include <vector>

#include "runtime.hpp"

namespace handloco::replay_runtime {

void vulkan_failed(const char* call, VkResult result) {
  std::fprintf(stderr, "handloco replay runtime: %s failed: VkResult %d\n", call, static_cast<int>(result));
}

VulkanContext::~VulkanContext() {
  if (device == VK_NULL_HANDLE) return;
  if (fence != VK_NULL_HANDLE) vkDestroyFence(device, fence, nullptr);
  if (pool != VK_NULL_HANDLE) vkDestroyCommandPool(device, pool, nullptr);  // frees `commands` too
}

std::unique_ptr<VulkanContext> make_vulkan_context(const XrGraphicsBindingVulkanKHR& binding) {
  // A queue the device cannot have would be invalid usage in vkGetDeviceQueue: refuse it first.
  std::uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(binding.physicalDevice, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(binding.physicalDevice, &count, families.data());
  if (binding.queueFamilyIndex >= count || binding.queueIndex >= families[binding.queueFamilyIndex].queueCount) {
    return nullptr;
  }
  auto context = std::make_unique<VulkanContext>();
  context->instance = binding.instance;
  context->physical_device = binding.physicalDevice;
  context->device = binding.device;
  context->queue_family = binding.queueFamilyIndex;
  vkGetDeviceQueue(binding.device, binding.queueFamilyIndex, binding.queueIndex, &context->queue);
  if (context->queue == VK_NULL_HANDLE) return nullptr;

  VkCommandPoolCreateInfo pool_info{};
  pool_info.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
  pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;  // one buffer, re-recorded each use
  pool_info.queueFamilyIndex = binding.queueFamilyIndex;
  if (const VkResult r = vkCreateCommandPool(binding.device, &pool_info, nullptr, &context->pool); r != VK_SUCCESS) {
    vulkan_failed("vkCreateCommandPool", r);
    return nullptr;
  }
  VkCommandBufferAllocateInfo alloc{};
  alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  alloc.commandPool = context->pool;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  if (const VkResult r = vkAllocateCommandBuffers(binding.device, &alloc, &context->commands); r != VK_SUCCESS) {
    vulkan_failed("vkAllocateCommandBuffers", r);
    return nullptr;
  }
  VkFenceCreateInfo fence_info{};
  fence_info.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  if (const VkResult r = vkCreateFence(binding.device, &fence_info, nullptr, &context->fence); r != VK_SUCCESS) {
    vulkan_failed("vkCreateFence", r);
    return nullptr;
  }
  return context;
}

bool VulkanContext::begin_commands() {
  if (const VkResult r = vkResetCommandBuffer(commands, 0); r != VK_SUCCESS) {
    vulkan_failed("vkResetCommandBuffer", r);
    return false;
  }
  VkCommandBufferBeginInfo begin{};
  begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  if (const VkResult r = vkBeginCommandBuffer(commands, &begin); r != VK_SUCCESS) {
    vulkan_failed("vkBeginCommandBuffer", r);
    return false;
  }
  return true;
}

bool VulkanContext::end_submit_wait() {
  if (const VkResult r = vkEndCommandBuffer(commands); r != VK_SUCCESS) {
    vulkan_failed("vkEndCommandBuffer", r);
    return false;
  }
  VkSubmitInfo submit{};
  submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &commands;
  if (const VkResult r = vkQueueSubmit(queue, 1, &submit, fence); r != VK_SUCCESS) {
    vulkan_failed("vkQueueSubmit", r);
    return false;
  }
  if (const VkResult r = vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX); r != VK_SUCCESS) {
    vulkan_failed("vkWaitForFences", r);
    return false;
  }
  if (const VkResult r = vkResetFences(device, 1, &fence); r != VK_SUCCESS) {
    vulkan_failed("vkResetFences", r);
    return false;
  }
  return true;
}

std::optional<std::uint32_t> VulkanContext::memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags flags) const {
  VkPhysicalDeviceMemoryProperties memory{};
  vkGetPhysicalDeviceMemoryProperties(physical_device, &memory);
  for (std::uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
    if ((type_bits & (1u << i)) != 0 && (memory.memoryTypes[i].propertyFlags & flags) == flags) return i;
  }
  return std::nullopt;
}

bool VulkanContext::allocate(const VkMemoryRequirements& needs, std::uint32_t type, VkDeviceMemory& out) const {
  VkMemoryAllocateInfo alloc{};
  alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
  alloc.allocationSize = needs.size;
  alloc.memoryTypeIndex = type;
  if (const VkResult r = vkAllocateMemory(device, &alloc, nullptr, &out); r != VK_SUCCESS) {
    vulkan_failed("vkAllocateMemory", r);
    return false;
  }
  return true;
}

}  // namespace handloco::replay_runtime
