// render.h — offscreen rendering of a scene with one filter: upload, pipelines, draw, timing,
// readback of linear float pixels.
#pragma once

#include "core/scene.h"
#include "gpu/filters.h"
#include "gpu/resources.h"
#include "gpu/timestamps.h"
#include "shared.h"

#include <array>
#include <compare>
#include <map>
#include <utility>
#include <vector>
#include <string>

struct RenderSettings {
  float lodBias = 0.0f;     // --lod-bias: sampler mipLodBias for hw-*, added to D for manual filters
  float maxAniso = 16.0f;   // --max-aniso: eccentricity clamp of ewa / ewa-approx
  float ewaRadius = 0.70f;  // ewa / ewa-approx / stf-ewa footprint radius in px (TF_EWA_RADIUS; the
                            // commands take --ewa-radius or ewaRadiusForPixelFilter, core/pixel_filter.h)
  int derivMode = 0;        // kDerivsFine or kDerivsCoarse (--derivs)
  int spp = 16;             // supersample: spp x spp samples per pixel (--spp)
  int pixelFilter = 0;      // supersample: kPixelFilterBox or kPixelFilterGaussian (--pixel-filter)
  bool affineUv = false;    // interpolate uv affinely (the classic error), scene or --affine
  int emulation = 0;        // kEmulate* bits: --emulate-lavapipe, --mip-fraction-bits
  int costOf = -1;          // debug-cost: kFilter* whose cost is shown; -1: the filter's default
  int frame = 0;            // stochastic filters: the frame index their noise is drawn for (--frame)
  int noise = tf::kNoiseBlue; // stochastic filters: kNoise* (--noise)
  int frames = 1;           // frames drawn; with timing, the median of their draw times is reported
  bool time = false;        // measure draw time with timestamp queries
};

struct RenderOutput {
  ImageF color;             // linear RGBA read back from the RGBA32F target
  ImageF stats;             // x: texels read per pixel (-1: no geometry; supersample: 4 spp^2 x the weighted fraction of samples that saw any, 0 for none), y: LOD D (tf::kNoLod where none)
  double gpuMs = -1.0;      // median draw time, -1 when not measured
};

/// What a pipeline draws: a filter's image, or one of the two draws of each pass of the
/// accumulation truth (supersample): depth only, without a fragment shader, then the colour added
/// where the depth is equal.
enum class PipelinePass { Draw, TruthDepth, TruthAccumulate };

/// What a pipeline is made of: the family's fragment shader, the specialization constants
/// (shared.h kSpec*, indexed by constant_id) and the pass. Filters that differ only in their
/// sampler (the eight hw-*) share one pipeline.
struct PipelineKey {
  FilterFamily family;
  std::array<int, tf::kSpecCount> constants;
  PipelinePass pass = PipelinePass::Draw;
  auto operator<=>(const PipelineKey&) const = default;
};

/// A sampler's state: the filter's config, the mipLodBias and the wrap mode it was created with.
struct SamplerKey {
  SamplerConfig config;
  float lodBias;
  int wrapMode;
  auto operator<=>(const SamplerKey&) const = default;
};

/// Where the readback buffer holds what, in bytes: the colour target's RGBA32F pixels from 0, then
/// the stats target's RG32F pixels. The viewer reads its display image (RGBA32F, the colour's
/// size) back where the colour goes and the stats texel under the cursor where the stats start.
struct ReadbackLayout {
  VkDeviceSize colorOffset = 0;
  VkDeviceSize statsOffset = 0;
  VkDeviceSize size = 0;
};

/// One texture of the scene on the device (a [texture] table or a material's): its mip chain, its
/// ripmap atlas and its summed-area table (gpu/summed_area.h).
struct GpuTexture {
  Image image, ripmap;
  Image sat;                    // (w + 1) x (h + 1) RGBA32UI; none where satProblem says why
  std::string satProblem;       // why the texture has no table ("" when it has one): the sat filter's error
  int wrapMode = 0;             // kWrap* (the pipeline's kSpecWrapMode and the sampler's address mode)
  bool ripmapSrgbBytes = false; // the atlas holds sRGB bytes in a UNORM format (shader decodes)
};

struct Renderer {
  Device* device = nullptr;
  int width = 0, height = 0;
  // Scene resources: every texture (Scene::textures' order) and one triangle list, drawn as one
  // batch per texture.
  std::vector<GpuTexture> textures;
  std::vector<DrawBatch> batches;
  Image noise;                  // the blue-noise tile (core/blue_noise.h), binding kBindingNoise
  Image satStandIn;             // zero 1x1 RGBA32UI, bound at kBindingSat for textures without a table
  Buffer vertices;
  glm::mat4 viewProj = glm::mat4(1.0f);
  bool hasRipmap = false;
  size_t level0Bytes = 0, textureBytes = 0, ripmapBytes = 0; // for the memory report, all textures
  size_t satBytes = 0;          // the summed-area tables built (all textures)
  // Targets and readback.
  Image color, stats, depth;
  Buffer readback;
  ReadbackLayout readbackLayout;
  TimestampQueries timestamps;  // two per frame (start, end); no pool without device timestamps
  // Pipeline state.
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  VkPipelineLayout pipelineLayout = VK_NULL_HANDLE;
  VkDescriptorPool descriptorPool = VK_NULL_HANDLE; // one set per filter and texture (see filterSets)
  VkSampler ripmapSampler = VK_NULL_HANDLE;
  VkSampler satSampler = VK_NULL_HANDLE;        // nearest, for the integer summed-area tables
  std::map<std::string, VkShaderModule> shaders; // by file name: "classic.frag", "scene.vert"
  std::map<PipelineKey, VkPipeline> pipelines;
  std::map<SamplerKey, VkSampler> samplers;
  // One descriptor set per filter and texture, so one command buffer can draw several filters
  // (the viewer's split); rewritten only when the filter's sampler changes (a new --lod-bias).
  struct FilterSet {
    VkDescriptorSet set = VK_NULL_HANDLE;
    VkSampler sampler = VK_NULL_HANDLE; // the sampler it was written with
  };
  std::map<std::pair<std::string, int>, FilterSet> filterSets; // by (filter name, texture index)
};

/// Uploads the scene (texture, mip chain, ripmap, triangles) and creates W x H targets.
/// Returns false with an error for bad input (e.g. an unreadable texture) — exit code 2.
/// withRipmap = false skips building the ripmap atlas (4x the texture's memory; seconds for large
/// textures): the aniso family's filters then refuse to render. withSat = false skips the
/// summed-area tables (as much again): sat refuses. A texture too large for a table
/// (satSizeProblem) leaves only sat refusing (exit 2).
bool createRenderer(Renderer& renderer, Device& device, const Scene& scene, int width, int height, std::string& error,
                    bool withRipmap = true, bool withSat = true);

void destroyRenderer(Renderer& renderer);

/// Renders one filter and reads back colour and stats. Returns false with an error for settings
/// the device cannot honour (e.g. coarse derivatives without quad subgroup operations).
bool renderFilter(Renderer& renderer, const FilterInfo& filter, const RenderSettings& settings, RenderOutput& output,
                  std::string& error);

/// Renders `frames` frames of one filter with frame indices settings.frame, settings.frame + 1, ...
/// and averages their colour (emaAlpha 0: the plain mean; else the exponential moving average of
/// core/accumulate.h); output.stats are the last frame's. Errors as renderFilter.
bool renderAccumulated(Renderer& renderer, const FilterInfo& filter, const RenderSettings& settings, int frames,
                       double emaAlpha, RenderOutput& output, std::string& error);

/// Records the barriers that make the colour, stats and depth targets drawable (their contents
/// are discarded): what recordFilterDraw expects before the first draw of a frame.
void recordTargetsForDrawing(const Renderer& renderer, VkCommandBuffer commands);

/// Records the barriers that make the colour and stats targets copy sources (TRANSFER_SRC_OPTIMAL)
/// after drawing.
void recordTargetsForCopy(const Renderer& renderer, VkCommandBuffer commands);

/// The readback buffer's colour part as a width x height image, and its stats part (RG32F texels
/// in row order): valid once a submit that copied into them has finished.
void readbackColor(const Renderer& renderer, ImageF& image);
const glm::vec2* readbackStats(const Renderer& renderer);

/// Records one filter's draw into the caller's command buffer (the viewer's path: no submit, no
/// timestamps, no readback). Renders with dynamic rendering into `area` of the colour, stats and
/// depth targets, scissored to it; clear = true clears the area first, false loads what is there.
/// The camera is renderer.viewProj (set it before recording). Preconditions: colour and stats are
/// in COLOR_ATTACHMENT_OPTIMAL, depth in DEPTH_ATTACHMENT_OPTIMAL, and no earlier recording of the
/// same filter is still executing (its descriptor set is rewritten here). Errors as renderFilter.
bool recordFilterDraw(Renderer& renderer, VkCommandBuffer commands, const FilterInfo& filter,
                      const RenderSettings& settings, VkRect2D area, bool clear, std::string& error);

/// Replaces the shader module `name` ("classic.frag", "scene.vert", ...) with new SPIR-V (hot
/// reload): waits for the device to idle, destroys the pipelines built from the old module (they
/// are rebuilt on next use) and the old module.
void replaceShader(Renderer& renderer, const std::string& name, const std::vector<uint32_t>& spirv);

/// Folder the SPIR-V is loaded from: $TEXFILTER_SHADER_DIR, then <exe>/../share/texfilter/shaders
/// (an install), then the build tree.
std::string shaderDirectory();
