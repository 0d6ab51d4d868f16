// reference_check.h — the `reference` check of tests/render cases: a GPU render against the CPU
// reference of the same formula at each pixel's exact uv and derivatives, within the range that
// the device's limits allow (docs/testing.md, "Reference checks"). Holds on any conformant driver:
// nothing here depends on stored images.
#pragma once

#include "gpu/device.h"
#include "core/reference_sat.h"
#include "gpu/render.h"
#include "scene_rays.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

/// What a conformant device may round, from VkPhysicalDeviceLimits, and its measured sRGB decode.
struct DeviceLimits {
  int subPixelBits = 4;         // subPixelPrecisionBits: vertex positions snap to 2^-bits pixel
  int subTexelBits = 4;         // subTexelPrecisionBits: a sampler's coordinates snap to 2^-bits texel
  int mipmapBits = 4;           // mipmapPrecisionBits: a sampler's level blend snaps to 2^-bits
  double srgbDecodeError = 0.0; // largest |decoded - sRGB curve| over the 256 codes (measured)
};

/// The limits of `device` and the measured decode of its sRGB format (measureSrgbDecodeError).
DeviceLimits deviceLimits(const Device& device, double srgbDecodeError);

/// Renders the 256 sRGB codes (a 16 x 16 texture, one texel per pixel centre) with hw-nearest and
/// returns the largest |linear - sRGB curve| of any channel: the driver's decode error, which every
/// filter reading an sRGB texture inherits. False (error set) if the render fails.
bool measureSrgbDecodeError(Device& device, const std::string& workDir, double& maxError, std::string& error);

/// The scene's texture as the GPU holds it.
struct ReferenceTexture {
  std::vector<ImageF> levels; // the mip chain, quantized as uploaded
  Ripmap ripmap;              // the ripmap atlas, quantized as uploaded
  std::vector<ImageF> ripmapLevels; // its level (i, j) at [j * ripmap.levelsX + i]
  SummedArea sat;             // the summed-area table, as the device builds it (gpu/summed_area.h)
  TexelFormat format = TexelFormat::Srgb8;
  WrapMode wrap = WrapMode::Repeat;
};

ReferenceTexture referenceTexture(const TextureData& texture);

/// What the CPU reference of a filter allows at one pixel for one set of inputs: a colour range
/// (equal ends for a filter computed exactly in the shader) and the LOD it reports (stats.y).
struct ReferenceResult {
  glm::vec4 lo{0.0f}, hi{0.0f};
  float lodLo = 0.0f, lodHi = 0.0f;
  bool hasLod = false;
};

/// The inputs the shader saw, as far as the CPU knows them: uv within uvError (half-widths, uv
/// units) of `uv`, the derivatives (uv per pixel) exactly these (the check varies them itself).
struct ReferenceInput {
  glm::vec2 uv{0.0f};
  glm::dvec2 uvError{0.0};
  glm::vec2 duvDx{0.0f}, duvDy{0.0f};
};

/// Who decodes the texels: the driver (an sRGB format), the shader (srgb.glsl's polynomial), or
/// the host, which quantised them into integers the shader reads exactly (the summed-area table).
enum class TexelDecode { Driver, Shader, Host };

/// A filter with a CPU reference: `evaluate` returns the range of what the filter computes for
/// every uv in the input's box (exactly: bilinear-based filters through bilinearRange, which finds
/// the extremes at the box's corners and texel-centre lines; otherwise over the box's corners) and
/// the given derivatives.
struct ReferenceFilter {
  const char* filter;
  TexelDecode decode;
  bool sampler; // filters through a hardware sampler: its filtering precision applies
  ReferenceResult (*evaluate)(const ReferenceTexture& texture, const RenderSettings& settings, const DeviceLimits& limits,
                              const ReferenceInput& input);
};

/// The filters with a CPU reference (tests/render/references.cpp) and their names, for messages.
const ReferenceFilter* findReferenceFilter(const std::string& filter);
std::string referenceFilterNames();

struct ReferenceCheckResult {
  size_t considered = 0, nearEdge = 0; // nearEdge: of the considered, those checked against each side
  size_t quadOutside = 0;               // left out: a quad pixel sees a plane behind the eye
  size_t failing = 0, lodFailing = 0;
  double worstExcess = 0.0;  // largest distance outside the allowed range (colour)
  double worstLodExcess = 0.0;
  double meanWidth = 0.0;    // mean width of the allowed colour range (max channel)
  double maxNominal = 0.0;   // largest |GPU - reference at the exact inputs| (max channel)
  int worstX = -1, worstY = -1;
  ImageF mask;               // the GPU image dimmed, failing pixels white
};

/// Checks every pixel whose footprint is usable (scenePixelFootprints) against the reference's
/// range over the box of inputs the device may have computed (see reference_check.cpp).
ReferenceCheckResult checkAgainstReference(const ReferenceFilter& filter, const ReferenceTexture& texture,
                                           const std::vector<PixelFootprint>& footprints, const RenderSettings& settings,
                                           const DeviceLimits& limits, const RenderOutput& gpu);
