// summed_area.cpp — see summed_area.h. The table is (w + 1) x (h + 1) RGBA32UI: exact integer
// sums of values quantised to satScale (at least 8 bits up to 16843009 texels; core/reference_sat.h).
// The quantisation happens here on the host, so the device's table equals buildSummedArea's on
// any driver; the prefix sums run on the device (shaders/sat_build.comp: rows, then columns).
#include "gpu/summed_area.h"

#include "core/reference_sat.h"
#include "gpu/pipelines.h"

#include <algorithm>
#include <cstring>

namespace {

constexpr uint32_t kLocalSize = 64; // sat_build.comp's local_size_x

struct SatPush {
  int32_t width, height; // the texture's size
  int32_t pass;          // 0: rows, 1: columns
  int32_t unused;
};

// The compute pipeline of sat_build.comp with its layout (binding 0 the quantised texels, binding
// 1 the table as a storage image) and a pool of one set per texture.
struct SatBuilder {
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkDescriptorPool pool = VK_NULL_HANDLE;
};

void createBuilder(const Device& device, VkShaderModule module, uint32_t sets, SatBuilder& b) {
  VkDescriptorSetLayoutBinding bindings[2] = {
      {0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
      {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
  VkDescriptorSetLayoutCreateInfo setInfo = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  setInfo.bindingCount = 2;
  setInfo.pBindings = bindings;
  VK_CHECK(vkCreateDescriptorSetLayout(device.device, &setInfo, nullptr, &b.setLayout));
  VkPushConstantRange range = {VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(SatPush)};
  VkPipelineLayoutCreateInfo layoutInfo = {VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &b.setLayout;
  layoutInfo.pushConstantRangeCount = 1;
  layoutInfo.pPushConstantRanges = &range;
  VK_CHECK(vkCreatePipelineLayout(device.device, &layoutInfo, nullptr, &b.layout));
  VkComputePipelineCreateInfo info = {VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module;
  info.stage.pName = "main";
  info.layout = b.layout;
  VK_CHECK(vkCreateComputePipelines(device.device, VK_NULL_HANDLE, 1, &info, nullptr, &b.pipeline));
  VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, sets}, {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, sets}};
  VkDescriptorPoolCreateInfo poolInfo = {VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.maxSets = sets;
  poolInfo.poolSizeCount = 2;
  poolInfo.pPoolSizes = sizes;
  VK_CHECK(vkCreateDescriptorPool(device.device, &poolInfo, nullptr, &b.pool));
}

void destroyBuilder(const Device& device, SatBuilder& b) {
  vkDestroyDescriptorPool(device.device, b.pool, nullptr);
  vkDestroyPipeline(device.device, b.pipeline, nullptr);
  vkDestroyPipelineLayout(device.device, b.layout, nullptr);
  vkDestroyDescriptorSetLayout(device.device, b.setLayout, nullptr);
  b = SatBuilder{};
}

VkDescriptorSet builderSet(const Device& device, const SatBuilder& b, const Buffer& texels, const Image& table) {
  VkDescriptorSetAllocateInfo alloc = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = b.pool;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &b.setLayout;
  VkDescriptorSet set;
  VK_CHECK(vkAllocateDescriptorSets(device.device, &alloc, &set));
  VkDescriptorBufferInfo bufferInfo = {texels.buffer, 0, VK_WHOLE_SIZE};
  VkDescriptorImageInfo imageInfo = {VK_NULL_HANDLE, table.view, VK_IMAGE_LAYOUT_GENERAL};
  VkWriteDescriptorSet writes[2] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
  writes[0].dstSet = writes[1].dstSet = set;
  writes[0].descriptorCount = writes[1].descriptorCount = 1;
  writes[0].dstBinding = 0;
  writes[0].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  writes[0].pBufferInfo = &bufferInfo;
  writes[1].dstBinding = 1;
  writes[1].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
  writes[1].pImageInfo = &imageInfo;
  vkUpdateDescriptorSets(device.device, 2, writes, 0, nullptr);
  return set;
}

// The two passes over a w x h texture's table: rows (h + 1 invocations), a barrier, columns
// (w + 1); the table ends SHADER_READ_ONLY_OPTIMAL for the fragment shaders.
void recordBuild(VkCommandBuffer cmd, const SatBuilder& b, VkDescriptorSet set, const Image& table, int w, int h) {
  transitionImage(cmd, table.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, b.pipeline);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, b.layout, 0, 1, &set, 0, nullptr);
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1)
      memoryBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                    VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
    SatPush push = {w, h, pass, 0};
    vkCmdPushConstants(cmd, b.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
    uint32_t lines = uint32_t((pass == 0 ? h : w) + 1);
    vkCmdDispatch(cmd, (lines + kLocalSize - 1) / kLocalSize, 1, 1);
  }
  transitionImage(cmd, table.image, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

// The texels of level 0 as the device holds them, quantised for the table.
std::vector<glm::uvec4> quantizedTexels(const TextureData& texture) {
  ImageF uploaded = texture.levels[0];
  for (glm::vec4& p : uploaded.pixels) p = quantizeTexel(p, texture.format);
  return satQuantized(uploaded, satScale(uploaded.width, uploaded.height));
}

} // namespace

bool buildSummedAreas(Renderer& r, const std::vector<TextureData>& textures, std::string& error) {
  VkShaderModule module;
  if (!loadShader(r, "sat_build.comp", module, error)) return false;
  const Device& device = *r.device;
  SatBuilder builder;
  createBuilder(device, module, uint32_t(std::max<size_t>(textures.size(), 1)), builder);
  for (size_t i = 0; i < textures.size(); ++i) {
    GpuTexture& gpu = r.textures[i];
    if (!gpu.satProblem.empty()) continue;
    const int w = textures[i].levels[0].width, h = textures[i].levels[0].height;
    std::vector<glm::uvec4> texels = quantizedTexels(textures[i]);
    Buffer input;
    createBuffer(input, device, texels.size() * sizeof(glm::uvec4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
    std::memcpy(input.mapped, texels.data(), texels.size() * sizeof(glm::uvec4));
    VkImageUsageFlags usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    createImage(gpu.sat, device, uint32_t(w + 1), uint32_t(h + 1), 1, VK_FORMAT_R32G32B32A32_UINT, usage);
    VkCommandBuffer cmd = beginOneTimeCommands(device);
    recordBuild(cmd, builder, builderSet(device, builder, input, gpu.sat), gpu.sat, w, h);
    endOneTimeCommands(device, cmd);
    destroyBuffer(input, device);
    r.satBytes += satTableBytes(w, h);
  }
  destroyBuilder(device, builder);
  return true;
}

void createSatStandIn(Renderer& r) {
  createImage(r.satStandIn, *r.device, 1, 1, 1, VK_FORMAT_R32G32B32A32_UINT,
              VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
  VkCommandBuffer cmd = beginOneTimeCommands(*r.device);
  transitionImage(cmd, r.satStandIn.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
  VkClearColorValue zero = {};
  VkImageSubresourceRange range = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdClearColorImage(cmd, r.satStandIn.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &range);
  transitionImage(cmd, r.satStandIn.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  endOneTimeCommands(*r.device, cmd);
}
