// harness_stochastic.glsl — the stochastic filters as the harness runs them (stochastic.frag, and
// aniso.frag's debug-cost): the noise of this pixel and frame, then one texfilter/stf.glsl call.
// Not a snippet.
#ifndef HARNESS_STOCHASTIC_GLSL
#define HARNESS_STOCHASTIC_GLSL

#include "harness.glsl"
#include "texfilter/noise.glsl"
#include "texfilter/stf.glsl"

// Numbers the filter draws per pixel (the R_d sequence's d): one for stf-bilinear and
// stf-trilinear (texfilter/stf.glsl remaps it for each decision).
int harnessStfDims(int filterId) {
  return 1;
}

// Runs stochastic filter filterId at uv: texels = texels read (1: one texelFetch), lod = the D it
// picked its level by (kNoLod where none). d is D after bias, as classic.frag computes it.
vec4 harnessStochastic(int filterId, vec2 uv, float d, out int texels, out float lod) {
  vec4 u = tf_noise(kNoise, noiseTile, uvec2(gl_FragCoord.xy), uint(pc.frame), harnessStfDims(filterId));
  texels = 1;
  lod = kNoLod;
  if (filterId == kFilterStfBilinear) return tf_stf_bilinear(sceneTexture, uv, 0, kWrapMode, u.x);
  if (filterId == kFilterStfTrilinear) {
    lod = d;
    return tf_stf_trilinear_lambda(sceneTexture, uv, d, kWrapMode, u.x);
  }
  texels = 0;
  return vec4(1.0, 0.0, 1.0, 1.0); // not a stochastic filter id: magenta
}

// D = log2 L + bias of the manual filters (exact log2, or lavapipe's with --emulate-lavapipe), as
// classic.frag computes it for trilinear, so a stochastic filter and its twin pick the same levels.
float harnessManualLod(vec2 duvDx, vec2 duvDy) {
  vec2 size = vec2(textureSize(sceneTexture, 0));
  bool lavapipeLog2 = (kEmulation & kEmulateLavapipe) != 0;
  return (lavapipeLog2 ? tf_lod_lavapipe(duvDx, duvDy, size) : tf_lod_exact(duvDx, duvDy, size)) + pc.lodBias;
}

#endif
