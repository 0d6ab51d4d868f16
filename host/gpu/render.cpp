// render.cpp — pipelines, samplers, the draw with timestamp queries, readback.
#include "gpu/render.h"

#include "core/metrics.h"
#include "shared.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

using tf::PushConstants;

static constexpr VkFormat kColorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
static constexpr VkFormat kStatsFormat = VK_FORMAT_R32G32_SFLOAT;
static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
static constexpr int kMaxFrames = 32;

std::string shaderDirectory() {
  if (const char* dir = std::getenv("TEXFILTER_SHADER_DIR")) return dir;
  std::error_code ec;
  std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    std::filesystem::path installed = exe.parent_path().parent_path() / "share/texfilter/shaders";
    if (std::filesystem::exists(installed / "scene.vert.spv")) return installed.string();
  }
  return TEXFILTER_SPIRV_DIR;
}

static bool loadShader(Renderer& r, const std::string& name, VkShaderModule& module, std::string& error) {
  auto found = r.shaders.find(name);
  if (found != r.shaders.end()) { module = found->second; return true; }
  std::string path = shaderDirectory() + "/" + name + ".spv";
  std::ifstream file(path, std::ios::binary);
  std::vector<char> code((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (!file || code.empty() || code.size() % 4) {
    error = path + ": cannot read SPIR-V (build the project, or set TEXFILTER_SHADER_DIR)";
    return false;
  }
  VkShaderModuleCreateInfo info = {VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = code.size();
  info.pCode = reinterpret_cast<const uint32_t*>(code.data());
  VK_CHECK(vkCreateShaderModule(r.device->device, &info, nullptr, &module));
  r.shaders[name] = module;
  return true;
}

static const char* familyShader(FilterFamily family) {
  switch (family) {
  case FilterFamily::Hardware: return "hardware.frag";
  case FilterFamily::Classic: return "classic.frag";
  case FilterFamily::Aniso: return "aniso.frag";
  case FilterFamily::Supersample: return "supersample.frag";
  }
  return "";
}

/// A pool for `sets` descriptor sets of the harness layout (2 combined image samplers, 1 buffer).
static VkDescriptorPool createDescriptorPool(const Device& device, uint32_t sets) {
  VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2 * sets},
                                   {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, sets}};
  VkDescriptorPoolCreateInfo poolInfo = {VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.maxSets = sets;
  poolInfo.poolSizeCount = 2;
  poolInfo.pPoolSizes = sizes;
  VkDescriptorPool pool;
  VK_CHECK(vkCreateDescriptorPool(device.device, &poolInfo, nullptr, &pool));
  return pool;
}

static VkDescriptorSet allocateDescriptorSet(const Renderer& r, VkDescriptorPool pool) {
  VkDescriptorSetAllocateInfo alloc = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &r.setLayout;
  VkDescriptorSet set;
  VK_CHECK(vkAllocateDescriptorSets(r.device->device, &alloc, &set));
  return set;
}

static void createLayouts(Renderer& r) {
  VkDescriptorSetLayoutBinding bindings[3] = {};
  bindings[0] = {uint32_t(tf::kBindingTexture), VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  bindings[1] = {uint32_t(tf::kBindingRipmap), VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  bindings[2] = {uint32_t(tf::kBindingVertices), VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1,
                 VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo setInfo = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  setInfo.bindingCount = 3;
  setInfo.pBindings = bindings;
  VK_CHECK(vkCreateDescriptorSetLayout(r.device->device, &setInfo, nullptr, &r.setLayout));

  VkPushConstantRange range = {VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(PushConstants)};
  VkPipelineLayoutCreateInfo layoutInfo = {VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &r.setLayout;
  layoutInfo.pushConstantRangeCount = 1;
  layoutInfo.pPushConstantRanges = &range;
  VK_CHECK(vkCreatePipelineLayout(r.device->device, &layoutInfo, nullptr, &r.pipelineLayout));

  r.descriptorPool = createDescriptorPool(*r.device, uint32_t(allFilters().size()));
}

/// The specialization constants of harness.glsl (constant_id 0..4).
struct PipelineKey {
  int shaderId, emulation, wrapMode, derivMode, ripmapSrgbBytes;
};

static VkPipeline createPipeline(Renderer& r, VkShaderModule vert, VkShaderModule frag, const PipelineKey& key) {
  VkSpecializationMapEntry entries[5] = {{0, 0, 4}, {1, 4, 4}, {2, 8, 4}, {3, 12, 4}, {4, 16, 4}};
  static_assert(sizeof(PipelineKey) == 20);
  VkSpecializationInfo spec = {5, entries, sizeof(key), &key};
  VkPipelineShaderStageCreateInfo stages[2] = {};
  stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, vert, "main", nullptr};
  stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, frag, "main", &spec};

  VkPipelineVertexInputStateCreateInfo vertexInput = {VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  VkPipelineInputAssemblyStateCreateInfo assembly = {VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo viewport = {VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo raster = {VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_NONE;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample = {VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo depth = {VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = VK_TRUE;
  depth.depthWriteEnable = VK_TRUE;
  depth.depthCompareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
  VkPipelineColorBlendAttachmentState blends[2] = {};
  for (VkPipelineColorBlendAttachmentState& blend : blends) blend.colorWriteMask = 0xf;
  VkPipelineColorBlendStateCreateInfo blend = {VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = 2;
  blend.pAttachments = blends;
  VkDynamicState dynamicStates[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic = {VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = 2;
  dynamic.pDynamicStates = dynamicStates;

  VkFormat colorFormats[2] = {kColorFormat, kStatsFormat};
  VkPipelineRenderingCreateInfo rendering = {VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = 2;
  rendering.pColorAttachmentFormats = colorFormats;
  rendering.depthAttachmentFormat = kDepthFormat;

  VkGraphicsPipelineCreateInfo info = {VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.pNext = &rendering;
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &vertexInput;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = r.pipelineLayout;
  VkPipeline pipeline;
  VK_CHECK(vkCreateGraphicsPipelines(r.device->device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  return pipeline;
}

static bool filterPipeline(Renderer& r, const FilterInfo& filter, const RenderSettings& s, VkPipeline& pipeline,
                           std::string& error) {
  // Keyed by what the pipeline is made of (family shader + specialization constants), so filters
  // that differ only in their sampler (the eight hw-*) share one pipeline.
  PipelineKey constants = {filter.shaderId, s.emulation, r.wrapMode, s.derivMode, int(r.ripmapSrgbBytes)};
  std::string key = std::string(familyShader(filter.family)) + "#" + std::to_string(filter.shaderId) + "#" +
                    std::to_string(s.emulation) + "#" + std::to_string(s.derivMode);
  auto found = r.pipelines.find(key);
  if (found != r.pipelines.end()) { pipeline = found->second; return true; }
  VkShaderModule vert, frag;
  if (!loadShader(r, "scene.vert", vert, error) || !loadShader(r, familyShader(filter.family), frag, error)) return false;
  pipeline = createPipeline(r, vert, frag, constants);
  r.pipelines[key] = pipeline;
  return true;
}

static VkSampler createSampler(const Device& device, const SamplerConfig& config, int wrapMode, float lodBias, bool nearestOnly) {
  VkSamplerCreateInfo info = {VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = nearestOnly ? VK_FILTER_NEAREST : config.filter;
  info.minFilter = info.magFilter;
  info.mipmapMode = config.mipmapMode;
  info.addressModeU = info.addressModeV = info.addressModeW = addressMode(wrapMode);
  info.mipLodBias = lodBias;
  info.anisotropyEnable = config.anisotropy > 0.0f ? VK_TRUE : VK_FALSE;
  info.maxAnisotropy = std::min(config.anisotropy > 0.0f ? config.anisotropy : 1.0f, device.properties.limits.maxSamplerAnisotropy);
  info.minLod = 0.0f;
  info.maxLod = config.levelZeroOnly ? 0.0f : VK_LOD_CLAMP_NONE;
  info.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
  VkSampler sampler;
  VK_CHECK(vkCreateSampler(device.device, &info, nullptr, &sampler));
  return sampler;
}

static VkSampler filterSampler(Renderer& r, const FilterInfo& filter, float lodBias) {
  // Only hw-* filters take the bias through the sampler; manual filters add it to their own D.
  float samplerBias = filter.family == FilterFamily::Hardware ? lodBias : 0.0f;
  // Keyed by the sampler's state, so filters with the same config share one.
  const SamplerConfig& c = filter.sampler;
  std::string key = std::to_string(int(c.filter)) + "#" + std::to_string(int(c.mipmapMode)) + "#" +
                    std::to_string(int(c.levelZeroOnly)) + "#" + std::to_string(c.anisotropy) + "#" +
                    std::to_string(samplerBias);
  auto found = r.samplers.find(key);
  if (found != r.samplers.end()) return found->second;
  VkSampler sampler = createSampler(*r.device, filter.sampler, r.wrapMode, samplerBias, false);
  r.samplers[key] = sampler;
  return sampler;
}

static void writeDescriptors(const Renderer& r, VkDescriptorSet set, VkSampler sampler) {
  VkDescriptorImageInfo textureInfo = {sampler, r.texture.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkDescriptorImageInfo ripmapInfo = {r.ripmapSampler, r.ripmap.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkDescriptorBufferInfo bufferInfo = {r.vertices.buffer, 0, VK_WHOLE_SIZE};
  VkWriteDescriptorSet writes[3] = {};
  for (VkWriteDescriptorSet& write : writes) {
    write.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    write.dstSet = set;
    write.descriptorCount = 1;
  }
  writes[0].dstBinding = tf::kBindingTexture;
  writes[0].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  writes[0].pImageInfo = &textureInfo;
  writes[1].dstBinding = tf::kBindingRipmap;
  writes[1].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  writes[1].pImageInfo = &ripmapInfo;
  writes[2].dstBinding = tf::kBindingVertices;
  writes[2].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  writes[2].pBufferInfo = &bufferInfo;
  vkUpdateDescriptorSets(r.device->device, 3, writes, 0, nullptr);
}

/// This filter's descriptor set, (re)written when the sampler it needs is not the one it holds.
static VkDescriptorSet filterDescriptorSet(Renderer& r, const FilterInfo& filter, float lodBias) {
  Renderer::FilterSet& entry = r.filterSets[filter.name];
  if (!entry.set) entry.set = allocateDescriptorSet(r, r.descriptorPool);
  VkSampler sampler = filterSampler(r, filter, lodBias);
  if (entry.sampler != sampler) {
    writeDescriptors(r, entry.set, sampler);
    entry.sampler = sampler;
  }
  return entry.set;
}

static void uploadScene(Renderer& r, const Scene& scene, const TextureData& texture, const Ripmap& ripmap) {
  const Device& device = *r.device;
  const ImageF& base = texture.levels[0];
  VkFormat format = vulkanFormat(texture.format);
  VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  createImage(r.texture, device, base.width, base.height, uint32_t(texture.levels.size()), format, usage);
  uploadLevels(r.texture, device, texture.levels, texture.format);
  // An sRGB texture's atlas holds the same sRGB bytes in a UNORM format, decoded by the shader
  // (TF_RIPMAP_SRGB_BYTES): on lavapipe the driver's sRGB texelFetch costs more than the decode.
  r.ripmapSrgbBytes = texture.format == TexelFormat::Srgb8;
  VkFormat atlasFormat = r.ripmapSrgbBytes ? vulkanFormat(TexelFormat::Unorm8) : format;
  createImage(r.ripmap, device, ripmap.atlas.width, ripmap.atlas.height, 1, atlasFormat, usage);
  uploadLevels(r.ripmap, device, {ripmap.atlas}, texture.format);
  r.level0Bytes = base.pixels.size() * texelBytes(texture.format);
  r.textureBytes = mipChainTexels(texture.levels) * texelBytes(texture.format);
  r.ripmapBytes = ripmap.atlas.pixels.size() * texelBytes(texture.format);

  std::vector<Vertex> triangles;
  for (const MeshDesc& mesh : scene.meshes) appendMeshTriangles(triangles, mesh);
  r.vertexCount = uint32_t(triangles.size());
  VkDeviceSize bytes = std::max<VkDeviceSize>(triangles.size() * sizeof(Vertex), 16);
  createBuffer(r.vertices, device, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  std::memcpy(r.vertices.mapped, triangles.data(), triangles.size() * sizeof(Vertex));
}

static void createTargets(Renderer& r) {
  const Device& device = *r.device;
  VkImageUsageFlags colorUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  createImage(r.color, device, r.width, r.height, 1, kColorFormat, colorUsage);
  createImage(r.stats, device, r.width, r.height, 1, kStatsFormat, colorUsage);
  createImage(r.depth, device, r.width, r.height, 1, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);

  VkDeviceSize pixels = VkDeviceSize(r.width) * r.height;
  createBuffer(r.readback, device, pixels * (16 + 8), VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);

  if (device.timestamps) {
    VkQueryPoolCreateInfo queryInfo = {VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    queryInfo.queryType = VK_QUERY_TYPE_TIMESTAMP;
    queryInfo.queryCount = 2 * kMaxFrames;
    VK_CHECK(vkCreateQueryPool(device.device, &queryInfo, nullptr, &r.queryPool));
  }
}

/// Everything createRenderer allocates, for checkDeviceMemory before any of it is.
static std::vector<PlannedAllocation> plannedAllocations(const TextureData& texture, const Ripmap& layout, int width,
                                                         int height) {
  const VkDeviceSize pixels = VkDeviceSize(width) * VkDeviceSize(height);
  const VkDeviceSize textureBytes = mipChainTexels(texture.levels) * texelBytes(texture.format);
  const VkDeviceSize ripmapBytes = VkDeviceSize(layout.atlas.width) * VkDeviceSize(layout.atlas.height) * texelBytes(texture.format);
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  return {{"texture with its mip chain", textureBytes, false},
          {"ripmap atlas", ripmapBytes, false},
          {"upload staging buffer", std::max(textureBytes, ripmapBytes), true},
          {"colour target " + size, pixels * 16, false},
          {"stats target " + size, pixels * 8, false},
          {"depth target " + size, pixels * 4, false},
          {"readback buffer " + size, pixels * 24, true}};
}

bool createRenderer(Renderer& r, Device& device, const Scene& scene, int width, int height, std::string& error,
                    bool withRipmap) {
  // The camera at this size's aspect ratio (the scene file was checked at its own).
  const char* key = "";
  std::string problem = cameraProblem(scene.camera, float(width) / float(height), key);
  if (!problem.empty()) {
    error = scene.path + ": [camera] " + key + " at " + std::to_string(width) + "x" + std::to_string(height) + ": " + problem;
    return false;
  }
  TextureData texture;
  if (!buildSceneTexture(texture, scene.texture, error)) return false;
  // Check the sizes before building anything large (the ripmap atlas is about 2w x 2h).
  int maxDim = int(device.properties.limits.maxImageDimension2D);
  const ImageF& base = texture.levels[0];
  Ripmap layout = withRipmap ? ripmapLayout(base.width, base.height) : Ripmap{};
  int needW = std::max({base.width, layout.atlas.width, width}), needH = std::max({base.height, layout.atlas.height, height});
  if (needW > maxDim || needH > maxDim) {
    error = scene.path + ": the texture (" + std::to_string(base.width) + "x" + std::to_string(base.height) +
            (withRipmap ? ", ripmap atlas " + std::to_string(layout.atlas.width) + "x" + std::to_string(layout.atlas.height) : "") +
            ") or the image (" + std::to_string(width) + "x" + std::to_string(height) +
            ") is larger than this device's maxImageDimension2D " + std::to_string(maxDim);
    return false;
  }
  if (!checkDeviceMemory(device, plannedAllocations(texture, layout, width, height), error)) return false;
  // Without the ripmap a 1x1 stand-in keeps the descriptor set valid.
  Ripmap ripmap = withRipmap ? buildRipmap(base) : Ripmap{makeImage(1, 1, glm::vec4(0.0f))};
  r.device = &device;
  r.hasRipmap = withRipmap;
  r.width = width;
  r.height = height;
  r.wrapMode = int(scene.texture.wrap);
  r.viewProj = cameraViewProj(scene.camera, float(width) / float(height));
  createLayouts(r);
  uploadScene(r, scene, texture, ripmap);
  createTargets(r);
  r.ripmapSampler = createSampler(device, SamplerConfig{}, r.wrapMode, 0.0f, true);
  return true;
}

void destroyRenderer(Renderer& r) {
  if (!r.device) return;
  VkDevice device = r.device->device;
  vkDeviceWaitIdle(device);
  for (auto& [name, pipeline] : r.pipelines) vkDestroyPipeline(device, pipeline, nullptr);
  for (auto& [name, module] : r.shaders) vkDestroyShaderModule(device, module, nullptr);
  for (auto& [name, sampler] : r.samplers) vkDestroySampler(device, sampler, nullptr);
  vkDestroySampler(device, r.ripmapSampler, nullptr);
  if (r.queryPool) vkDestroyQueryPool(device, r.queryPool, nullptr);
  vkDestroyDescriptorPool(device, r.descriptorPool, nullptr);
  vkDestroyPipelineLayout(device, r.pipelineLayout, nullptr);
  vkDestroyDescriptorSetLayout(device, r.setLayout, nullptr);
  destroyImage(r.texture, *r.device);
  destroyImage(r.ripmap, *r.device);
  destroyImage(r.color, *r.device);
  destroyImage(r.stats, *r.device);
  destroyImage(r.depth, *r.device);
  destroyBuffer(r.vertices, *r.device);
  destroyBuffer(r.readback, *r.device);
  r = Renderer{};
}

static PushConstants pushConstants(const Renderer& r, const FilterInfo& filter, const RenderSettings& s) {
  PushConstants pc = {};
  pc.viewProj = r.viewProj;
  pc.viewport = glm::vec2(float(r.width), float(r.height));
  pc.lodBias = s.lodBias;
  pc.maxAniso = s.maxAniso;
  pc.ripmapBase = glm::ivec2(r.texture.width, r.texture.height); // level (0, 0) = the texture
  pc.spp = s.spp;
  pc.pixelFilter = s.pixelFilter;
  pc.affineUv = s.affineUv ? 1 : 0;
  pc.costFilter = s.costOf >= 0 ? s.costOf : filter.costOf;
  return pc;
}

/// One draw of the scene into `area` of the targets (dynamic rendering), clearing the area first
/// or loading what is there.
static void recordDraw(const Renderer& r, VkCommandBuffer cmd, VkPipeline pipeline, VkDescriptorSet set,
                       const PushConstants& pc, VkRect2D area, bool clear) {
  VkAttachmentLoadOp load = clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
  VkRenderingAttachmentInfo colors[2] = {};
  VkImageView views[2] = {r.color.view, r.stats.view};
  for (int i = 0; i < 2; ++i) {
    colors[i].sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
    colors[i].imageView = views[i];
    colors[i].imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    colors[i].loadOp = load;
    colors[i].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  }
  colors[0].clearValue.color = {{0.0f, 0.0f, 0.0f, 1.0f}};      // background: black
  colors[1].clearValue.color = {{-1.0f, -1000.0f, 0.0f, 0.0f}}; // not covered: no texels, no LOD
  VkRenderingAttachmentInfo depth = {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = r.depth.view;
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = load;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  depth.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo info = {VK_STRUCTURE_TYPE_RENDERING_INFO};
  info.renderArea = area;
  info.layerCount = 1;
  info.colorAttachmentCount = 2;
  info.pColorAttachments = colors;
  info.pDepthAttachment = &depth;

  vkCmdBeginRendering(cmd, &info);
  VkViewport viewport = {0.0f, 0.0f, float(r.width), float(r.height), 0.0f, 1.0f};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &area);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.pipelineLayout, 0, 1, &set, 0, nullptr);
  vkCmdPushConstants(cmd, r.pipelineLayout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(pc), &pc);
  vkCmdDraw(cmd, r.vertexCount, 1, 0, 0);
  vkCmdEndRendering(cmd);
}

/// One timed full-target frame (timestamps around the draw when the device has them).
static void recordFrame(const Renderer& r, VkCommandBuffer cmd, VkPipeline pipeline, VkDescriptorSet set,
                        const PushConstants& pc, int frame) {
  VkRect2D all = {{0, 0}, {uint32_t(r.width), uint32_t(r.height)}};
  if (r.queryPool) vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, r.queryPool, 2 * frame);
  recordDraw(r, cmd, pipeline, set, pc, all, true);
  if (r.queryPool) vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, r.queryPool, 2 * frame + 1);
}

void recordTargetsForDrawing(const Renderer& r, VkCommandBuffer cmd) {
  transitionImage(cmd, r.color.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  transitionImage(cmd, r.stats.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  transitionImage(cmd, r.depth.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
}

static void recordReadback(const Renderer& r, VkCommandBuffer cmd) {
  transitionImage(cmd, r.color.image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  transitionImage(cmd, r.stats.image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  VkBufferImageCopy copy = {};
  copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  copy.imageExtent = {uint32_t(r.width), uint32_t(r.height), 1};
  vkCmdCopyImageToBuffer(cmd, r.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.readback.buffer, 1, &copy);
  copy.bufferOffset = VkDeviceSize(r.width) * r.height * 16;
  vkCmdCopyImageToBuffer(cmd, r.stats.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.readback.buffer, 1, &copy);
  VkMemoryBarrier barrier = {VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

static void copyReadback(const Renderer& r, RenderOutput& output) {
  size_t pixels = size_t(r.width) * r.height;
  output.color.width = output.stats.width = r.width;
  output.color.height = output.stats.height = r.height;
  output.color.pixels.resize(pixels);
  output.stats.pixels.resize(pixels);
  std::memcpy(output.color.pixels.data(), r.readback.mapped, pixels * 16);
  const float* stats = reinterpret_cast<const float*>(static_cast<const uint8_t*>(r.readback.mapped) + pixels * 16);
  for (size_t i = 0; i < pixels; ++i) output.stats.pixels[i] = glm::vec4(stats[2 * i], stats[2 * i + 1], 0.0f, 1.0f);
}

static double medianDrawMs(const Renderer& r, int frames) {
  std::vector<uint64_t> stamps(2 * frames);
  VK_CHECK(vkGetQueryPoolResults(r.device->device, r.queryPool, 0, 2 * frames, stamps.size() * 8, stamps.data(), 8,
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  std::vector<double> ms;
  for (int i = 0; i < frames; ++i)
    ms.push_back(double(stamps[2 * i + 1] - stamps[2 * i]) * r.device->properties.limits.timestampPeriod * 1e-6);
  return median(ms);
}

/// What the device or the renderer cannot do for this filter and these settings, as an error.
static bool checkFilterSupported(const Renderer& r, const FilterInfo& filter, const RenderSettings& settings,
                                 std::string& error) {
  // NaN would pass the range checks of the callers' options and reach the shaders.
  if (!std::isfinite(settings.lodBias) || !std::isfinite(settings.maxAniso) || !(settings.maxAniso >= 1.0f)) {
    error = "lod bias " + std::to_string(settings.lodBias) + " / max aniso " + std::to_string(settings.maxAniso) +
            ": must be finite, and max aniso >= 1";
    return false;
  }
  if (filter.manual && settings.derivMode == tf::kDerivsCoarse && !r.device->quadDerivatives) {
    error = "--derivs coarse needs subgroup quad operations in fragment shaders, which this device lacks";
    return false;
  }
  if (settings.time && !r.queryPool) {
    error = "this device's queue has no timestamp support (--time)";
    return false;
  }
  float maxBias = r.device->properties.limits.maxSamplerLodBias;
  if (filter.family == FilterFamily::Hardware && std::fabs(settings.lodBias) > maxBias) {
    error = "--lod-bias " + std::to_string(settings.lodBias) + ": this device's samplers allow at most +-" +
            std::to_string(maxBias) + " (maxSamplerLodBias)";
    return false;
  }
  if (filter.family == FilterFamily::Aniso && !r.device->subgroupArithmetic) {
    error = std::string(filter.name) + " needs subgroup arithmetic in fragment shaders, which this device lacks";
    return false;
  }
  if (filter.family == FilterFamily::Aniso && !r.hasRipmap) {
    error = std::string(filter.name) + ": the renderer was created without the ripmap";
    return false;
  }
  return true;
}

bool renderFilter(Renderer& r, const FilterInfo& filter, const RenderSettings& settings, RenderOutput& output,
                  std::string& error) {
  if (!checkFilterSupported(r, filter, settings, error)) return false;
  VkPipeline pipeline;
  if (!filterPipeline(r, filter, settings, pipeline, error)) return false;
  VkDescriptorSet set = filterDescriptorSet(r, filter, settings.lodBias);

  int frames = std::clamp(settings.frames, 1, kMaxFrames);
  PushConstants pc = pushConstants(r, filter, settings);
  VkCommandBuffer cmd = beginOneTimeCommands(*r.device);
  if (r.queryPool) vkCmdResetQueryPool(cmd, r.queryPool, 0, 2 * kMaxFrames);
  recordTargetsForDrawing(r, cmd);
  for (int frame = 0; frame < frames; ++frame) {
    if (frame > 0) { // each frame redraws from scratch; order the passes
      VkMemoryBarrier barrier = {VK_STRUCTURE_TYPE_MEMORY_BARRIER};
      barrier.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
      barrier.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                              VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
      vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_GRAPHICS_BIT, VK_PIPELINE_STAGE_ALL_GRAPHICS_BIT, 0, 1, &barrier, 0,
                           nullptr, 0, nullptr);
    }
    recordFrame(r, cmd, pipeline, set, pc, frame);
  }
  recordReadback(r, cmd);
  endOneTimeCommands(*r.device, cmd);

  copyReadback(r, output);
  output.gpuMs = (settings.time && r.queryPool) ? medianDrawMs(r, frames) : -1.0;
  return true;
}

// ---------------------------------------------------------------------------------------------
// The viewer's path: draws recorded into the caller's command buffer.


bool recordFilterDraw(Renderer& r, VkCommandBuffer cmd, const FilterInfo& filter, const RenderSettings& settings,
                      VkRect2D area, bool clear, std::string& error) {
  if (!checkFilterSupported(r, filter, settings, error)) return false;
  VkPipeline pipeline;
  if (!filterPipeline(r, filter, settings, pipeline, error)) return false;
  VkDescriptorSet set = filterDescriptorSet(r, filter, settings.lodBias);

  recordDraw(r, cmd, pipeline, set, pushConstants(r, filter, settings), area, clear);
  return true;
}

void replaceShader(Renderer& r, const std::string& name, const std::vector<uint32_t>& spirv) {
  VkDevice device = r.device->device;
  VK_CHECK(vkDeviceWaitIdle(device));
  for (auto it = r.pipelines.begin(); it != r.pipelines.end();) {
    bool uses = name == "scene.vert" || it->first.rfind(name + "#", 0) == 0; // key: shader#constants
    if (uses) {
      vkDestroyPipeline(device, it->second, nullptr);
      it = r.pipelines.erase(it);
    } else {
      ++it;
    }
  }
  auto old = r.shaders.find(name);
  if (old != r.shaders.end()) {
    vkDestroyShaderModule(device, old->second, nullptr);
    r.shaders.erase(old);
  }
  VkShaderModuleCreateInfo info = {VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = spirv.size() * sizeof(uint32_t);
  info.pCode = spirv.data();
  VkShaderModule module;
  VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &module));
  r.shaders[name] = module;
}
