// pipelines.cpp — shader modules (SPIR-V loaded by name), the pipeline layout, and one graphics
// pipeline per family shader and specialization constants; hot reload swaps modules here.
#include "gpu/pipelines.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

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

static VkShaderModule createShaderModule(const Device& device, const uint32_t* code, size_t bytes) {
  VkShaderModuleCreateInfo info = {VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = bytes;
  info.pCode = code;
  VkShaderModule module;
  VK_CHECK(vkCreateShaderModule(device.device, &info, nullptr, &module));
  return module;
}

bool loadShader(Renderer& r, const std::string& name, VkShaderModule& module, std::string& error) {
  auto found = r.shaders.find(name);
  if (found != r.shaders.end()) { module = found->second; return true; }
  std::string path = shaderDirectory() + "/" + name + ".spv";
  std::ifstream file(path, std::ios::binary);
  std::vector<char> code((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (!file || code.empty() || code.size() % 4) {
    error = path + ": cannot read SPIR-V (build the project, or set TEXFILTER_SHADER_DIR)";
    return false;
  }
  module = createShaderModule(*r.device, reinterpret_cast<const uint32_t*>(code.data()), code.size());
  r.shaders[name] = module;
  return true;
}

static const char* familyShader(FilterFamily family) {
  switch (family) {
  case FilterFamily::Hardware: return "hardware.frag";
  case FilterFamily::Classic: return "classic.frag";
  case FilterFamily::Aniso: return "aniso.frag";
  case FilterFamily::Supersample: return "supersample.frag";
  case FilterFamily::Stochastic: return "stochastic.frag";
  }
  return "";
}

void createPipelineLayout(Renderer& r) {
  VkPushConstantRange range = {kPushConstantStages, 0, sizeof(tf::PushConstants)};
  VkPipelineLayoutCreateInfo info = {VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = 1;
  info.pSetLayouts = &r.setLayout;
  info.pushConstantRangeCount = 1;
  info.pPushConstantRanges = &range;
  VK_CHECK(vkCreatePipelineLayout(r.device->device, &info, nullptr, &r.pipelineLayout));
}

/// The depth and blend state of a pass. A filter's draw writes depth and colour. The accumulation
/// truth's depth pass writes depth only; its colour pass adds colour x the pass's weight (the blend
/// constants) where the depth equals what the depth pass left (the nearest surface only), alpha
/// kept (the clear's 1). The stats blend the same way (attachments blend alike unless the device
/// has independentBlend): weight x (texels, 0) added.
static void passState(PipelinePass pass, VkPipelineDepthStencilStateCreateInfo& depth,
                      VkPipelineColorBlendAttachmentState (&blends)[2]) {
  bool accumulate = pass == PipelinePass::TruthAccumulate;
  depth.depthTestEnable = VK_TRUE;
  depth.depthWriteEnable = accumulate ? VK_FALSE : VK_TRUE;
  depth.depthCompareOp = accumulate ? VK_COMPARE_OP_EQUAL : VK_COMPARE_OP_LESS_OR_EQUAL;
  for (VkPipelineColorBlendAttachmentState& blend : blends)
    blend.colorWriteMask = pass == PipelinePass::TruthDepth ? 0 : 0xf;
  if (!accumulate) return;
  for (VkPipelineColorBlendAttachmentState& blend : blends)
    blend = {VK_TRUE, VK_BLEND_FACTOR_CONSTANT_COLOR, VK_BLEND_FACTOR_ONE, VK_BLEND_OP_ADD,
             VK_BLEND_FACTOR_ZERO, VK_BLEND_FACTOR_ONE, VK_BLEND_OP_ADD, 0xf};
}

static VkPipeline createPipeline(const Renderer& r, VkShaderModule vert, VkShaderModule frag, const PipelineKey& key) {
  // One int per constant_id (shared.h kSpec*), in id order.
  VkSpecializationMapEntry entries[tf::kSpecCount];
  for (uint32_t id = 0; id < uint32_t(tf::kSpecCount); ++id) entries[id] = {id, uint32_t(id * sizeof(int)), sizeof(int)};
  VkSpecializationInfo spec = {uint32_t(tf::kSpecCount), entries, sizeof(key.constants), key.constants.data()};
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
  VkPipelineColorBlendAttachmentState blends[2] = {};
  passState(key.pass, depth, blends);
  VkPipelineColorBlendStateCreateInfo blend = {VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = 2;
  blend.pAttachments = blends;
  VkDynamicState dynamicStates[3] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR,
                                     VK_DYNAMIC_STATE_BLEND_CONSTANTS};
  VkPipelineDynamicStateCreateInfo dynamic = {VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = key.pass == PipelinePass::TruthAccumulate ? 3 : 2;
  dynamic.pDynamicStates = dynamicStates;

  VkFormat colorFormats[2] = {kColorFormat, kStatsFormat};
  VkPipelineRenderingCreateInfo rendering = {VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = 2;
  rendering.pColorAttachmentFormats = colorFormats;
  rendering.depthAttachmentFormat = kDepthFormat;

  VkGraphicsPipelineCreateInfo info = {VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.pNext = &rendering;
  info.stageCount = key.pass == PipelinePass::TruthDepth ? 1 : 2; // the depth pass has no fragment shader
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

// Every kSpec* of shared.h has its entry below (the ids run 0 .. kSpecCount - 1).
static_assert(tf::kSpecNoise + 1 == tf::kSpecCount, "a new kSpec* needs its line in pipelineKey");

static PipelineKey pipelineKey(const GpuTexture& texture, const FilterInfo& filter, const RenderSettings& s,
                               PipelinePass pass) {
  PipelineKey key = {filter.family, {}, pass};
  key.constants[tf::kSpecFilterId] = filter.shaderId;
  key.constants[tf::kSpecEmulation] = s.emulation;
  key.constants[tf::kSpecWrapMode] = texture.wrapMode;
  key.constants[tf::kSpecDerivMode] = s.derivMode;
  key.constants[tf::kSpecRipmapSrgbBytes] = texture.ripmapSrgbBytes ? 1 : 0;
  key.constants[tf::kSpecNoise] = s.noise;
  return key;
}

bool filterPipeline(Renderer& r, const FilterInfo& filter, const RenderSettings& s, int texture, PipelinePass pass,
                    VkPipeline& pipeline, std::string& error) {
  PipelineKey key = pipelineKey(r.textures[size_t(texture)], filter, s, pass);
  auto found = r.pipelines.find(key);
  if (found != r.pipelines.end()) { pipeline = found->second; return true; }
  VkShaderModule vert, frag;
  if (!loadShader(r, "scene.vert", vert, error) || !loadShader(r, familyShader(filter.family), frag, error)) return false;
  pipeline = createPipeline(r, vert, frag, key);
  r.pipelines[key] = pipeline;
  return true;
}

void replaceShader(Renderer& r, const std::string& name, const std::vector<uint32_t>& spirv) {
  VkDevice device = r.device->device;
  VK_CHECK(vkDeviceWaitIdle(device));
  std::erase_if(r.pipelines, [&](const auto& entry) {
    bool uses = name == "scene.vert" || name == familyShader(entry.first.family);
    if (uses) vkDestroyPipeline(device, entry.second, nullptr);
    return uses;
  });
  auto old = r.shaders.find(name);
  if (old != r.shaders.end()) {
    vkDestroyShaderModule(device, old->second, nullptr);
    r.shaders.erase(old);
  }
  r.shaders[name] = createShaderModule(*r.device, spirv.data(), spirv.size() * sizeof(uint32_t));
}

void destroyPipelines(Renderer& r) {
  VkDevice device = r.device->device;
  for (auto& [key, pipeline] : r.pipelines) vkDestroyPipeline(device, pipeline, nullptr);
  for (auto& [name, module] : r.shaders) vkDestroyShaderModule(device, module, nullptr);
  vkDestroyPipelineLayout(device, r.pipelineLayout, nullptr);
  r.pipelines.clear();
  r.shaders.clear();
  r.pipelineLayout = VK_NULL_HANDLE;
}
