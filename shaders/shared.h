// shared.h — bindings, push constants and filter ids, included by the C++ host and the GLSL
// harness shaders so both sides agree on one layout. Not a snippet: users never need it.
#ifndef TEXFILTER_SHARED_H
#define TEXFILTER_SHARED_H

#ifdef __cplusplus
#include <glm/glm.hpp>
namespace tf {
using mat4 = glm::mat4;
using vec4 = glm::vec4;
using vec2 = glm::vec2;
using ivec2 = glm::ivec2;
using uint = glm::uint;
using glm::length;
using glm::max;
using glm::exp;
#define TF_CONST static constexpr int
#define TF_CONST_FLOAT static constexpr float
#define TF_FUNCTION inline
#else
#define TF_CONST const int
#define TF_CONST_FLOAT const float
#define TF_FUNCTION
#endif

// Descriptor set 0.
TF_CONST kBindingTexture = 0;  // sampler2D: the scene texture with its mip chain (hardware sampler per filter)
TF_CONST kBindingRipmap = 1;   // sampler2D: the ripmap atlas (read with texelFetch)
TF_CONST kBindingVertices = 2; // storage buffer: the flattened triangle list (vertex pulling)
TF_CONST kBindingNoise = 3;    // sampler2D: the blue-noise tile of the stochastic filters (RGBA32F, texelFetch)
TF_CONST kBindingSat = 4;      // usampler2D: the texture's summed-area table (RGBA32UI, (w+1) x (h+1), texelFetch)

// Colour attachments.
TF_CONST kAttachmentColor = 0; // RGBA32F linear colour
TF_CONST kAttachmentStats = 1; // RG32F: x = texels read by the filter (-1: no geometry), y = LOD D
TF_CONST_FLOAT kNoLod = -1000.0; // stats y where the filter has no LOD (or no geometry is drawn):
                                 // far below any D (the LOD floor is -32, --lod-bias at most 16)

// Wrap modes (scene [texture].wrap), as the snippets' TF_WRAP_* values.
TF_CONST kWrapRepeat = 0;
TF_CONST kWrapClamp = 1;
TF_CONST kWrapMirror = 2;

// Derivative modes (--derivs).
TF_CONST kDerivsFine = 0;   // dFdxFine/dFdyFine: per row/column
TF_CONST kDerivsCoarse = 1; // the 2x2 quad's top-left derivatives, as lavapipe's sampler computes them

// Specialization constants of every harness fragment shader (folded at pipeline creation, so
// the options cost nothing per pixel), by constant_id; each is an int.
TF_CONST kSpecFilterId = 0;        // kFilter*
TF_CONST kSpecEmulation = 1;       // kEmulate* bits
TF_CONST kSpecWrapMode = 2;        // kWrap* of the scene texture
TF_CONST kSpecDerivMode = 3;       // kDerivs*
TF_CONST kSpecRipmapSrgbBytes = 4; // 1: the ripmap atlas holds sRGB bytes in a UNORM format (shader decodes)
TF_CONST kSpecNoise = 5;           // kNoise*: the random numbers of the stochastic filters (--noise)
TF_CONST kSpecCount = 6;
TF_CONST kEmulateLavapipe = 1;          // bit 0: lavapipe's piecewise-linear log2 for D (classic)
                                        //        and lavapipe's own EWA for ewa (aniso)
TF_CONST kEmulateFractionShift = 8;     // bits 8..11: trilinear blend fraction truncated to N bits

// Pixel filters of the supersampled reference (--pixel-filter).
TF_CONST kPixelFilterBox = 0;      // the pixel's square, uniform weights (default)
TF_CONST kPixelFilterGaussian = 1; // radius 1.5 px, sigma 0.5 px, minus its value at the radius

// The truth's sample pattern, one definition for the host (supersample's passes, gpu/render.cpp)
// and supersample.frag (supersample-single's loop): sample (i, j) of n x n lies in stratum (i, j)
// of the pixel filter's support, jittered inside it by a hash of its index alone, so every pixel
// has the same pattern (the accumulation-buffer method shifts the whole image by one offset per
// pass). Small integer hash: Jarzynski & Olano 2020, "Hash Functions for GPU Rendering" (pcg).
TF_FUNCTION uint tf_truthHash(uint v) {
  uint state = v * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

// The support's half-width in pixels: the pixel's square for the box, radius 1.5 px for the Gaussian.
TF_CONST_FLOAT kGaussianSigma = 0.5f;  // px: the Gaussian pixel filter's sigma (core/pixel_filter.h derives EWA's radius)
TF_CONST_FLOAT kGaussianRadius = 1.5f; // px: where it is cut (its value there subtracted)
TF_FUNCTION float tf_truthRadius(int pixelFilter) {
  return pixelFilter == kPixelFilterGaussian ? kGaussianRadius : 0.5f;
}

// Sample (i, j)'s offset from the pixel centre, in pixels (x right, y down).
TF_FUNCTION vec2 tf_truthOffset(int i, int j, int n, int pixelFilter) {
  uint h = tf_truthHash(uint(j * n + i) * 2654435761u + 1u);
  vec2 jitter = vec2(float(h & 0xffffu), float(h >> 16u)) / 65536.0f;
  return ((vec2(float(i), float(j)) + jitter) / float(n) * 2.0f - 1.0f) * tf_truthRadius(pixelFilter);
}

// The pixel filter's weight at that offset (not normalised): 1 for the box; for the Gaussian
// (pbrt's form) exp(-d^2 / (2 sigma^2)) minus its value at the radius, so it falls to 0 there.
TF_FUNCTION float tf_truthWeight(vec2 offset, int pixelFilter) {
  if (pixelFilter != kPixelFilterGaussian) return 1.0f;
  float k = -0.5f / (kGaussianSigma * kGaussianSigma);
  float d = length(offset);
  return max(exp(k * d * d) - exp(k * kGaussianRadius * kGaussianRadius), 0.0f);
}

// Noise kinds of the stochastic filters (--noise), as texfilter/noise.glsl's TF_NOISE_*.
TF_CONST kNoiseWhite = 0; // pcg3d hash of (pixel, frame)
TF_CONST kNoiseR2 = 1;    // Roberts' R_d sequence over frames, hashed offset per pixel
TF_CONST kNoiseBlue = 2;  // R_d over frames from a blue-noise tile's offset per pixel (default)

// Filter ids (constant_id kSpecFilterId).
TF_CONST kFilterHardware = 0;   // hw-*: texture() through the sampler the host configured
TF_CONST kFilterNearest = 1;
TF_CONST kFilterBilinear = 2;
TF_CONST kFilterMipNearest = 3;
TF_CONST kFilterTrilinear = 4;
TF_CONST kFilterTrilinearLod = 5;
TF_CONST kFilterDebugLod = 6;
TF_CONST kFilterDebugAniso = 7;
TF_CONST kFilterRipmap = 8;
TF_CONST kFilterEwa = 9;
TF_CONST kFilterEwaApprox = 10;
TF_CONST kFilterDebugCost = 11;
TF_CONST kFilterSupersample = 12;
TF_CONST kFilterTrilinearGrad = 13;
TF_CONST kFilterHardwareLod = 14; // hw-trilinear-lod: textureLod at the sampler's own LOD (hardware.frag)
// Asset filters: ids 40..49.
TF_CONST kFilterSupersampleSingle = 40; // supersample-single: the one-pass truth (extends a triangle past its edges)
// Bicubic and summed-area filters: ids 30..39 (classic.frag; texfilter/bicubic.glsl, texfilter/sat.glsl).
TF_CONST kFilterBicubicExact = 30;           // bicubic-exact: cubic B-spline, 16 texelFetch
TF_CONST kFilterBicubicBspline = 31;         // bicubic-bspline: the same from 4 bilinear taps
TF_CONST kFilterBicubicCatmullRom = 32;      // bicubic-catmull-rom: Catmull-Rom from 9 bilinear taps
TF_CONST kFilterBicubicCatmullRomExact = 33; // bicubic-catmull-rom-exact: Catmull-Rom, 16 texelFetch
TF_CONST kFilterSmartBicubic = 34;           // smart-bicubic: bicubic magnified, trilinear from D = 1
TF_CONST kFilterSat = 35;                    // sat: box average from the summed-area table (texfilter/sat.glsl)
// Stochastic filters (stochastic.frag): one texel per pixel, drawn with its filter weight.
TF_CONST kFilterStfBilinear = 20;
TF_CONST kFilterStfTrilinear = 21;
TF_CONST kFilterStfEwa = 22;
TF_CONST kFilterStfBicubic = 23;

// Push constants: one block shared by every pipeline (<= 128 bytes, the guaranteed minimum).
#ifdef __cplusplus
struct PushConstants {
#else
layout(push_constant) uniform PushConstants {
#endif
  mat4 viewProj;      // world -> clip
  vec2 viewport;      // render target size in pixels
  float lodBias;      // added to D (--lod-bias)
  float maxAniso;     // anisotropy clamp for ewa / ewa-approx (--max-aniso)
  ivec2 ripmapBase;   // level (0,0) size of the ripmap atlas
  int spp;            // supersample: spp x spp samples per pixel (passes of one sample each)
  int pixelFilter;    // supersample: kPixelFilter*
  int affineUv;       // 1: interpolate uv affinely in screen space (noperspective) to show the error
  int costFilter;     // debug-cost: which filter's cost is shown (a kFilter* id)
  int frame;          // stochastic filters: the frame index (--frame; accumulation counts up)
  float ewaRadius;    // ewa, ewa-approx, stf-ewa: TF_EWA_RADIUS, the footprint circle's radius in px
                      // (--ewa-radius; by default matched to --pixel-filter: core/pixel_filter.h)
#ifdef __cplusplus
};
static_assert(sizeof(PushConstants) <= 128, "push constants must fit the guaranteed 128 bytes");
} // namespace tf
#else
} pc;
#endif

#endif
