// harness.glsl — what every harness fragment shader shares: bindings, inputs, outputs, the filter
// id specialization constant and the uv / derivative helpers. Not a snippet.
#ifndef HARNESS_GLSL
#define HARNESS_GLSL

#extension GL_GOOGLE_include_directive : require
// tf_derivs_quad_coarse (harnessDerivatives) broadcasts within the 2x2 quad. Extensions go before
// any declaration (GLSL: before the first non-preprocessor token), so here, first.
#extension GL_KHR_shader_subgroup_quad : require
#include "shared.h"
// EWA's footprint radius (texfilter/ewa.glsl's option, used by ewa, ewa-approx and stf-ewa) is the
// host's run-time choice here, matched to the truth's pixel filter (host/core/pixel_filter.h).
#define TF_EWA_RADIUS pc.ewaRadius
#include "harness_vertices.glsl"
#include "texfilter/lod.glsl" // tf_derivs_fine, tf_derivs_quad_coarse

layout(constant_id = kSpecFilterId) const int kFilterId = 0;
layout(constant_id = kSpecEmulation) const int kEmulation = 0; // kEmulate* bits of shared.h
layout(constant_id = kSpecWrapMode) const int kWrapMode = 0;  // kWrap* (= TF_WRAP_*) of the scene texture
layout(constant_id = kSpecDerivMode) const int kDerivMode = 0; // kDerivs* (--derivs)
// 1: ripmapAtlas holds sRGB-encoded bytes in a UNORM format (the scene texture is sRGB); the ripmap
// decodes them (TF_RIPMAP_SRGB_BYTES).
layout(constant_id = kSpecRipmapSrgbBytes) const int kRipmapSrgbBytes = 0;
layout(constant_id = kSpecNoise) const int kNoise = 2; // kNoise* (= TF_NOISE_*) of the stochastic filters

layout(set = 0, binding = kBindingTexture) uniform sampler2D sceneTexture;
layout(set = 0, binding = kBindingRipmap) uniform sampler2D ripmapAtlas;
layout(set = 0, binding = kBindingNoise) uniform sampler2D noiseTile; // blue-noise tile (RGBA, texelFetch)
layout(set = 0, binding = kBindingSat) uniform usampler2D satTable; // summed-area table (RGBA32UI, texelFetch)

layout(location = 0) in vec2 vUv;
layout(location = 1) noperspective in vec2 vUvAffine;
layout(location = 2) flat in uint vTriangle;

layout(location = 0) out vec4 outColor;
layout(location = 1) out vec2 outStats; // x: texels read, y: LOD D (kNoLod of shared.h where none)

// The uv this pixel uses: perspective-correct, or affine when the scene asks for the classic error.
vec2 harnessUv() {
  return pc.affineUv != 0 ? vUvAffine : vUv;
}

// Screen-space uv derivatives in the mode the command line chose (--derivs).
// Fine: per row / column. Coarse: the 2x2 quad's top-left pixel's derivatives (top-right minus
// top-left, bottom-left minus top-left), broadcast to the quad: what lavapipe's sampler uses.
void harnessDerivatives(vec2 uv, out vec2 duvDx, out vec2 duvDy) {
  if (kDerivMode == kDerivsCoarse)
    tf_derivs_quad_coarse(uv, duvDx, duvDy);
  else
    tf_derivs_fine(uv, duvDx, duvDy);
}

// Texels a trilinear lookup at level of detail lambda reads in a chain of `levels` levels, the
// cost every harness shader reports for trilinear-style filters: 8 when it blends two levels
// (0 < lambda < levels - 1 with a fractional part), else 4 (bilinear on one level: magnification,
// an exact integer level, or at / past the end of the chain).
int harnessTrilinearTexels(float lambda, int levels) {
  bool blend = lambda > 0.0 && lambda < float(levels - 1) && fract(lambda) > 0.0;
  return blend ? 8 : 4;
}

#endif
