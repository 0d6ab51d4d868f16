// resources.cpp — memory allocation (one allocation per resource: few, large resources here),
// buffers, images, uploads.
#include "gpu/resources.h"

#include <cmath>
#include <cstdio>
#include <cstring>

static constexpr VkMemoryPropertyFlags kHostVisible = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;

/// The first memory type allowed by typeBits with all of flags, or -1.
static int memoryTypeIndex(const Device& device, uint32_t typeBits, VkMemoryPropertyFlags flags) {
  const VkPhysicalDeviceMemoryProperties& props = device.memory;
  for (uint32_t i = 0; i < props.memoryTypeCount; ++i)
    if ((typeBits & (1u << i)) && (props.memoryTypes[i].propertyFlags & flags) == flags) return int(i);
  return -1;
}

static uint32_t findMemoryType(const Device& device, uint32_t typeBits, VkMemoryPropertyFlags flags) {
  int index = memoryTypeIndex(device, typeBits, flags);
  if (index < 0) throw VulkanError("no memory type of this device fits the resource (flags " + std::to_string(flags) + ")");
  return uint32_t(index);
}

std::string formatBytes(VkDeviceSize bytes) {
  char text[64];
  if (bytes >= (VkDeviceSize(1) << 30)) std::snprintf(text, sizeof text, "%.2f GiB", double(bytes) / double(1 << 30));
  else if (bytes >= (VkDeviceSize(1) << 20)) std::snprintf(text, sizeof text, "%.1f MiB", double(bytes) / double(1 << 20));
  else std::snprintf(text, sizeof text, "%llu bytes", (unsigned long long)bytes);
  return text;
}

bool checkDeviceMemory(const Device& device, const std::vector<PlannedAllocation>& plan, std::string& error) {
  const VkDeviceSize maxAllocation = device.maxAllocationSize ? device.maxAllocationSize : ~VkDeviceSize(0);
  std::vector<VkDeviceSize> heapUse(device.memory.memoryHeapCount, 0);
  std::vector<std::string> heapItems(device.memory.memoryHeapCount);
  for (const PlannedAllocation& a : plan) {
    if (a.bytes > maxAllocation) {
      error = "out of device memory: the " + a.what + " needs " + formatBytes(a.bytes) +
              " in one allocation; this device allows at most " + formatBytes(maxAllocation) +
              " per allocation (maxMemoryAllocationSize)";
      return false;
    }
    int type = memoryTypeIndex(device, ~0u, a.hostVisible ? kHostVisible : VkMemoryPropertyFlags(VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT));
    if (type < 0) continue; // createImage / createBuffer say so
    uint32_t heap = device.memory.memoryTypes[type].heapIndex;
    heapUse[heap] += a.bytes;
    heapItems[heap] += (heapItems[heap].empty() ? "" : ", ") + a.what + " " + formatBytes(a.bytes);
  }
  for (uint32_t heap = 0; heap < device.memory.memoryHeapCount; ++heap) {
    if (heapUse[heap] <= device.memory.memoryHeaps[heap].size) continue;
    error = "out of device memory: this needs " + formatBytes(heapUse[heap]) + " of memory heap " + std::to_string(heap) +
            " (" + heapItems[heap] + "); the heap has " + formatBytes(device.memory.memoryHeaps[heap].size);
    return false;
  }
  return true;
}

/// Allocates and binds memory for a resource; an out-of-memory result is said with the size asked.
static VkDeviceMemory allocateMemory(const Device& device, const VkMemoryRequirements& req, VkMemoryPropertyFlags flags) {
  VkMemoryAllocateInfo alloc = {VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = findMemoryType(device, req.memoryTypeBits, flags);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkResult result = vkAllocateMemory(device.device, &alloc, nullptr, &memory);
  if (result != VK_SUCCESS) {
    uint32_t heap = device.memory.memoryTypes[alloc.memoryTypeIndex].heapIndex;
    throw VulkanError("allocating " + formatBytes(req.size) + " of device memory (heap " + std::to_string(heap) + ", " +
                      formatBytes(device.memory.memoryHeaps[heap].size) + ") failed: " + vkResultText(result));
  }
  return memory;
}

static void checkBind(VkResult result, const char* call, VkDeviceSize size) {
  if (result != VK_SUCCESS)
    throw VulkanError(std::string(call) + " of " + formatBytes(size) + " failed: " + vkResultText(result));
}

void createBuffer(Buffer& buffer, const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible) {
  VkBufferCreateInfo info = {VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  VK_CHECK(vkCreateBuffer(device.device, &info, nullptr, &buffer.buffer));

  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(device.device, buffer.buffer, &req);
  buffer.memory = allocateMemory(device, req, hostVisible ? kHostVisible : VkMemoryPropertyFlags(VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT));
  checkBind(vkBindBufferMemory(device.device, buffer.buffer, buffer.memory, 0), "vkBindBufferMemory", req.size);
  if (hostVisible) VK_CHECK(vkMapMemory(device.device, buffer.memory, 0, size, 0, &buffer.mapped));
}

void destroyBuffer(Buffer& buffer, const Device& device) {
  if (buffer.buffer) vkDestroyBuffer(device.device, buffer.buffer, nullptr);
  if (buffer.memory) vkFreeMemory(device.device, buffer.memory, nullptr);
  buffer = Buffer{};
}

void createImage(Image& image, const Device& device, uint32_t width, uint32_t height, uint32_t levels,
                 VkFormat format, VkImageUsageFlags usage) {
  VkImageCreateInfo info = {VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {width, height, 1};
  info.mipLevels = levels;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VK_CHECK(vkCreateImage(device.device, &info, nullptr, &image.image));

  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device.device, image.image, &req);
  image.memory = allocateMemory(device, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  checkBind(vkBindImageMemory(device.device, image.image, image.memory, 0), "vkBindImageMemory", req.size);

  VkImageViewCreateInfo viewInfo = {VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  viewInfo.image = image.image;
  viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
  viewInfo.format = format;
  bool depth = format == VK_FORMAT_D32_SFLOAT || format == VK_FORMAT_D16_UNORM;
  viewInfo.subresourceRange = {VkImageAspectFlags(depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT), 0, levels, 0, 1};
  VK_CHECK(vkCreateImageView(device.device, &viewInfo, nullptr, &image.view));
  image.width = width;
  image.height = height;
  image.levels = levels;
}

void destroyImage(Image& image, const Device& device) {
  if (image.view) vkDestroyImageView(device.device, image.view, nullptr);
  if (image.image) vkDestroyImage(device.device, image.image, nullptr);
  if (image.memory) vkFreeMemory(device.device, image.memory, nullptr);
  image = Image{};
}

VkCommandBuffer allocateCommandBuffer(const Device& device) {
  VkCommandBufferAllocateInfo alloc = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = device.commandPool;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer commands;
  VK_CHECK(vkAllocateCommandBuffers(device.device, &alloc, &commands));
  return commands;
}

VkCommandBuffer beginOneTimeCommands(const Device& device) {
  VkCommandBuffer commands = allocateCommandBuffer(device);
  VkCommandBufferBeginInfo begin = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(commands, &begin));
  return commands;
}

void endOneTimeCommands(const Device& device, VkCommandBuffer commands) {
  VK_CHECK(vkEndCommandBuffer(commands));
  VkSubmitInfo submit = {VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &commands;
  VK_CHECK(vkQueueSubmit(device.queue, 1, &submit, VK_NULL_HANDLE));
  VK_CHECK(vkQueueWaitIdle(device.queue));
  vkFreeCommandBuffers(device.device, device.commandPool, 1, &commands);
}

void transitionImage(VkCommandBuffer commands, VkImage image, VkImageLayout from, VkImageLayout to, uint32_t levels) {
  VkImageMemoryBarrier barrier = {VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
  barrier.oldLayout = from;
  barrier.newLayout = to;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image;
  bool depth = to == VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL || from == VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  barrier.subresourceRange = {VkImageAspectFlags(depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT), 0, levels, 0, 1};
  vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 0, nullptr,
                       0, nullptr, 1, &barrier);
}

void memoryBarrier(VkCommandBuffer commands, VkPipelineStageFlags srcStage, VkAccessFlags srcAccess,
                   VkPipelineStageFlags dstStage, VkAccessFlags dstAccess) {
  VkMemoryBarrier barrier = {VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = srcAccess;
  barrier.dstAccessMask = dstAccess;
  vkCmdPipelineBarrier(commands, srcStage, dstStage, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

void copyImageToBuffer(VkCommandBuffer commands, VkImage image, VkBuffer buffer, VkDeviceSize offset, VkOffset2D origin,
                       VkExtent2D extent) {
  VkBufferImageCopy copy = {};
  copy.bufferOffset = offset;
  copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  copy.imageOffset = {origin.x, origin.y, 0};
  copy.imageExtent = {extent.width, extent.height, 1};
  vkCmdCopyImageToBuffer(commands, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &copy);
}

void hostReadBarrier(VkCommandBuffer commands) {
  memoryBarrier(commands, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_HOST_BIT,
                VK_ACCESS_HOST_READ_BIT);
}

VkFormat vulkanFormat(TexelFormat format) {
  switch (format) {
  case TexelFormat::Srgb8: return VK_FORMAT_R8G8B8A8_SRGB;
  case TexelFormat::Unorm8: return VK_FORMAT_R8G8B8A8_UNORM;
  case TexelFormat::Float32: return VK_FORMAT_R32G32B32A32_SFLOAT;
  }
  return VK_FORMAT_UNDEFINED;
}

/// Encodes linear float texels into the bytes of the upload format.
static std::vector<uint8_t> encodeTexels(const ImageF& image, TexelFormat format) {
  size_t count = image.pixels.size();
  if (format == TexelFormat::Float32) {
    std::vector<uint8_t> bytes(count * sizeof(glm::vec4));
    std::memcpy(bytes.data(), image.pixels.data(), bytes.size());
    return bytes;
  }
  std::vector<uint8_t> bytes(count * 4);
  for (size_t i = 0; i < count; ++i) {
    const glm::vec4& p = image.pixels[i];
    for (int c = 0; c < 3; ++c)
      bytes[i * 4 + c] = quantize8(format == TexelFormat::Srgb8 ? linearToSrgb(p[c]) : p[c]);
    bytes[i * 4 + 3] = quantize8(p.a); // alpha is never sRGB-encoded
  }
  return bytes;
}

void uploadLevels(Image& image, const Device& device, const std::vector<ImageF>& levels, TexelFormat format) {
  std::vector<std::vector<uint8_t>> encoded;
  VkDeviceSize total = 0;
  for (const ImageF& level : levels) {
    encoded.push_back(encodeTexels(level, format));
    total += (encoded.back().size() + 15) & ~VkDeviceSize(15);
  }
  Buffer staging;
  createBuffer(staging, device, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  std::vector<VkBufferImageCopy> copies;
  VkDeviceSize offset = 0;
  for (size_t i = 0; i < levels.size(); ++i) {
    std::memcpy(static_cast<uint8_t*>(staging.mapped) + offset, encoded[i].data(), encoded[i].size());
    VkBufferImageCopy copy = {};
    copy.bufferOffset = offset;
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, uint32_t(i), 0, 1};
    copy.imageExtent = {uint32_t(levels[i].width), uint32_t(levels[i].height), 1};
    copies.push_back(copy);
    offset += (encoded[i].size() + 15) & ~VkDeviceSize(15);
  }
  VkCommandBuffer commands = beginOneTimeCommands(device);
  transitionImage(commands, image.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, image.levels);
  vkCmdCopyBufferToImage(commands, staging.buffer, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         uint32_t(copies.size()), copies.data());
  transitionImage(commands, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                  image.levels);
  endOneTimeCommands(device, commands);
  destroyBuffer(staging, device);
}
