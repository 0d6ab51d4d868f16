// resources.h — buffers, images, barriers and one-shot command submission over plain structs.
#pragma once

#include "gpu/device.h"
#include "core/textures.h"

#include <string>
#include <vector>

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr; // host-visible buffers stay mapped
};

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  uint32_t width = 0, height = 0, levels = 1;
};

/// One allocation planned before any is made (checkDeviceMemory).
struct PlannedAllocation {
  std::string what;         // "colour target 16384x16384"
  VkDeviceSize bytes = 0;
  bool hostVisible = false; // a mapped buffer (readback, upload staging); else device-local
};

/// Checks planned allocations against what the device allows, before anything is allocated: each
/// at most maxMemoryAllocationSize, and together at most the size of every memory heap they fall
/// in. The error says what was asked (sizes of the items and the total) and what the device allows.
bool checkDeviceMemory(const Device& device, const std::vector<PlannedAllocation>& plan, std::string& error);

/// "1.50 GiB", "12.0 MiB", "512 bytes".
std::string formatBytes(VkDeviceSize bytes);

/// Creates a buffer; hostVisible buffers are host-coherent and persistently mapped.
void createBuffer(Buffer& buffer, const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible);
void destroyBuffer(Buffer& buffer, const Device& device);

/// Creates a device-local 2D image with a view over all its levels.
void createImage(Image& image, const Device& device, uint32_t width, uint32_t height, uint32_t levels,
                 VkFormat format, VkImageUsageFlags usage);
void destroyImage(Image& image, const Device& device);

/// A primary command buffer from the device's pool (free it with vkFreeCommandBuffers).
VkCommandBuffer allocateCommandBuffer(const Device& device);

/// Records into a fresh command buffer, submits it and waits.
VkCommandBuffer beginOneTimeCommands(const Device& device);
void endOneTimeCommands(const Device& device, VkCommandBuffer commands);

/// Whole-image layout transition (all levels) with a full barrier: simple and enough here. The
/// depth aspect is used when either layout is DEPTH_ATTACHMENT_OPTIMAL.
void transitionImage(VkCommandBuffer commands, VkImage image, VkImageLayout from, VkImageLayout to, uint32_t levels = 1);

/// A global memory barrier: `srcAccess` of the commands before it at `srcStage` made available and
/// visible to `dstAccess` of the commands after it at `dstStage`.
void memoryBarrier(VkCommandBuffer commands, VkPipelineStageFlags srcStage, VkAccessFlags srcAccess,
                   VkPipelineStageFlags dstStage, VkAccessFlags dstAccess);

/// Copies `extent` texels of a colour image's level 0 from `origin` (the image in
/// TRANSFER_SRC_OPTIMAL) into `buffer` at `offset`, tightly packed.
void copyImageToBuffer(VkCommandBuffer commands, VkImage image, VkBuffer buffer, VkDeviceSize offset, VkOffset2D origin,
                       VkExtent2D extent);

/// Makes copies into host-visible buffers readable by the host once the submit has finished.
void hostReadBarrier(VkCommandBuffer commands);

VkFormat vulkanFormat(TexelFormat format);

/// Uploads every level of a mip chain (encoded to the format) and leaves it SHADER_READ_ONLY.
void uploadLevels(Image& image, const Device& device, const std::vector<ImageF>& levels, TexelFormat format);

