// reference.h — CPU reference of the classic filters and the ripmap, mirroring the snippets
// shaders/include/texfilter/{lod,bilinear,trilinear,ripmap,barycentric}.glsl formula for formula (same
// sanitizing of degenerate derivatives, same clamps), for unit tests and for GPU accuracy checks.
// Free functions over ImageF (textures.h); uv normalized, derivatives in uv per pixel.
#pragma once

#include "core/textures.h"

#include <glm/glm.hpp>

#include <vector>

// Limits shared with lod.glsl (TF_LOD_RANGE_MIN / MAX, TF_LOD_FOOTPRINT_MAX defaults).
constexpr float kReferenceLodMin = -32.0f;
constexpr float kReferenceLodMax = 32.0f;
constexpr float kReferenceFootprintMax = 4294967296.0f; // 2^32 texels

/// D = log2 L, L = max(|duvDx * texSize|, |duvDy * texSize|) in texels (the lecture's formula),
/// computed as 0.5 * log2(L^2). NaN components count as 0, huge ones are clamped to 2^32 texels,
/// the result is clamped to [-32, 32]: always finite. (tf_lod / tf_lod_exact)
float referenceLod(glm::vec2 duvDx, glm::vec2 duvDy, glm::vec2 texSize);

/// D from the Vulkan spec's lower bound: rho = the largest absolute derivative component in
/// texels. (tf_lod_max_component)
float referenceLodMaxComponent(glm::vec2 duvDx, glm::vec2 duvDy, glm::vec2 texSize);

/// Anisotropic D (spec "Scale Factor Operation"): log2(rho_max / eta),
/// eta = min(rho_max / rho_min, maxAniso); writes eta if etaOut is given. (tf_lod_aniso)
float referenceLodAniso(glm::vec2 duvDx, glm::vec2 duvDy, glm::vec2 texSize, float maxAniso,
                        float* etaOut = nullptr);

/// rho_max / rho_min in [1, 2^32]. (tf_anisotropy)
float referenceAnisotropy(glm::vec2 duvDx, glm::vec2 duvDy, glm::vec2 texSize);

/// Mesa gallivm's piecewise-linear log2 (lp_build_fast_log2): e + (m - 1) for x = m * 2^e,
/// m in [1, 2). Precondition: x normal and > 0. (tf_fast_log2)
float referenceFastLog2(float x);

/// D as lavapipe computes it: 0.5 * fastLog2(L^2). (tf_lod_lavapipe)
float referenceLodLavapipe(glm::vec2 duvDx, glm::vec2 duvDy, glm::vec2 texSize);

/// Spec "LOD Operation": clamp(lambda + bias, minLod, maxLod). (tf_lod_bias_clamp)
float referenceLodBiasClamp(float lambda, float bias, float minLod, float maxLod);

/// floor(lambda) + the fraction truncated to fractionBits bits; <= 0 bits: unchanged.
/// (tf_lod_quantize)
float referenceLodQuantize(float lambda, int fractionBits);

/// Spec "Wrapping Operation": texel index i mapped into [0, n). Precondition: n > 0. (tf_wrap)
int referenceWrap(int i, int n, WrapMode mode);

/// uv made finite (NaN -> 0, clamped to +-16384) and reduced by the wrap mode's period: repeat
/// uv - floor(uv), mirror uv mod 2, clamp to [-1, 2]. (tf_reduce_uv)
glm::vec2 referenceReduceUv(glm::vec2 uv, WrapMode wrap);

/// Nearest texel at uv: floor(uv * size), wrapped. (tf_nearest)
glm::vec4 referenceNearest(const ImageF& image, glm::vec2 uv, WrapMode wrap);

/// Bilinear at uv, texel centres at i + 0.5: lerp twice horizontally, once vertically.
/// (tf_bilinear)
glm::vec4 referenceBilinear(const ImageF& image, glm::vec2 uv, WrapMode wrap);

/// Spec nearest-level rounding: 0 for lambda <= 0.5, else ceil(lambda + 0.5) - 1, clamped to
/// levelCount - 1. (tf_mip_level_nearest)
int referenceMipLevelNearest(float lambda, int levelCount);

/// Bilinear on the nearest level. Precondition: levels not empty. (tf_mip_nearest_lambda)
glm::vec4 referenceMipNearest(const std::vector<ImageF>& levels, glm::vec2 uv, float lambda,
                              WrapMode wrap);

/// Trilinear: bilinear on floor(lambda) and floor(lambda) + 1 lerped by fract(lambda);
/// lambda <= 0: level 0; clamped at the last level; the fraction truncated to fractionBits bits
/// when > 0. Precondition: levels not empty. (tf_trilinear_lambda)
glm::vec4 referenceTrilinear(const std::vector<ImageF>& levels, glm::vec2 uv, float lambda,
                             WrapMode wrap, int fractionBits = 0);

/// Trilinear with lambda = referenceLod(duvDx, duvDy, level-0 size). (tf_trilinear)
glm::vec4 referenceTrilinear(const std::vector<ImageF>& levels, glm::vec2 uv, glm::vec2 duvDx,
                             glm::vec2 duvDy, WrapMode wrap);

/// The (x, y) ripmap level of a footprint: log2 of its texel extent along u and along v
/// (max(|du/dx|, |du/dy|) * w, likewise v), 0 for extents <= 1, clamped to the last level of each
/// axis, floor(log2 size). (tf_ripmap_level)
glm::vec2 referenceRipmapLevel(glm::vec2 duvDx, glm::vec2 duvDy, glm::ivec2 baseSize);

/// The four levels tf_ripmap blends at (x, y) level `level` and their weights: (i0, j0), (i1, j0),
/// (i0, j1), (i1, j1) with i0 = floor(level.x), i1 = min(i0 + 1, last.x) (likewise j), weighed
/// (1 - fx)(1 - fy), fx (1 - fy), (1 - fx) fy, fx fy in that order (the shader's order of summation).
struct RipmapBlend {
  glm::ivec2 level[4];
  float weight[4];
};
RipmapBlend referenceRipmapBlend(glm::vec2 level, glm::ivec2 last);

/// Bilinear on ripmap level (i, j) of the atlas, wrapped in the level's own size. uv as given
/// (reduced by the caller). (tf_ripmap_axis + tf_ripmap_fetch)
glm::vec4 referenceRipmapBilinear(const Ripmap& ripmap, int i, int j, glm::vec2 uv, WrapMode wrap);

/// The ripmap filter: uv reduced, the (x, y) level from referenceRipmapLevel, the four
/// neighbouring levels blended with weights (1 - fx, fx) x (1 - fy, fy) (quadrilinear); writes
/// the level and the texels of non-zero weight (4..16) when asked. (tf_ripmap)
glm::vec4 referenceRipmap(const Ripmap& ripmap, glm::vec2 uv, glm::vec2 duvDx, glm::vec2 duvDy, WrapMode wrap,
                          glm::vec2* levelOut = nullptr, int* texelsOut = nullptr);

/// Barycentric (alpha, beta, gamma) of p in (a, b, c) from signed areas; (1/3, 1/3, 1/3) for a
/// degenerate triangle. (tf_barycentric)
glm::vec3 referenceBarycentric(glm::vec2 p, glm::vec2 a, glm::vec2 b, glm::vec2 c);

/// Perspective-correct weights bary_i * invW_i / sum_j(bary_j * invW_j); screenBary when the sum
/// is 0 or not finite. (tf_perspective_weights)
glm::vec3 referencePerspectiveWeights(glm::vec3 screenBary, glm::vec3 invW);
