// HANDLOCO_REPLAY_FRAMES_DIR: a projection layer's two views, read back from
// the most recently released image of each view's swapchain, as one PNG per
// frame (left view | right view), FRAMES_DIR/frame_NNNNNN.png with NNNNNN the
// frame's index on the virtual clock. What a headset would show, for tests.

#include <algorithm>
#include <array>
#include <cstdio>
#include <exception>
#include <string>

#include "handloco/io/png.hpp"
#include "runtime.hpp"

namespace handloco::replay_runtime {
namespace {

// A host-visible buffer the view's pixels are copied into; freed on scope exit.
struct ReadbackBuffer {
  VkDevice device = VK_NULL_HANDLE;
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  bool coherent = false;
  ReadbackBuffer() = default;
  ReadbackBuffer(const ReadbackBuffer&) = delete;
  ReadbackBuffer& operator=(const ReadbackBuffer&) = delete;
  ~ReadbackBuffer() {
    if (buffer != VK_NULL_HANDLE) vkDestroyBuffer(device, buffer, nullptr);
    if (memory != VK_NULL_HANDLE) vkFreeMemory(device, memory, nullptr);
  }
};

bool make_buffer(const VulkanContext& vulkan, VkDeviceSize size, ReadbackBuffer& out) {
  out.device = vulkan.device;
  VkBufferCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
  info.size = size;
  info.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  if (const VkResult r = vkCreateBuffer(vulkan.device, &info, nullptr, &out.buffer); r != VK_SUCCESS) {
    vulkan_failed("vkCreateBuffer", r);
    return false;
  }
  VkMemoryRequirements needs{};
  vkGetBufferMemoryRequirements(vulkan.device, out.buffer, &needs);
  auto type = vulkan.memory_type(needs.memoryTypeBits,
                                 VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  out.coherent = type.has_value();
  if (!type) type = vulkan.memory_type(needs.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
  if (!type) return false;
  if (!vulkan.allocate(needs, *type, out.memory)) return false;
  if (const VkResult r = vkBindBufferMemory(vulkan.device, out.buffer, out.memory, 0); r != VK_SUCCESS) {
    vulkan_failed("vkBindBufferMemory", r);
    return false;
  }
  return true;
}

VkImageMemoryBarrier layer_barrier(VkImage image, std::uint32_t layer, VkImageLayout from, VkImageLayout to,
                                   VkAccessFlags src, VkAccessFlags dst) {
  VkImageMemoryBarrier b{};
  b.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER;
  b.srcAccessMask = src;
  b.dstAccessMask = dst;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, layer, 1};
  return b;
}

// Records one view's copy: attachment layout -> transfer source, copy the
// rect, back to the attachment layout (where the app expects it next time).
void record_copy(VkCommandBuffer commands, VkImage image, const XrSwapchainSubImage& sub, VkBuffer buffer) {
  const std::uint32_t layer = sub.imageArrayIndex;
  const VkImageMemoryBarrier to_src =
      layer_barrier(image, layer, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                    VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT);
  vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0,
                       nullptr, 0, nullptr, 1, &to_src);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, layer, 1};
  region.imageOffset = {sub.imageRect.offset.x, sub.imageRect.offset.y, 0};
  region.imageExtent = {static_cast<std::uint32_t>(sub.imageRect.extent.width),
                        static_cast<std::uint32_t>(sub.imageRect.extent.height), 1};
  vkCmdCopyImageToBuffer(commands, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
  const VkImageMemoryBarrier back =
      layer_barrier(image, layer, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_ACCESS_TRANSFER_READ_BIT,
                    VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT);
  VkBufferMemoryBarrier to_host{};
  to_host.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER;
  to_host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  to_host.srcQueueFamilyIndex = to_host.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  to_host.buffer = buffer;
  to_host.size = VK_WHOLE_SIZE;
  vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1,
                       &to_host, 1, &back);
}

// Copies the mapped RGBA/BGRA bytes into `image` at x0 (sRGB and UNORM bytes both as stored).
bool copy_pixels(const ReadbackBuffer& buffer, VkFormat format, int width, int height, int x0, RgbImage& image) {
  void* mapped = nullptr;
  if (const VkResult r = vkMapMemory(buffer.device, buffer.memory, 0, VK_WHOLE_SIZE, 0, &mapped); r != VK_SUCCESS) {
    vulkan_failed("vkMapMemory", r);
    return false;
  }
  if (!buffer.coherent) {
    const VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE, nullptr, buffer.memory, 0, VK_WHOLE_SIZE};
    if (const VkResult r = vkInvalidateMappedMemoryRanges(buffer.device, 1, &range); r != VK_SUCCESS) {
      vulkan_failed("vkInvalidateMappedMemoryRanges", r);
      vkUnmapMemory(buffer.device, buffer.memory);
      return false;
    }
  }
  const bool bgra = format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_B8G8R8A8_UNORM;
  const auto* bytes = static_cast<const std::uint8_t*>(mapped);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* p = bytes + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                                       static_cast<std::size_t>(x)) * 4;
      image.set(x0 + x, y, bgra ? Rgb{p[2], p[1], p[0]} : Rgb{p[0], p[1], p[2]});
    }
  }
  vkUnmapMemory(buffer.device, buffer.memory);
  return true;
}

}  // namespace

XrResult write_frame(const Instance& instance, Session& session, const XrCompositionLayerProjection& layer,
                     std::int64_t frame) {
  VulkanContext& vulkan = *session.vulkan;
  // The app has normally waited for its rendering before releasing; this makes sure.
  if (const VkResult r = vkQueueWaitIdle(vulkan.queue); r != VK_SUCCESS) {
    vulkan_failed("vkQueueWaitIdle", r);
    return XR_ERROR_RUNTIME_FAILURE;
  }
  std::array<ReadbackBuffer, 2> buffers;
  int width = 0, height = 0;
  for (std::uint32_t v = 0; v < 2; ++v) {
    const XrSwapchainSubImage& sub = layer.views[v].subImage;
    width += sub.imageRect.extent.width;
    height = std::max(height, sub.imageRect.extent.height);
    const VkDeviceSize size = VkDeviceSize{4} * static_cast<VkDeviceSize>(sub.imageRect.extent.width) *
                              static_cast<VkDeviceSize>(sub.imageRect.extent.height);
    if (!make_buffer(vulkan, size, buffers[v])) return XR_ERROR_RUNTIME_FAILURE;
  }
  const bool copied = vulkan.submit_and_wait([&](VkCommandBuffer commands) {
    for (std::uint32_t v = 0; v < 2; ++v) {
      const XrSwapchainSubImage& sub = layer.views[v].subImage;
      const Swapchain& swapchain = *find_swapchain(sub.swapchain);  // checked by check_layers
      record_copy(commands, swapchain.images[*swapchain.last_released].image, sub, buffers[v].buffer);
    }
  });
  if (!copied) return XR_ERROR_RUNTIME_FAILURE;
  RgbImage image(width, height, colors::kBlack);  // a shorter view is padded black below
  int x0 = 0;
  for (std::uint32_t v = 0; v < 2; ++v) {
    const XrSwapchainSubImage& sub = layer.views[v].subImage;
    const Swapchain& swapchain = *find_swapchain(sub.swapchain);
    if (!copy_pixels(buffers[v], swapchain.format, sub.imageRect.extent.width, sub.imageRect.extent.height, x0,
                     image)) {
      return XR_ERROR_RUNTIME_FAILURE;
    }
    x0 += sub.imageRect.extent.width;
  }
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%06lld.png", static_cast<long long>(frame));
  try {
    write_png(image, instance.frames_dir / name);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "handloco replay runtime: HANDLOCO_REPLAY_FRAMES_DIR: %s\n", error.what());
    return XR_ERROR_RUNTIME_FAILURE;
  }
  return XR_SUCCESS;
}

}  // namespace handloco::replay_runtime
