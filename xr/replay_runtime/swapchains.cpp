// Swapchains: three VkImages each, created by the runtime on the app's VkDevice
// and handed out round robin. XR_KHR_vulkan_enable says an acquired image is
// in COLOR_ATTACHMENT_OPTIMAL (a depth one in DEPTH_STENCIL_ATTACHMENT_OPTIMAL)
// and must be back in it when released, so each image is moved there once,
// right after creation; the runtime adds the attachment usage that layout
// needs, and TRANSFER_SRC for the frame read-back.

#include <algorithm>
#include <array>

#include "runtime.hpp"

namespace handloco::replay_runtime {
namespace {

using Lock = std::lock_guard<std::mutex>;

constexpr std::uint32_t kImageCount = 3;
constexpr std::uint32_t kMaxSize = 4096;
constexpr std::uint32_t kMaxArray = 16;

// Preference order (the first is what an app that takes the first gets).
constexpr std::array<VkFormat, 5> kFormats = {VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_R8G8B8A8_UNORM,
                                              VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_B8G8R8A8_UNORM,
                                              VK_FORMAT_D32_SFLOAT};

bool is_depth(VkFormat format) { return format == VK_FORMAT_D32_SFLOAT; }

XrResult XRAPI_CALL enumerate_swapchain_formats(XrSession handle, uint32_t capacity, uint32_t* count,
                                                int64_t* formats) {
  Lock lock(runtime_mutex());
  const Session* session = find_session(handle);
  if (session == nullptr) return XR_ERROR_HANDLE_INVALID;
  // A headless session has no swapchains: no formats.
  const uint32_t n = session->vulkan ? static_cast<uint32_t>(kFormats.size()) : 0u;
  return two_call(capacity, count, formats, n, [](int64_t& out, uint32_t i) { out = kFormats[i]; });
}

VkImageUsageFlags vulkan_usage(const VulkanContext& vulkan, VkFormat format, XrSwapchainUsageFlags usage) {
  VkImageUsageFlags out = VK_IMAGE_USAGE_TRANSFER_SRC_BIT;  // the read-back copies from it
  // The layout an acquired image is in needs the attachment usage.
  out |= is_depth(format) ? VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT : VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  if ((usage & XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT) != 0) out |= VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  if ((usage & XR_SWAPCHAIN_USAGE_SAMPLED_BIT) != 0) out |= VK_IMAGE_USAGE_SAMPLED_BIT;
  if ((usage & XR_SWAPCHAIN_USAGE_UNORDERED_ACCESS_BIT) != 0) {
    VkFormatProperties properties{};
    vkGetPhysicalDeviceFormatProperties(vulkan.physical_device, format, &properties);
    // sRGB formats usually cannot be storage images: only where the format can.
    if ((properties.optimalTilingFeatures & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT) != 0) {
      out |= VK_IMAGE_USAGE_STORAGE_BIT;
    }
  }
  return out;
}

// Creates one image with its own device-local memory; false on any failure.
bool create_image(const VulkanContext& vulkan, const VkImageCreateInfo& info, SwapchainImage& out) {
  if (const VkResult r = vkCreateImage(vulkan.device, &info, nullptr, &out.image); r != VK_SUCCESS) {
    vulkan_failed("vkCreateImage", r);
    return false;
  }
  VkMemoryRequirements needs{};
  vkGetImageMemoryRequirements(vulkan.device, out.image, &needs);
  const auto type = vulkan.memory_type(needs.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (!type) return false;
  if (!vulkan.allocate(needs, *type, out.memory)) return false;
  if (const VkResult r = vkBindImageMemory(vulkan.device, out.image, out.memory, 0); r != VK_SUCCESS) {
    vulkan_failed("vkBindImageMemory", r);
    return false;
  }
  return true;
}

// UNDEFINED -> the attachment layout, for every image and layer at once.
bool initial_transition(VulkanContext& vulkan, const Swapchain& swapchain) {
  return vulkan.submit_and_wait([&](VkCommandBuffer commands) {
    std::array<VkImageMemoryBarrier, kImageCount> barriers{};
    for (std::uint32_t i = 0; i < kImageCount; ++i) {
      VkImageMemoryBarrier& b = barriers[i];
      b.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER;
      b.srcAccessMask = 0;
      b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
      b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      b.image = swapchain.images[i].image;
      b.subresourceRange = {
          static_cast<VkImageAspectFlags>(swapchain.depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT), 0,
          1, 0, swapchain.array_size};
      if (swapchain.depth) {
        b.dstAccessMask = VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
        b.newLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
      } else {
        b.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
        b.newLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
      }
    }
    const VkPipelineStageFlags dst = swapchain.depth ? VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                                           VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT
                                                     : VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, dst, 0, 0, nullptr, 0, nullptr, kImageCount,
                         barriers.data());
  });
}

XrResult XRAPI_CALL create_swapchain(XrSession handle, const XrSwapchainCreateInfo* info, XrSwapchain* out) {
  Lock lock(runtime_mutex());
  Session* session = find_session(handle);
  if (session == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || out == nullptr || info->type != XR_TYPE_SWAPCHAIN_CREATE_INFO) {
    return XR_ERROR_VALIDATION_FAILURE;
  }
  if (!session->vulkan) return XR_ERROR_VALIDATION_FAILURE;  // headless: no swapchains
  const auto format = static_cast<VkFormat>(info->format);
  if (std::find(kFormats.begin(), kFormats.end(), format) == kFormats.end()) {
    return XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED;
  }
  if (info->createFlags != 0 || info->faceCount != 1 || info->mipCount != 1 || info->sampleCount != 1 ||
      info->arraySize < 1 || info->arraySize > kMaxArray || info->width < 1 || info->width > kMaxSize ||
      info->height < 1 || info->height > kMaxSize) {
    return XR_ERROR_VALIDATION_FAILURE;
  }
  VulkanContext& vulkan = *session->vulkan;
  auto swapchain = std::make_unique<Swapchain>();
  swapchain->device = vulkan.device;
  swapchain->format = format;
  swapchain->depth = is_depth(format);
  swapchain->width = info->width;
  swapchain->height = info->height;
  swapchain->array_size = info->arraySize;
  VkImageCreateInfo image{};
  image.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
  if ((info->usageFlags & XR_SWAPCHAIN_USAGE_MUTABLE_FORMAT_BIT) != 0) image.flags = VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT;
  image.imageType = VK_IMAGE_TYPE_2D;
  image.format = format;
  image.extent = {info->width, info->height, 1};
  image.mipLevels = 1;
  image.arrayLayers = info->arraySize;
  image.samples = VK_SAMPLE_COUNT_1_BIT;
  image.tiling = VK_IMAGE_TILING_OPTIMAL;
  image.usage = vulkan_usage(vulkan, format, info->usageFlags);
  image.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  image.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImageFormatProperties limits{};
  if (vkGetPhysicalDeviceImageFormatProperties(vulkan.physical_device, format, image.imageType, image.tiling,
                                               image.usage, image.flags, &limits) != VK_SUCCESS ||
      limits.maxExtent.width < info->width || limits.maxExtent.height < info->height ||
      limits.maxArrayLayers < info->arraySize) {
    return XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED;  // the device cannot make this image
  }
  swapchain->images.resize(kImageCount);
  for (SwapchainImage& slot : swapchain->images) {
    if (!create_image(vulkan, image, slot)) return XR_ERROR_RUNTIME_FAILURE;  // the destructor frees what was made
  }
  if (!initial_transition(vulkan, *swapchain)) return XR_ERROR_RUNTIME_FAILURE;
  hand_out(session->swapchains, std::move(swapchain), out);
  return XR_SUCCESS;
}

constexpr auto destroy_swapchain = destroy_session_object<XrSwapchain, find_swapchain, &Session::swapchains>;

XrResult XRAPI_CALL enumerate_swapchain_images(XrSwapchain handle, uint32_t capacity, uint32_t* count,
                                               XrSwapchainImageBaseHeader* images) {
  Lock lock(runtime_mutex());
  const Swapchain* swapchain = find_swapchain(handle);
  if (swapchain == nullptr) return XR_ERROR_HANDLE_INVALID;
  auto* vulkan_images = reinterpret_cast<XrSwapchainImageVulkanKHR*>(images);
  if (vulkan_images != nullptr && capacity >= kImageCount) {
    for (std::uint32_t i = 0; i < kImageCount; ++i) {
      if (vulkan_images[i].type != XR_TYPE_SWAPCHAIN_IMAGE_VULKAN2_KHR) return XR_ERROR_VALIDATION_FAILURE;
    }
  }
  return two_call(capacity, count, vulkan_images, kImageCount,
                  [&](XrSwapchainImageVulkanKHR& out, uint32_t i) { out.image = swapchain->images[i].image; });
}

XrResult XRAPI_CALL acquire_swapchain_image(XrSwapchain handle, const XrSwapchainImageAcquireInfo* info,
                                            uint32_t* index) {
  Lock lock(runtime_mutex());
  Swapchain* swapchain = find_swapchain(handle);
  if (swapchain == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (index == nullptr || (info != nullptr && info->type != XR_TYPE_SWAPCHAIN_IMAGE_ACQUIRE_INFO)) {
    return XR_ERROR_VALIDATION_FAILURE;
  }
  if (swapchain->acquired.size() == kImageCount) return XR_ERROR_CALL_ORDER_INVALID;  // all acquired
  *index = swapchain->next_acquire;
  swapchain->acquired.push_back(*index);
  swapchain->next_acquire = (swapchain->next_acquire + 1) % kImageCount;
  return XR_SUCCESS;
}

// The timeout is moot: the runtime never holds an image, so it is always ready.
XrResult XRAPI_CALL wait_swapchain_image(XrSwapchain handle, const XrSwapchainImageWaitInfo* info) {
  Lock lock(runtime_mutex());
  Swapchain* swapchain = find_swapchain(handle);
  if (swapchain == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || info->type != XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO) return XR_ERROR_VALIDATION_FAILURE;
  // The oldest acquired image is waited, once, before it is released.
  if (swapchain->acquired.empty() || swapchain->front_waited) return XR_ERROR_CALL_ORDER_INVALID;
  swapchain->front_waited = true;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL release_swapchain_image(XrSwapchain handle, const XrSwapchainImageReleaseInfo* info) {
  Lock lock(runtime_mutex());
  Swapchain* swapchain = find_swapchain(handle);
  if (swapchain == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info != nullptr && info->type != XR_TYPE_SWAPCHAIN_IMAGE_RELEASE_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (swapchain->acquired.empty() || !swapchain->front_waited) return XR_ERROR_CALL_ORDER_INVALID;
  swapchain->last_released = swapchain->acquired.front();
  swapchain->acquired.pop_front();
  swapchain->front_waited = false;
  return XR_SUCCESS;
}

}  // namespace

Swapchain::~Swapchain() {
  for (const SwapchainImage& image : images) {
    if (image.image != VK_NULL_HANDLE) vkDestroyImage(device, image.image, nullptr);
    if (image.memory != VK_NULL_HANDLE) vkFreeMemory(device, image.memory, nullptr);
  }
}

PFN_xrVoidFunction swapchain_function(std::string_view name) {
  static const std::array<NamedFunction, 7> table = {{
      HANDLOCO_FUNCTION(xrEnumerateSwapchainFormats, enumerate_swapchain_formats),
      HANDLOCO_FUNCTION(xrCreateSwapchain, create_swapchain),
      HANDLOCO_FUNCTION(xrDestroySwapchain, destroy_swapchain),
      HANDLOCO_FUNCTION(xrEnumerateSwapchainImages, enumerate_swapchain_images),
      HANDLOCO_FUNCTION(xrAcquireSwapchainImage, acquire_swapchain_image),
      HANDLOCO_FUNCTION(xrWaitSwapchainImage, wait_swapchain_image),
      HANDLOCO_FUNCTION(xrReleaseSwapchainImage, release_swapchain_image),
  }};
  return find_function(table, name);
}

}  // namespace handloco::replay_runtime
