// render.cpp — the renderer's resources (scene upload, targets), the offscreen draw with
// timestamps and readback, and the viewer's recorded draws. Pipelines: pipelines.cpp; descriptor
// sets and samplers: descriptors.cpp.
#include "gpu/render.h"

#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "gpu/summed_area.h"
#include "core/reference_sat.h"
#include "core/accumulate.h"
#include "core/blue_noise.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using tf::PushConstants;

static constexpr int kMaxFrames = 32;

static void uploadTexture(Renderer& r, GpuTexture& gpu, const TextureData& texture, const Ripmap& ripmap) {
  const Device& device = *r.device;
  const ImageF& base = texture.levels[0];
  VkFormat format = vulkanFormat(texture.format);
  VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  createImage(gpu.image, device, base.width, base.height, uint32_t(texture.levels.size()), format, usage);
  uploadLevels(gpu.image, device, texture.levels, texture.format);
  // An sRGB texture's atlas holds the same sRGB bytes in a UNORM format, decoded by the shader
  // (TF_RIPMAP_SRGB_BYTES): on lavapipe the driver's sRGB texelFetch costs more than the decode.
  gpu.wrapMode = int(texture.wrap);
  gpu.ripmapSrgbBytes = texture.format == TexelFormat::Srgb8;
  VkFormat atlasFormat = gpu.ripmapSrgbBytes ? vulkanFormat(TexelFormat::Unorm8) : format;
  createImage(gpu.ripmap, device, ripmap.atlas.width, ripmap.atlas.height, 1, atlasFormat, usage);
  uploadLevels(gpu.ripmap, device, {ripmap.atlas}, texture.format);
  r.level0Bytes += base.pixels.size() * texelBytes(texture.format);
  r.textureBytes += mipChainTexels(texture.levels) * texelBytes(texture.format);
  r.ripmapBytes += ripmap.atlas.pixels.size() * texelBytes(texture.format);
}

// The blue-noise tile of the stochastic filters, one for the whole scene.
static void uploadNoise(Renderer& r) {
  VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  const ImageF& noise = blueNoiseTile();
  createImage(r.noise, *r.device, noise.width, noise.height, 1, vulkanFormat(TexelFormat::Float32), usage);
  uploadLevels(r.noise, *r.device, {noise}, TexelFormat::Float32);
}

static void uploadTriangles(Renderer& r, const Scene& scene) {
  std::vector<Vertex> triangles;
  buildDrawList(scene, triangles, r.batches);
  VkDeviceSize bytes = std::max<VkDeviceSize>(triangles.size() * sizeof(Vertex), 16);
  createBuffer(r.vertices, *r.device, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  std::memcpy(r.vertices.mapped, triangles.data(), triangles.size() * sizeof(Vertex));
}

static void createTargets(Renderer& r) {
  const Device& device = *r.device;
  VkImageUsageFlags colorUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  createImage(r.color, device, r.width, r.height, 1, kColorFormat, colorUsage);
  createImage(r.stats, device, r.width, r.height, 1, kStatsFormat, colorUsage);
  createImage(r.depth, device, r.width, r.height, 1, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);

  VkDeviceSize pixels = VkDeviceSize(r.width) * r.height;
  r.readbackLayout.colorOffset = 0;
  r.readbackLayout.statsOffset = pixels * sizeof(glm::vec4);           // RGBA32F colour
  r.readbackLayout.size = r.readbackLayout.statsOffset + pixels * sizeof(glm::vec2); // RG32F stats
  createBuffer(r.readback, device, r.readbackLayout.size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
  createTimestampQueries(r.timestamps, device, 2 * kMaxFrames);
}

/// Everything createRenderer allocates, for checkDeviceMemory before any of it is.
static std::vector<PlannedAllocation> plannedAllocations(const std::vector<TextureData>& textures,
                                                         const std::vector<Ripmap>& layouts,
                                                         const std::vector<GpuTexture>& gpu, int width, int height) {
  const VkDeviceSize pixels = VkDeviceSize(width) * VkDeviceSize(height);
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  std::vector<PlannedAllocation> planned;
  VkDeviceSize largest = 0;
  for (size_t i = 0; i < textures.size(); ++i) {
    const VkDeviceSize bytes = mipChainTexels(textures[i].levels) * texelBytes(textures[i].format);
    const VkDeviceSize ripmapBytes =
        VkDeviceSize(layouts[i].atlas.width) * VkDeviceSize(layouts[i].atlas.height) * texelBytes(textures[i].format);
    const std::string which = textures.size() > 1 ? " " + std::to_string(i) : "";
    planned.push_back({"texture" + which + " with its mip chain", bytes, false});
    planned.push_back({"ripmap atlas" + which, ripmapBytes, false});
    largest = std::max({largest, bytes, ripmapBytes});
    if (!gpu[i].satProblem.empty()) continue;
    const VkDeviceSize satBytes = satTableBytes(textures[i].levels[0].width, textures[i].levels[0].height);
    planned.push_back({"summed-area table" + which, satBytes, false});
    largest = std::max(largest, satBytes); // its quantised texels' upload buffer is smaller
  }
  planned.push_back({"upload staging buffer", largest, true});
  planned.push_back({"colour target " + size, pixels * 16, false});
  planned.push_back({"stats target " + size, pixels * 8, false});
  planned.push_back({"depth target " + size, pixels * 4, false});
  planned.push_back({"readback buffer " + size, pixels * 24, true});
  return planned;
}

// Builds one scene texture and checks its size (and its ripmap atlas's, about 2w x 2h, laid out
// but not built yet) against the device before building anything large.
static bool buildTexture(const Device& device, const TextureDesc& desc, bool withRipmap, int width, int height,
                         TextureData& texture, Ripmap& layout, std::string& error) {
  if (!buildSceneTexture(texture, desc, error)) {
    error = desc.label + ": " + error;
    return false;
  }
  int maxDim = int(device.properties.limits.maxImageDimension2D);
  const ImageF& base = texture.levels[0];
  layout = withRipmap ? ripmapLayout(base.width, base.height) : Ripmap{};
  int needW = std::max({base.width, layout.atlas.width, width}), needH = std::max({base.height, layout.atlas.height, height});
  if (needW > maxDim || needH > maxDim) {
    error = desc.label + ": the texture (" + std::to_string(base.width) + "x" + std::to_string(base.height) +
            (withRipmap ? ", ripmap atlas " + std::to_string(layout.atlas.width) + "x" + std::to_string(layout.atlas.height) : "") +
            ") or the image (" + std::to_string(width) + "x" + std::to_string(height) +
            ") is larger than this device's maxImageDimension2D " + std::to_string(maxDim);
    return false;
  }
  return true;
}

bool createRenderer(Renderer& r, Device& device, const Scene& scene, int width, int height, std::string& error,
                    bool withRipmap, bool withSat) {
  // The camera at this size's aspect ratio (the scene file was checked at its own).
  const char* key = "";
  std::string problem = cameraProblem(scene.camera, float(width) / float(height), key);
  if (!problem.empty()) {
    error = scene.path + ": [camera] " + key + " at " + std::to_string(width) + "x" + std::to_string(height) + ": " + problem;
    return false;
  }
  std::vector<TextureDesc> descs = sceneTextures(scene);
  std::vector<TextureData> textures(descs.size());
  std::vector<Ripmap> ripmaps(descs.size());
  for (size_t i = 0; i < descs.size(); ++i)
    if (!buildTexture(device, descs[i], withRipmap, width, height, textures[i], ripmaps[i], error)) {
      if (error.rfind(scene.path, 0) != 0) error = scene.path + ": " + error;
      return false;
    }
  r.textures.resize(textures.size());
  for (size_t i = 0; i < descs.size(); ++i) {
    const ImageF& base = textures[i].levels[0];
    std::string problem = withSat ? satSizeProblem(base.width, base.height, int(device.properties.limits.maxImageDimension2D))
                                  : "the renderer was created without the summed-area tables";
    if (!problem.empty()) r.textures[i].satProblem = scene.path + ": " + descs[i].label + ": " + problem;
  }
  if (!checkDeviceMemory(device, plannedAllocations(textures, ripmaps, r.textures, width, height), error)) return false;
  // Without the ripmap a 1x1 stand-in keeps the descriptor set valid.
  for (size_t i = 0; i < descs.size(); ++i)
    ripmaps[i] = withRipmap ? buildRipmap(textures[i].levels[0]) : Ripmap{makeImage(1, 1, glm::vec4(0.0f))};
  r.device = &device;
  r.hasRipmap = withRipmap;
  r.width = width;
  r.height = height;
  r.viewProj = cameraViewProj(scene.camera, float(width) / float(height));
  createDescriptors(r);
  createPipelineLayout(r);
  for (size_t i = 0; i < textures.size(); ++i) uploadTexture(r, r.textures[i], textures[i], ripmaps[i]);
  uploadNoise(r);
  createSatStandIn(r);
  uploadTriangles(r, scene);
  createTargets(r);
  return buildSummedAreas(r, textures, error);
}

void destroyRenderer(Renderer& r) {
  if (!r.device) return;
  VkDevice device = r.device->device;
  vkDeviceWaitIdle(device);
  destroyPipelines(r);
  destroyDescriptors(r);
  destroyTimestampQueries(r.timestamps, *r.device);
  for (GpuTexture& texture : r.textures) {
    destroyImage(texture.image, *r.device);
    destroyImage(texture.ripmap, *r.device);
    destroyImage(texture.sat, *r.device);
  }
  destroyImage(r.noise, *r.device);
  destroyImage(r.satStandIn, *r.device);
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
  pc.spp = s.spp;
  pc.pixelFilter = s.pixelFilter;
  pc.affineUv = s.affineUv ? 1 : 0;
  pc.costFilter = s.costOf >= 0 ? s.costOf : filter.costOf;
  pc.frame = s.frame;
  pc.ewaRadius = s.ewaRadius;
  return pc;
}

/// One pass of the accumulation truth: every pixel is sampled at its centre + offset (pixels; x
/// right, y down) and the pass adds weight x colour.
struct TruthPass {
  glm::vec2 offset;
  float weight;
};

/// The n x n samples of shared.h's pattern (tf_truthOffset), those of weight 0 left out (the
/// Gaussian's corners), the weights normalised to add up to 1.
static std::vector<TruthPass> truthPasses(int n, int pixelFilter) {
  n = std::max(n, 1);
  std::vector<TruthPass> passes;
  double total = 0.0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      glm::vec2 offset = tf::tf_truthOffset(i, j, n, pixelFilter);
      float weight = tf::tf_truthWeight(offset, pixelFilter);
      if (!(weight > 0.0f)) continue;
      passes.push_back({offset, weight});
      total += weight;
    }
  for (TruthPass& p : passes) p.weight = float(double(p.weight) / total);
  return passes;
}

/// What one draw of a filter binds per batch: the pipeline and descriptor set of each texture; for
/// the accumulation truth its depth pass's pipelines too, and its passes.
struct FilterBindings {
  std::vector<VkPipeline> pipelines; // by texture index (the truth: its colour pass)
  std::vector<VkPipeline> depthPipelines;
  std::vector<VkDescriptorSet> sets;
  std::vector<TruthPass> truth; // non-empty: draw as the accumulation truth
};

/// The pipelines and sets of `filter` for every texture of the scene.
static bool filterBindings(Renderer& r, const FilterInfo& filter, const RenderSettings& s, FilterBindings& out,
                           std::string& error) {
  bool accumulate = filter.family == FilterFamily::Supersample && filter.shaderId == tf::kFilterSupersample;
  if (accumulate) out.truth = truthPasses(s.spp, s.pixelFilter);
  size_t count = r.textures.size();
  out.pipelines.resize(count);
  out.depthPipelines.resize(count);
  out.sets.resize(count);
  for (int t = 0; t < int(count); ++t) {
    PipelinePass pass = accumulate ? PipelinePass::TruthAccumulate : PipelinePass::Draw;
    if (!filterPipeline(r, filter, s, t, pass, out.pipelines[size_t(t)], error)) return false;
    if (accumulate && !filterPipeline(r, filter, s, t, PipelinePass::TruthDepth, out.depthPipelines[size_t(t)], error))
      return false;
    out.sets[size_t(t)] = filterDescriptorSet(r, filter, s.lodBias, t);
  }
  return true;
}

/// Every batch drawn with `pipelines` (by texture), each with its set and ripmapBase; `blend`: the
/// blend constants, for pipelines that take them (set after each bind).
static void recordBatches(const Renderer& r, VkCommandBuffer cmd, const std::vector<VkPipeline>& pipelines,
                          const FilterBindings& bind, PushConstants pc, const float* blend = nullptr) {
  VkPipeline bound = VK_NULL_HANDLE;
  for (const DrawBatch& batch : r.batches) {
    size_t t = size_t(batch.texture);
    if (pipelines[t] != bound) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines[t]);
      if (blend) vkCmdSetBlendConstants(cmd, blend);
      bound = pipelines[t];
    }
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.pipelineLayout, 0, 1, &bind.sets[t], 0, nullptr);
    pc.ripmapBase = glm::ivec2(r.textures[t].image.width, r.textures[t].image.height); // level (0, 0)
    vkCmdPushConstants(cmd, r.pipelineLayout, kPushConstantStages, 0, sizeof(pc), &pc);
    vkCmdDraw(cmd, batch.vertexCount, 1, batch.firstVertex, 0);
  }
}

/// The accumulation truth inside the current rendering (its area cleared by the caller: colour to
/// the background, stats to no texels and no LOD): per pass the depth cleared, a depth-only draw,
/// then the colour draw that adds weight x sample where the depth is equal, both with the
/// projection shifted so that the pixel centres land on the pass's sample positions (pixel p then
/// shows what is at p + offset).
static void recordTruth(const Renderer& r, VkCommandBuffer cmd, const FilterBindings& bind, PushConstants pc,
                        VkRect2D area) {
  VkClearAttachment clearDepth = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, {}};
  clearDepth.clearValue.depthStencil = {1.0f, 0};
  VkClearRect rect = {area, 0, 1};
  for (const TruthPass& pass : bind.truth) {
    // NDC spans 2 over the width (height): moving the image by -offset pixels is -2 offset / size.
    glm::mat4 shift(1.0f);
    shift[3] = glm::vec4(-2.0f * pass.offset.x / float(r.width), -2.0f * pass.offset.y / float(r.height), 0.0f, 1.0f);
    pc.viewProj = shift * r.viewProj;
    vkCmdClearAttachments(cmd, 1, &clearDepth, 1, &rect);
    recordBatches(r, cmd, bind.depthPipelines, bind, pc);
    float constants[4] = {pass.weight, pass.weight, pass.weight, pass.weight};
    recordBatches(r, cmd, bind.pipelines, bind, pc, constants);
  }
}

/// One draw of the scene into `area` of the targets (dynamic rendering), clearing the area first
/// or loading what is there: one vkCmdDraw per batch, each with its texture's pipeline, set and
/// ripmapBase (the accumulation truth: two per batch and pass, into a cleared area).
static void recordDraw(const Renderer& r, VkCommandBuffer cmd, const FilterBindings& bind, const PushConstants& pc,
                       VkRect2D area, bool clear) {
  bool truth = !bind.truth.empty();
  if (truth) clear = true; // it adds into what is there: start from the background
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
  colors[1].clearValue.color = {{truth ? 0.0f : -1.0f, tf::kNoLod, 0.0f, 0.0f}}; // not covered: no texels, no LOD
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
  if (truth)
    recordTruth(r, cmd, bind, pc, area);
  else
    recordBatches(r, cmd, bind.pipelines, bind, pc);
  vkCmdEndRendering(cmd);
}

/// One timed full-target frame (timestamps around the draw when the device has them).
static void recordFrame(const Renderer& r, VkCommandBuffer cmd, const FilterBindings& bind, const PushConstants& pc,
                        int frame) {
  VkRect2D all = {{0, 0}, {uint32_t(r.width), uint32_t(r.height)}};
  if (r.timestamps.pool) writeTimestamp(cmd, r.timestamps, 2 * frame, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
  recordDraw(r, cmd, bind, pc, all, true);
  if (r.timestamps.pool) writeTimestamp(cmd, r.timestamps, 2 * frame + 1, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
}

void recordTargetsForDrawing(const Renderer& r, VkCommandBuffer cmd) {
  transitionImage(cmd, r.color.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  transitionImage(cmd, r.stats.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  transitionImage(cmd, r.depth.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
}

void recordTargetsForCopy(const Renderer& r, VkCommandBuffer cmd) {
  transitionImage(cmd, r.color.image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  transitionImage(cmd, r.stats.image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
}

static void recordReadback(const Renderer& r, VkCommandBuffer cmd) {
  recordTargetsForCopy(r, cmd);
  VkExtent2D all = {uint32_t(r.width), uint32_t(r.height)};
  copyImageToBuffer(cmd, r.color.image, r.readback.buffer, r.readbackLayout.colorOffset, {0, 0}, all);
  copyImageToBuffer(cmd, r.stats.image, r.readback.buffer, r.readbackLayout.statsOffset, {0, 0}, all);
  hostReadBarrier(cmd);
}

void readbackColor(const Renderer& r, ImageF& image) {
  image.width = r.width;
  image.height = r.height;
  image.pixels.resize(size_t(r.width) * r.height);
  const uint8_t* bytes = static_cast<const uint8_t*>(r.readback.mapped);
  std::memcpy(image.pixels.data(), bytes + r.readbackLayout.colorOffset, image.pixels.size() * sizeof(glm::vec4));
}

const glm::vec2* readbackStats(const Renderer& r) {
  return reinterpret_cast<const glm::vec2*>(static_cast<const uint8_t*>(r.readback.mapped) + r.readbackLayout.statsOffset);
}

static void copyReadback(const Renderer& r, RenderOutput& output) {
  readbackColor(r, output.color);
  const glm::vec2* stats = readbackStats(r);
  output.stats.width = r.width;
  output.stats.height = r.height;
  output.stats.pixels.resize(output.color.pixels.size());
  for (size_t i = 0; i < output.stats.pixels.size(); ++i) output.stats.pixels[i] = glm::vec4(stats[i], 0.0f, 1.0f);
}

/// What the device or the renderer cannot do for this filter and these settings, as an error.
static bool checkFilterSupported(const Renderer& r, const FilterInfo& filter, const RenderSettings& settings,
                                 std::string& error) {
  // NaN would pass the range checks of the callers' options and reach the shaders.
  if (!std::isfinite(settings.lodBias) || !std::isfinite(settings.maxAniso) || !(settings.maxAniso >= 1.0f) ||
      !std::isfinite(settings.ewaRadius) || !(settings.ewaRadius > 0.0f)) {
    error = "lod bias " + std::to_string(settings.lodBias) + " / max aniso " + std::to_string(settings.maxAniso) +
            " / ewa radius " + std::to_string(settings.ewaRadius) + ": must be finite, max aniso >= 1, ewa radius > 0";
    return false;
  }
  if (filter.manual && settings.derivMode == tf::kDerivsCoarse && !r.device->quadDerivatives) {
    error = "--derivs coarse needs subgroup quad operations in fragment shaders, which this device lacks";
    return false;
  }
  if (settings.time && !r.timestamps.pool) {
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
  for (const GpuTexture& texture : r.textures)
    if (filter.shaderId == tf::kFilterSat && !texture.satProblem.empty()) {
      error = std::string(filter.name) + ": " + texture.satProblem;
      return false;
    }
  return true;
}

bool renderFilter(Renderer& r, const FilterInfo& filter, const RenderSettings& settings, RenderOutput& output,
                  std::string& error) {
  if (!checkFilterSupported(r, filter, settings, error)) return false;
  FilterBindings bind;
  if (!filterBindings(r, filter, settings, bind, error)) return false;

  int frames = std::clamp(settings.frames, 1, kMaxFrames);
  PushConstants pc = pushConstants(r, filter, settings);
  VkCommandBuffer cmd = beginOneTimeCommands(*r.device);
  if (r.timestamps.pool) resetTimestamps(cmd, r.timestamps);
  recordTargetsForDrawing(r, cmd);
  for (int frame = 0; frame < frames; ++frame) {
    if (frame > 0) // each frame redraws from scratch; order the passes
      memoryBarrier(cmd, VK_PIPELINE_STAGE_ALL_GRAPHICS_BIT,
                    VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                    VK_PIPELINE_STAGE_ALL_GRAPHICS_BIT,
                    VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                        VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT);
    recordFrame(r, cmd, bind, pc, frame);
  }
  recordReadback(r, cmd);
  endOneTimeCommands(*r.device, cmd);

  copyReadback(r, output);
  output.gpuMs = (settings.time && r.timestamps.pool) ? medianFrameMs(*r.device, r.timestamps, frames) : -1.0;
  return true;
}

bool renderAccumulated(Renderer& r, const FilterInfo& filter, const RenderSettings& settings, int frames,
                       double emaAlpha, RenderOutput& output, std::string& error) {
  Accumulator accumulator = makeAccumulator(r.width, r.height, emaAlpha);
  RenderSettings s = settings;
  for (int i = 0; i < frames; ++i) {
    s.frame = settings.frame + i;
    if (!renderFilter(r, filter, s, output, error)) return false;
    addFrame(accumulator, output.color);
  }
  output.color = accumulatedImage(accumulator);
  return true;
}

// The viewer's path: draws recorded into the caller's command buffer.
bool recordFilterDraw(Renderer& r, VkCommandBuffer cmd, const FilterInfo& filter, const RenderSettings& settings,
                      VkRect2D area, bool clear, std::string& error) {
  if (!checkFilterSupported(r, filter, settings, error)) return false;
  FilterBindings bind;
  if (!filterBindings(r, filter, settings, bind, error)) return false;

  recordDraw(r, cmd, bind, pushConstants(r, filter, settings), area, clear);
  return true;
}
