// test_compute.cpp — the compute example of docs/snippets.md (tests/consumer/example_compute.comp)
// run on the device: an affine resample with tf_ewa and the mapping's own derivatives, compared
// pixel by pixel with the CPU reference of the same filter (core/reference_ewa.h, ewaSample).
// The SPIR-V is built by glslc from the example as a user would (tests/gpu/gpu.cmake):
// TEXFILTER_COMPUTE_EXAMPLE_SPV names it.
#include "core/reference_ewa.h"
#include "core/textures.h"
#include "gpu/resources.h"
#include "gpu_device.h"

#include <glm/gtc/packing.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

constexpr int kSrcSize = 128; // source texture: 128 x 128 with its mip chain
constexpr int kDstSize = 40;  // destination image: 40 x 40 (5 x 5 workgroups of 8 x 8)

// The push constants of example_compute.comp: dst pixel centre p -> uv = origin + p.x axisX + p.y axisY.
struct Map {
  glm::vec2 origin, axisX, axisY;
};

// A texture with detail at every scale a minifying filter can get wrong: 4-texel checks in two
// colours over a slow gradient.
ImageF sourceImage() {
  ImageF image = makeImage(kSrcSize, kSrcSize, glm::vec4(0.0f));
  for (int y = 0; y < kSrcSize; ++y)
    for (int x = 0; x < kSrcSize; ++x) {
      bool odd = ((x / 4) + (y / 4)) % 2 != 0;
      float g = float(x + y) / float(2 * kSrcSize);
      image.at(x, y) = odd ? glm::vec4(0.9f, 0.2f + 0.6f * g, 0.1f, 1.0f) : glm::vec4(0.1f, 0.8f - 0.6f * g, 0.7f, 1.0f);
    }
  return image;
}

// The Vulkan objects of one dispatch of a compute shader with example_compute.comp's interface.
struct ComputeRun {
  VkSampler sampler = VK_NULL_HANDLE;
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkShaderModule module = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
};

void createComputeRun(ComputeRun& run, const Device& d, const std::vector<char>& spirv, const Image& src,
                      const Image& dst) {
  VkSamplerCreateInfo samplerInfo = {VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO}; // tf_ewa uses texelFetch
  samplerInfo.maxLod = VK_LOD_CLAMP_NONE;
  VK_CHECK(vkCreateSampler(d.device, &samplerInfo, nullptr, &run.sampler));

  VkDescriptorSetLayoutBinding bindings[2] = {
      {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
      {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
  VkDescriptorSetLayoutCreateInfo setInfo = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  setInfo.bindingCount = 2;
  setInfo.pBindings = bindings;
  VK_CHECK(vkCreateDescriptorSetLayout(d.device, &setInfo, nullptr, &run.setLayout));
  VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1}, {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1}};
  VkDescriptorPoolCreateInfo poolInfo = {VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.maxSets = 1;
  poolInfo.poolSizeCount = 2;
  poolInfo.pPoolSizes = sizes;
  VK_CHECK(vkCreateDescriptorPool(d.device, &poolInfo, nullptr, &run.pool));
  VkDescriptorSetAllocateInfo alloc = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = run.pool;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &run.setLayout;
  VK_CHECK(vkAllocateDescriptorSets(d.device, &alloc, &run.set));
  VkDescriptorImageInfo srcInfo = {run.sampler, src.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkDescriptorImageInfo dstInfo = {VK_NULL_HANDLE, dst.view, VK_IMAGE_LAYOUT_GENERAL};
  VkWriteDescriptorSet writes[2] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
  writes[0].dstSet = run.set;
  writes[0].dstBinding = 0;
  writes[0].descriptorCount = 1;
  writes[0].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  writes[0].pImageInfo = &srcInfo;
  writes[1] = writes[0];
  writes[1].dstBinding = 1;
  writes[1].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
  writes[1].pImageInfo = &dstInfo;
  vkUpdateDescriptorSets(d.device, 2, writes, 0, nullptr);

  VkPushConstantRange range = {VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(Map)};
  VkPipelineLayoutCreateInfo layoutInfo = {VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &run.setLayout;
  layoutInfo.pushConstantRangeCount = 1;
  layoutInfo.pPushConstantRanges = &range;
  VK_CHECK(vkCreatePipelineLayout(d.device, &layoutInfo, nullptr, &run.layout));
  VkShaderModuleCreateInfo moduleInfo = {VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  moduleInfo.codeSize = spirv.size();
  moduleInfo.pCode = reinterpret_cast<const uint32_t*>(spirv.data());
  VK_CHECK(vkCreateShaderModule(d.device, &moduleInfo, nullptr, &run.module));
  VkComputePipelineCreateInfo pipelineInfo = {VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  pipelineInfo.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  pipelineInfo.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  pipelineInfo.stage.module = run.module;
  pipelineInfo.stage.pName = "main";
  pipelineInfo.layout = run.layout;
  VK_CHECK(vkCreateComputePipelines(d.device, VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &run.pipeline));
}

void destroyComputeRun(ComputeRun& run, const Device& d) {
  vkDestroyPipeline(d.device, run.pipeline, nullptr);
  vkDestroyShaderModule(d.device, run.module, nullptr);
  vkDestroyPipelineLayout(d.device, run.layout, nullptr);
  vkDestroyDescriptorPool(d.device, run.pool, nullptr);
  vkDestroyDescriptorSetLayout(d.device, run.setLayout, nullptr);
  vkDestroySampler(d.device, run.sampler, nullptr);
}

// Dispatches the shader over kDstSize x kDstSize with `map` and reads the rgba16f result back.
ImageF dispatchAndRead(const Device& d, const ComputeRun& run, const Image& dst, const Map& map) {
  Buffer readback;
  createBuffer(readback, d, VkDeviceSize(kDstSize) * kDstSize * 8, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
  VkCommandBuffer cmd = beginOneTimeCommands(d);
  transitionImage(cmd, dst.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, run.pipeline);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, run.layout, 0, 1, &run.set, 0, nullptr);
  vkCmdPushConstants(cmd, run.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(Map), &map);
  vkCmdDispatch(cmd, (kDstSize + 7) / 8, (kDstSize + 7) / 8, 1);
  transitionImage(cmd, dst.image, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  copyImageToBuffer(cmd, dst.image, readback.buffer, 0, {0, 0}, {uint32_t(kDstSize), uint32_t(kDstSize)});
  hostReadBarrier(cmd);
  endOneTimeCommands(d, cmd);
  ImageF out = makeImage(kDstSize, kDstSize, glm::vec4(0.0f));
  const uint64_t* halves = static_cast<const uint64_t*>(readback.mapped);
  for (size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] = glm::unpackHalf4x16(halves[i]);
  destroyBuffer(readback, d);
  return out;
}

// Largest |GPU - CPU| over the image's RGB, the CPU filtering with derivatives scaled by k.
float largestError(const ImageF& gpu, const std::vector<ImageF>& levels, const Map& map, float k) {
  float worst = 0.0f;
  for (int y = 0; y < kDstSize; ++y)
    for (int x = 0; x < kDstSize; ++x) {
      glm::vec2 uv = map.origin + (float(x) + 0.5f) * map.axisX + (float(y) + 0.5f) * map.axisY;
      glm::vec4 cpu = ewaSample(levels, uv, k * map.axisX, k * map.axisY, 16.0f, WrapMode::Clamp);
      glm::vec4 d = glm::abs(gpu.at(x, y) - cpu);
      worst = std::max({worst, d.r, d.g, d.b});
    }
  return worst;
}

// The fixture (gpu_device.h): a test suite of its own, test_gpu.cpp has `Gpu`.
class Compute : public GpuTest {};

} // namespace

// The documented compute example resamples a 128^2 texture to 40^2 through a rotated, sheared, minifying map (about 3.8 and
// 1.6 texels per pixel along the two axes: two mip levels, anisotropic ellipses). Its output must
// be the CPU reference's EWA with the map's axes as derivatives, within the rgba16f store's
// rounding (half a step of 2^-11 at values up to 1: 2.4e-4) plus float reordering; the same
// reference with derivatives off by 1.5x must miss by far more, so the comparison can fail.
TEST_F(Compute, ExampleMatchesCpuEwa) {
  const Device& d = *gpuTestDevice();
  std::ifstream file(TEXFILTER_COMPUTE_EXAMPLE_SPV, std::ios::binary);
  std::vector<char> spirv((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  ASSERT_TRUE(!spirv.empty() && spirv.size() % 4 == 0) << TEXFILTER_COMPUTE_EXAMPLE_SPV << ": no SPIR-V";

  std::vector<ImageF> levels = buildMipChain(sourceImage());
  Image src, dst;
  createImage(src, d, kSrcSize, kSrcSize, uint32_t(levels.size()), vulkanFormat(TexelFormat::Float32),
              VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
  uploadLevels(src, d, levels, TexelFormat::Float32);
  createImage(dst, d, kDstSize, kDstSize, 1, VK_FORMAT_R16G16B16A16_SFLOAT,
              VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
  ComputeRun run;
  createComputeRun(run, d, spirv, src, dst);

  // Axis lengths in texels: 3.8 along x, 1.6 along y, rotated by 0.5 rad, plus a shear.
  const float c = std::cos(0.5f), s = std::sin(0.5f), texel = 1.0f / kSrcSize;
  Map map;
  map.axisX = 3.8f * texel * glm::vec2(c, s);
  map.axisY = 1.6f * texel * glm::vec2(-s, c) + 0.4f * map.axisX;
  map.origin = glm::vec2(0.5f) - 0.5f * float(kDstSize) * (map.axisX + map.axisY);
  ImageF gpu = dispatchAndRead(d, run, dst, map);
  destroyComputeRun(run, d);
  destroyImage(dst, d);
  destroyImage(src, d);

  const float error = largestError(gpu, levels, map, 1.0f);
  const float control = largestError(gpu, levels, map, 1.5f);
  std::printf("[compute] example_compute.comp vs CPU EWA: max |diff| %.2e; with 1.5x derivatives %.2e\n", error,
              control);
  EXPECT_LE(error, 1e-3f) << "the compute example differs from the CPU reference";
  EXPECT_GE(control, 0.02f) << "the comparison cannot tell a wrong footprint apart";
}
