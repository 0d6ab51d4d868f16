#version 460
// classic.frag — the classic manual filters and their debug views, one pipeline per filter id
// (kFilterId is a specialization constant, so the switch folds to one branch):
//   nearest, bilinear      texelFetch on level 0 (texfilter/bilinear.glsl)
//   mip-nearest, trilinear manual D + texelFetch bilinear (texfilter/trilinear.glsl)
//   trilinear-lod          manual D + one textureLod through the hardware trilinear sampler (the
//                          host binds sceneTexture with LINEAR/LINEAR/mipmapMode LINEAR here)
//   trilinear-grad         manual D + one textureGrad with an isotropic 2^D-texel footprint
//   bicubic-*              level 0 bicubic (texfilter/bicubic.glsl): -exact and
//                          -catmull-rom-exact from 16 texelFetch, -bspline from 4 and
//                          -catmull-rom from 9 bilinear taps through the trilinear sampler
//   smart-bicubic          bicubic-bspline magnified, trilinear (textureLod) from D = 1, lerped
//                          in between
//   sat                    box average over the footprint's bounding rectangle from the
//                          summed-area table satTable (texfilter/sat.glsl)
//   debug-lod              D as a colour ramp (below)
//   debug-aniso            rho_max / rho_min as a colour ramp (below)
// Inputs: harnessUv() (perspective or affine), harnessDerivatives() (kDerivMode: fine or
// quad-coarse), pc.lodBias (added to D), kWrapMode (kWrap* = TF_WRAP_*).
// kEmulation (specialization constant): 0 = exact LOD (log2); otherwise emulate lavapipe's sampler
// for the manual-vs-twin comparisons: bit 0 set: D with lavapipe's piecewise-linear log2
// (tf_lod_lavapipe); bits 8..11: the number of bits the trilinear blend fraction is truncated to
// (0 = exact; 8 = lavapipe's 8-bit UNORM path; 4 = Vulkan's minimum mipmapPrecisionBits).
// Mip-nearest on lavapipe rounds the exact log2 when no LOD bias is set, so it keeps the exact D
// there.
// outStats = (texels read by the filter, D after bias; kNoLod for nearest / bilinear / bicubic /
// sat). sat applies the bias by scaling the derivatives by 2^bias, as the aniso family does.
//
// debug-lod ramp (linear RGB, D clamped to [-2, 10]; anchors every 2 levels, linear between):
//   D = -2 navy (0, 0, 0.4)     magnified 4x
//   D =  0 blue (0, 0.3, 1)     one texel per pixel
//   D =  2 cyan (0, 0.9, 0.9)
//   D =  4 green (0.1, 0.9, 0.1)
//   D =  6 yellow (1, 0.9, 0)
//   D =  8 red (1, 0.1, 0)
//   D = 10 magenta (1, 0, 1)    and above
// Within each integer band the colour is darkened from 70 % (at the integer) to 100 % (just below
// the next integer), so the integer boundaries of D, where the mip levels change, show as sharp
// steps and D rising toward a horizon reads as a staircase of bands.
//
// debug-aniso ramp: r = rho_max / rho_min (tf_anisotropy), on a log2 scale over 1..16:
//   r = 1 dark grey (0.1, 0.1, 0.1)  isotropic
//   r = 2 blue (0, 0.3, 1)
//   r = 4 green (0.1, 0.9, 0.1)
//   r = 8 yellow (1, 0.9, 0)
//   r = 16 red (1, 0.1, 0)           and above (clamped)
// with the same 70-100 % darkening inside each octave, so the powers of two show as steps.
#extension GL_GOOGLE_include_directive : require
#include "harness.glsl"
#include "texfilter/lod.glsl"
#include "texfilter/bilinear.glsl"
#include "texfilter/trilinear.glsl"
#include "texfilter/bicubic.glsl"
#include "texfilter/sat.glsl"

// The debug-lod colour of D (see the header).
vec3 debugLodColor(float d) {
  const vec3 anchors[7] = vec3[7](vec3(0.0, 0.0, 0.4), vec3(0.0, 0.3, 1.0), vec3(0.0, 0.9, 0.9),
                                  vec3(0.1, 0.9, 0.1), vec3(1.0, 0.9, 0.0), vec3(1.0, 0.1, 0.0),
                                  vec3(1.0, 0.0, 1.0));
  float x = clamp(isnan(d) ? -2.0 : d, -2.0, 10.0);
  float s = (x + 2.0) * 0.5; // 0..6
  int k = min(int(s), 5);
  vec3 c = mix(anchors[k], anchors[k + 1], s - float(k));
  float band = x >= 10.0 ? 1.0 : fract(x);
  return c * (0.7 + 0.3 * band);
}

// The debug-aniso colour of the anisotropy ratio r >= 1 (see the header).
vec3 debugAnisoColor(float r) {
  const vec3 anchors[5] = vec3[5](vec3(0.1, 0.1, 0.1), vec3(0.0, 0.3, 1.0), vec3(0.1, 0.9, 0.1),
                                  vec3(1.0, 0.9, 0.0), vec3(1.0, 0.1, 0.0));
  float x = clamp(log2(max(r, 1.0)), 0.0, 4.0); // octaves, 0..4
  int k = min(int(x), 3);
  vec3 c = mix(anchors[k], anchors[k + 1], x - float(k));
  float band = x >= 4.0 ? 1.0 : fract(x);
  return c * (0.7 + 0.3 * band);
}

void main() {
  vec2 uv = harnessUv();
  // Derivatives first, in uniform control flow (quad operations inside).
  vec2 duvDx, duvDy;
  harnessDerivatives(uv, duvDx, duvDy);

  vec2 size = vec2(textureSize(sceneTexture, 0));
  int levels = textureQueryLevels(sceneTexture);
  const int wrap = kWrapMode;
  const bool lavapipeLog2 = (kEmulation & kEmulateLavapipe) != 0;
  const int fractionBits = (kEmulation >> kEmulateFractionShift) & 15;

  // D = log2 L (+ bias, spec "LOD Operation"; the level clamp happens in the filters).
  float exactD = tf_lod_exact(duvDx, duvDy, size) + pc.lodBias;
  float d = lavapipeLog2 ? tf_lod_lavapipe(duvDx, duvDy, size) + pc.lodBias : exactD;

  vec4 color = vec4(0.0);
  vec2 stats = vec2(0.0, d);
  switch (kFilterId) {
  case kFilterNearest:
    color = tf_nearest(sceneTexture, uv, 0, wrap);
    stats = vec2(1.0, kNoLod);
    break;
  case kFilterBilinear:
    color = tf_bilinear(sceneTexture, uv, 0, wrap);
    stats = vec2(4.0, kNoLod);
    break;
  case kFilterMipNearest: {
    float dn = pc.lodBias == 0.0 ? exactD : d;
    color = tf_mip_nearest_lambda(sceneTexture, uv, dn, wrap);
    stats = vec2(4.0, dn);
    break;
  }
  case kFilterTrilinear: {
    float dq = tf_lod_quantize(d, fractionBits);
    color = tf_trilinear_lambda(sceneTexture, uv, dq, wrap);
    stats = vec2(float(harnessTrilinearTexels(dq, levels)), d);
    break;
  }
  case kFilterTrilinearLod: {
    color = tf_trilinear_lod_lambda(sceneTexture, uv, d);
    stats = vec2(float(harnessTrilinearTexels(d, levels)), d);
    break;
  }
  case kFilterTrilinearGrad: {
    color = tf_trilinear_grad_lambda(sceneTexture, uv, d);
    stats = vec2(float(harnessTrilinearTexels(d, levels)), d);
    break;
  }
  case kFilterBicubicExact:
    color = tf_bicubic_exact(sceneTexture, uv, 0, wrap);
    stats = vec2(16.0, kNoLod);
    break;
  case kFilterBicubicCatmullRomExact:
    color = tf_catmull_rom_exact(sceneTexture, uv, 0, wrap);
    stats = vec2(16.0, kNoLod);
    break;
  case kFilterBicubicBspline: // 4 bilinear taps of 4 texels
    color = tf_bicubic_bspline(sceneTexture, uv, size, 0.0);
    stats = vec2(16.0, kNoLod);
    break;
  case kFilterBicubicCatmullRom: // 9 bilinear taps of 4 texels (the sampler reads them all)
    color = tf_catmull_rom_bilinear(sceneTexture, uv, size, 0.0);
    stats = vec2(36.0, kNoLod);
    break;
  case kFilterSmartBicubic: {
    color = tf_smart_bicubic_lambda(sceneTexture, uv, d);
    float trilinearTexels = float(harnessTrilinearTexels(d, levels));
    stats = vec2(d >= 1.0 ? trilinearTexels : (d > 0.0 ? 16.0 + trilinearTexels : 16.0), d);
    break;
  }
  case kFilterSat: {
    int texels;
    color = tf_sat(satTable, uv, duvDx * exp2(pc.lodBias), duvDy * exp2(pc.lodBias), wrap, texels);
    stats = vec2(float(texels), kNoLod);
    break;
  }
  case kFilterDebugLod:
    color = vec4(debugLodColor(d), 1.0);
    stats = vec2(0.0, d);
    break;
  case kFilterDebugAniso:
    color = vec4(debugAnisoColor(tf_anisotropy(duvDx, duvDy, size)), 1.0);
    stats = vec2(0.0, d);
    break;
  default:
    color = vec4(1.0, 0.0, 1.0, 1.0); // not a classic filter id: magenta
    stats = vec2(0.0, kNoLod);
    break;
  }
  outColor = color;
  outStats = stats;
}
