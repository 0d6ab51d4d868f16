#version 460
// aniso.frag — the anisotropic filter family of the harness:
//   kFilterRipmap     ripmap         tf_ripmap on ripmapAtlas (level (0,0) = pc.ripmapBase; sRGB
//                                    bytes decoded in the shader when kRipmapSrgbBytes is set)
//   kFilterEwa        ewa            tf_ewa, eccentricity clamped at pc.maxAniso; with
//                                    (kEmulation & kEmulateLavapipe) != 0, tf_ewa_lavapipe (lavapipe's own EWA:
//                                    one truncated level, nearest texels, no clamp)
//   kFilterEwaApprox  ewa-approx     tf_ewa_approx: trilinear probes through sceneTexture's
//                                    sampler (the host gives it trilinear filtering, no aniso)
//   kFilterDebugCost  debug-cost     texels read per pixel by the filter pc.costFilter
//                                    (kFilterTrilinear, kFilterRipmap, kFilterEwa,
//                                    kFilterEwaApprox, or a stochastic filter: 1 texel), as a heat map
// Every filter writes outStats = (texels read, D used): D is the ripmap's coarser axis level,
// EWA's level (fractional; the integer level in lavapipe mode), the probes' level of ewa-approx,
// the lecture's D for trilinear.
//
// Cost heat map (debug-cost), a fixed scale: t = log2(texels) / 10, so 1 texel -> 0 and 1024
// texels -> 1 (clamped), through the ramp
//   t = 0 dark blue (0, 0, 0.5), 0.25 blue (0, 0.5, 1), 0.5 green (0, 1, 0),
//   t = 0.75 yellow (1, 1, 0), 1 red (1, 0, 0);   0 texels: black.
// Landmarks: trilinear 8 texels (t = 0.3; 4 on a single level, t = 0.2), ripmap 4..16 texels
// of non-zero weight (t = 0.2..0.4; it fetches 16 regardless), ewa-approx N x 8, ewa up to
// TF_EWA_MAX_TEXELS = 512 (t = 0.9).
// Trilinear's cost is the one classic.frag reports (harnessTrilinearTexels of harness.glsl): 8
// texels when D blends two levels (0 < D < last level, D not an integer), else 4 (bilinear on one
// level: magnification, an exact level, or at / past the coarsest level).
//
// pc.lodBias is applied to ripmap, ewa and ewa-approx by scaling the derivatives by 2^bias
// (every log2-based level moves by bias; the ellipse grows with it). Not in lavapipe mode.
#extension GL_GOOGLE_include_directive : require
// subgroupMax of TF_EWA_APPROX_SUBGROUP_LOOP; extensions go before the first declaration.
#extension GL_KHR_shader_subgroup_arithmetic : require
// Snippet options, before the first texfilter include (harness.glsl includes lod.glsl).
#define TF_RIPMAP_SRGB_BYTES (kRipmapSrgbBytes != 0)
// Probe loops bounded per subgroup (uniform control flow: lavapipe samples per lane otherwise).
#define TF_EWA_APPROX_SUBGROUP_LOOP
#include "harness.glsl"

#include "texfilter/lod.glsl"
#include "texfilter/ripmap.glsl"
#include "texfilter/ewa.glsl"
#include "texfilter/ewa_approx.glsl"
#include "harness_stochastic.glsl" // debug-cost of the stochastic filters

// The debug-cost ramp (see the header).
vec3 costColor(int texels) {
  if (texels <= 0) return vec3(0.0);
  float t = clamp(log2(float(texels)) / 10.0, 0.0, 1.0);
  const vec3 stops[5] = vec3[5](vec3(0.0, 0.0, 0.5), vec3(0.0, 0.5, 1.0), vec3(0.0, 1.0, 0.0),
                                vec3(1.0, 1.0, 0.0), vec3(1.0, 0.0, 0.0));
  float x = t * 4.0;
  int i = min(int(x), 3);
  return mix(stops[i], stops[i + 1], x - float(i));
}

// Runs one filter of this family (or trilinear's cost model) and reports its cost and level.
vec4 runFilter(int filterId, vec2 uv, vec2 duvDx, vec2 duvDy, out int texels, out float lod) {
  texels = 0;
  lod = kNoLod;
  if (filterId == kFilterEwa && (kEmulation & kEmulateLavapipe) != 0) {
    return tf_ewa_lavapipe(sceneTexture, uv, duvDx, duvDy, kWrapMode, texels, lod);
  }
  float biasScale = exp2(pc.lodBias);
  vec2 dx = duvDx * biasScale;
  vec2 dy = duvDy * biasScale;
  if (filterId == kFilterRipmap) {
    vec2 level;
    vec4 c = tf_ripmap(ripmapAtlas, uv, dx, dy, pc.ripmapBase, kWrapMode, texels, level);
    lod = max(level.x, level.y);
    return c;
  }
  if (filterId == kFilterEwa) {
    return tf_ewa(sceneTexture, uv, dx, dy, pc.maxAniso, kWrapMode, texels, lod);
  }
  if (filterId == kFilterEwaApprox) {
    return tf_ewa_approx(sceneTexture, uv, dx, dy, pc.maxAniso, texels, lod);
  }
  if (filterId == kFilterStfBilinear || filterId == kFilterStfTrilinear) {
    return harnessStochastic(filterId, uv, harnessManualLod(duvDx, duvDy), texels, lod);
  }
  if (filterId == kFilterTrilinear) {
    lod = tf_lod(dx, dy, vec2(textureSize(sceneTexture, 0)));
    texels = harnessTrilinearTexels(lod, textureQueryLevels(sceneTexture));
    return vec4(0.0);
  }
  return vec4(1.0, 0.0, 1.0, 1.0);
}

void main() {
  vec2 uv = harnessUv();
  vec2 duvDx, duvDy;
  harnessDerivatives(uv, duvDx, duvDy); // uniform control flow: quad broadcasts

  int texels = 0;
  float lod = kNoLod;
  switch (kFilterId) {
  case kFilterRipmap:
  case kFilterEwa:
  case kFilterEwaApprox:
    outColor = runFilter(kFilterId, uv, duvDx, duvDy, texels, lod);
    break;
  case kFilterDebugCost:
    runFilter(pc.costFilter, uv, duvDx, duvDy, texels, lod);
    outColor = vec4(costColor(texels), 1.0);
    break;
  default:
    outColor = vec4(1.0, 0.0, 1.0, 1.0); // not a filter of this family
    break;
  }
  outStats = vec2(float(texels), lod);
}
