// Buffers and images (vk_resources.hpp).

#include "vk_resources.hpp"

#include <cstring>

namespace handloco::vulkan::detail {

namespace {

// Memory of a type with `flags` for what `needs` describes; vk_check's error names `what`.
VkDeviceMemory allocate(const VkContext& context, const VkMemoryRequirements& needs, VkMemoryPropertyFlags flags,
                        const char* what) {
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = needs.size;
  alloc.memoryTypeIndex = context.memory_type(needs.memoryTypeBits, flags);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  vk_check(vkAllocateMemory(context.device, &alloc, nullptr, &memory), what);
  return memory;
}

}  // namespace

namespace {
// A buffer in memory with `flags`, mapped when they include HOST_VISIBLE.
Buffer create_buffer_in(const VkContext& context, VkDeviceSize size, VkBufferUsageFlags usage,
                        VkMemoryPropertyFlags flags) {
  Buffer out;
  out.size = size;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  vk_check(vkCreateBuffer(context.device, &info, nullptr, &out.buffer), "vkCreateBuffer");
  VkMemoryRequirements needs;
  vkGetBufferMemoryRequirements(context.device, out.buffer, &needs);
  try {
    out.memory = allocate(context, needs, flags, "vkAllocateMemory (buffer)");
    vk_check(vkBindBufferMemory(context.device, out.buffer, out.memory, 0), "vkBindBufferMemory");
    if (flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
      vk_check(vkMapMemory(context.device, out.memory, 0, VK_WHOLE_SIZE, 0, &out.mapped), "vkMapMemory");
    }
  } catch (...) {
    destroy(context, out);
    throw;
  }
  return out;
}
constexpr VkMemoryPropertyFlags kMappable = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
}  // namespace

Buffer create_buffer(const VkContext& context, VkDeviceSize size, VkBufferUsageFlags usage, bool host_visible) {
  const VkMemoryPropertyFlags device_local = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  return create_buffer_in(context, size, usage, host_visible ? kMappable : device_local);
}

Buffer create_mapped_buffer(const VkContext& context, VkDeviceSize size, VkBufferUsageFlags usage) {
  try {
    return create_buffer_in(context, size, usage, kMappable | VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  } catch (const VulkanError&) {
    return create_buffer_in(context, size, usage, kMappable);  // a discrete GPU without it: the GPU reads over the bus
  }
}

void destroy(const VkContext& context, Buffer& buffer) {
  if (buffer.buffer != VK_NULL_HANDLE) vkDestroyBuffer(context.device, buffer.buffer, nullptr);
  if (buffer.memory != VK_NULL_HANDLE) vkFreeMemory(context.device, buffer.memory, nullptr);  // unmaps too
  buffer = Buffer{};
}

void upload(const VkContext& context, const Buffer& target, const void* data, std::size_t bytes) {
  if (bytes == 0) return;
  Buffer staging = create_buffer(context, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  std::memcpy(staging.mapped, data, bytes);
  try {
    context.run_once([&](VkCommandBuffer cmd) {
      const VkBufferCopy region{0, 0, bytes};
      vkCmdCopyBuffer(cmd, staging.buffer, target.buffer, 1, &region);
    });
  } catch (...) {
    destroy(context, staging);
    throw;
  }
  destroy(context, staging);
}

Image create_image(const VkContext& context, VkFormat format, std::uint32_t width, std::uint32_t height,
                   std::uint32_t layers, VkImageUsageFlags usage, VkImageAspectFlags aspect) {
  Image out;
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {width, height, 1};
  info.mipLevels = 1;
  info.arrayLayers = layers;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  vk_check(vkCreateImage(context.device, &info, nullptr, &out.image), "vkCreateImage");
  try {
    VkMemoryRequirements needs;
    vkGetImageMemoryRequirements(context.device, out.image, &needs);
    out.memory = allocate(context, needs, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, "vkAllocateMemory (image)");
    vk_check(vkBindImageMemory(context.device, out.image, out.memory, 0), "vkBindImageMemory");

    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = out.image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
    view.format = format;
    view.subresourceRange = {aspect, 0, 1, 0, layers};
    vk_check(vkCreateImageView(context.device, &view, nullptr, &out.view), "vkCreateImageView");

    context.run_once([&](VkCommandBuffer cmd) {
      const VkImageMemoryBarrier barrier =
          layout_barrier(out.image, aspect, layers, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, 0,
                         VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT);
      vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 0, nullptr, 0,
                           nullptr, 1, &barrier);
    });
  } catch (...) {
    destroy(context, out);
    throw;
  }
  return out;
}

VkImageMemoryBarrier layout_barrier(VkImage image, VkImageAspectFlags aspect, std::uint32_t layers, VkImageLayout from,
                                    VkImageLayout to, VkAccessFlags src, VkAccessFlags dst) {
  VkImageMemoryBarrier barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  barrier.srcAccessMask = src;
  barrier.dstAccessMask = dst;
  barrier.oldLayout = from;
  barrier.newLayout = to;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image;
  barrier.subresourceRange = {aspect, 0, 1, 0, layers};
  return barrier;
}

void destroy(const VkContext& context, Image& image) {
  if (image.view != VK_NULL_HANDLE) vkDestroyImageView(context.device, image.view, nullptr);
  if (image.image != VK_NULL_HANDLE) vkDestroyImage(context.device, image.image, nullptr);
  if (image.memory != VK_NULL_HANDLE) vkFreeMemory(context.device, image.memory, nullptr);
  image = Image{};
}

}  // namespace handloco::vulkan::detail
