#version 460
// stochastic.frag — the stochastic filters (texfilter/stf.glsl), one texel per pixel per frame,
// drawn with the deterministic filter's weights from this pixel's noise (texfilter/noise.glsl:
// kNoise = --noise, pc.frame = --frame, the blue-noise tile at kBindingNoise):
//   stf-bilinear   tf_stf_bilinear on level 0              (expected value: bilinear)
//   stf-trilinear  manual D, tf_stf_trilinear_lambda       (expected value: trilinear)
// Inputs as classic.frag: harnessUv(), harnessDerivatives() (kDerivMode), pc.lodBias added to D,
// kEmulation bit 0 for lavapipe's log2 in D (the trilinear fraction is never truncated).
// outStats = (texels read: 1, D; kNoLod for stf-bilinear).
#extension GL_GOOGLE_include_directive : require
#include "harness.glsl"
#include "harness_stochastic.glsl"

void main() {
  vec2 uv = harnessUv();
  vec2 duvDx, duvDy;
  harnessDerivatives(uv, duvDx, duvDy); // uniform control flow: quad operations inside
  float d = harnessManualLod(duvDx, duvDy);
  int texels;
  float lod;
  outColor = harnessStochastic(kFilterId, uv, d, texels, lod);
  outStats = vec2(float(texels), lod);
}
