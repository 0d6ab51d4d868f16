#version 460
// supersample.frag — the ground truth, two ways; both evaluate level 0 with bilinear
// reconstruction at each sample's exact uv, at the sample positions of shared.h's
// tf_truthOffset, weighted by the pixel filter (tf_truthWeight).
//
// supersample (kFilterSupersample): one sample per pass. The host draws spp x spp passes, each
// with the projection shifted so that the pixel centres land on that pass's sample positions
// (the accumulation-buffer method: Haeberli & Akeley 1990, "The Accumulation Buffer: Hardware
// Support for High-Quality Rendering", section 4), a depth-only draw first, then this shader's
// colour added with the pass's weight (blend constants) where the depth is equal: each sample
// sees the surface that is really there, or the background, so silhouettes, overlaps and the
// quad diagonal are exact. The sample's uv is the perspective-correct interpolation at the
// shifted pixel centre.
//
// supersample-single (kFilterSupersampleSingle): the one-pass truth it replaced, kept to measure
// it (tests/render/truth-edges). Each fragment loops over the samples itself and evaluates them
// on its own triangle's plane, from perspective-correct barycentrics (clipToBarycentric): exact
// inside a triangle, but past its edges it extends the triangle's plane (wrong at silhouettes,
// where meshes meet or overlap, and where the uv mapping changes), and a pixel whose centre no
// triangle covers is the background.
#extension GL_GOOGLE_include_directive : require
#include "harness.glsl"
#include "texfilter/barycentric.glsl"

// Perspective-correct barycentrics of an NDC point from the triangle's clip-space (x, y, w), in
// 2D homogeneous coordinates (Olano & Greer 1997, "Triangle Scan Conversion using 2D Homogeneous
// Coordinates"): with M = [x; y; w] of the three vertices as columns, lambda ~ M^-1 (px, py, 1).
// Unlike projecting the vertices to the screen first, this holds when a vertex lies behind the
// eye (w < 0), as the ground plane's far-behind corners do. Returns the inverse's rows.
mat3 clipToBarycentric(vec4 c0, vec4 c1, vec4 c2) {
  mat3 m = mat3(vec3(c0.x, c0.y, c0.w), vec3(c1.x, c1.y, c1.w), vec3(c2.x, c2.y, c2.w));
  return inverse(m);
}

void supersampleSingle() {
  uint base = vTriangle * 3u;
  vec4 c0 = pc.viewProj * vec4(sceneVertices[base + 0u].position, 1.0);
  vec4 c1 = pc.viewProj * vec4(sceneVertices[base + 1u].position, 1.0);
  vec4 c2 = pc.viewProj * vec4(sceneVertices[base + 2u].position, 1.0);
  vec2 uv0 = sceneVertices[base + 0u].uv, uv1 = sceneVertices[base + 1u].uv, uv2 = sceneVertices[base + 2u].uv;
  mat3 toBary = clipToBarycentric(c0, c1, c2);

  int n = max(pc.spp, 1);
  vec2 centre = floor(gl_FragCoord.xy) + 0.5;
  vec4 sum = vec4(0.0);
  float count = 0.0; // sum of weights
  float samples = 0.0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      vec2 offset = tf_truthOffset(i, j, n, pc.pixelFilter);
      float weight = tf_truthWeight(offset, pc.pixelFilter);
      if (!(weight > 0.0)) continue;
      vec2 ndc = (centre + offset) / pc.viewport * 2.0 - 1.0;
      vec3 lambda = toBary * vec3(ndc, 1.0);
      float total = lambda.x + lambda.y + lambda.z;
      // A sample whose ray misses the triangle's plane in front of the eye has no texture here.
      if (!(total > 0.0)) continue;
      vec2 uv = tf_interpolate(lambda / total, uv0, uv1, uv2);
      sum += weight * textureLod(sceneTexture, uv, 0.0);
      count += weight;
      samples += 1.0;
    }
  }
  outColor = count > 0.0 ? sum / count : textureLod(sceneTexture, vUv, 0.0);
  outStats = vec2(samples * 4.0, kNoLod); // bilinear taps: 4 texels each
}

void main() {
  if (kFilterId == kFilterSupersampleSingle) {
    supersampleSingle();
    return;
  }
  // One sample of the accumulation, added by the blend times the pass's weight (colour and stats
  // alike): stats x = 4 texels (one bilinear tap) x spp^2 samples x the weighted fraction of
  // samples that saw geometry (with the box, the texels read); y stays the clear's kNoLod.
  outColor = textureLod(sceneTexture, vUv, 0.0);
  outStats = vec2(4.0 * float(pc.spp * pc.spp), 0.0);
}
