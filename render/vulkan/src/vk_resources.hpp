#pragma once
// Buffers and images with their own memory (one allocation each: the renderer holds a
// handful of large resources, so a sub-allocator would buy nothing). Internal.

#include <vulkan/vulkan.h>

#include <cstddef>

#include "vk_context.hpp"

namespace handloco::vulkan::detail {

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // host-visible buffers stay mapped
};

// host_visible: HOST_VISIBLE | HOST_COHERENT and mapped; otherwise DEVICE_LOCAL.
Buffer create_buffer(const VkContext& context, VkDeviceSize size, VkBufferUsageFlags usage, bool host_visible);
// Mapped, and device-local where the device has memory that is both (lavapipe,
// integrated GPUs, resizable BAR): filled by a memcpy on any thread, no queue
// submission, so a cloud can be uploaded off the frame thread (prepare_cloud).
Buffer create_mapped_buffer(const VkContext& context, VkDeviceSize size, VkBufferUsageFlags usage);
void destroy(const VkContext& context, Buffer& buffer);
// Copies `bytes` into a device-local buffer through a staging buffer.
void upload(const VkContext& context, const Buffer& target, const void* data, std::size_t bytes);

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;  // 2D array over all layers
};

// A 2D array image, moved to VK_IMAGE_LAYOUT_GENERAL (where the renderer keeps every image:
// each is used as storage image, attachment and copy source within one frame).
Image create_image(const VkContext& context, VkFormat format, std::uint32_t width, std::uint32_t height,
                   std::uint32_t layers, VkImageUsageFlags usage, VkImageAspectFlags aspect);
void destroy(const VkContext& context, Image& image);

// A barrier taking `layers` layers of `image` (its `aspect`) from layout `from` to `to`,
// with no queue family transfer.
VkImageMemoryBarrier layout_barrier(VkImage image, VkImageAspectFlags aspect, std::uint32_t layers, VkImageLayout from,
                                    VkImageLayout to, VkAccessFlags src, VkAccessFlags dst);

}  // namespace handloco::vulkan::detail
