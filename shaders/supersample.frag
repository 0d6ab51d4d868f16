#version 460
// supersample.frag — the ground truth. N x N stratified (jittered) samples per pixel, box pixel
// filter by default (--pixel-filter gaussian: gaussianWeight below); each sample evaluates level 0 with bilinear reconstruction at the exact uv of its own
// sub-pixel position. That uv comes from perspective-correct barycentrics of this pixel's triangle
// at the sample, not from uv + derivatives * offset, so it stays exact toward the horizon.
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

// Small integer hash (Jarzynski & Olano 2020, "Hash Functions for GPU Rendering": pcg) for
// deterministic jitter inside each stratum.
uint pcgHash(uint v) {
  uint state = v * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

vec2 jitter(uvec2 pixel, uint sampleIndex) {
  uint h = pcgHash(pixel.x + pcgHash(pixel.y + pcgHash(sampleIndex)));
  return vec2(float(h & 0xffffu), float(h >> 16u)) / 65536.0;
}

// The Gaussian pixel filter (pbrt's form): exp(-d^2 / (2 sigma^2)) minus its value at the
// radius, so it falls to 0 there; sigma 0.5 px, radius 1.5 px. Samples beyond the pixel's own
// square use the same triangle's plane (exact for planes and quads; slightly off at silhouettes).
// kGaussianSigma, kGaussianRadius: shared.h (host/core/pixel_filter.h derives EWA's radius from them).
float gaussianWeight(float d) {
  float k = -0.5 / (kGaussianSigma * kGaussianSigma);
  return max(exp(k * d * d) - exp(k * kGaussianRadius * kGaussianRadius), 0.0);
}

void main() {
  uint base = vTriangle * 3u;
  vec4 c0 = pc.viewProj * vec4(sceneVertices[base + 0u].position, 1.0);
  vec4 c1 = pc.viewProj * vec4(sceneVertices[base + 1u].position, 1.0);
  vec4 c2 = pc.viewProj * vec4(sceneVertices[base + 2u].position, 1.0);
  vec2 uv0 = sceneVertices[base + 0u].uv, uv1 = sceneVertices[base + 1u].uv, uv2 = sceneVertices[base + 2u].uv;
  mat3 toBary = clipToBarycentric(c0, c1, c2);

  int n = max(pc.spp, 1);
  // The strata tile the filter's support: the pixel's square for the box, the square of radius
  // 1.5 px around the pixel centre for the Gaussian (whose weight is 0 beyond that radius).
  bool gaussian = pc.pixelFilter == kPixelFilterGaussian;
  float radius = gaussian ? kGaussianRadius : 0.5;
  vec2 pixelOrigin = floor(gl_FragCoord.xy);
  vec2 centre = pixelOrigin + 0.5;
  uvec2 pixel = uvec2(pixelOrigin);
  vec4 sum = vec4(0.0);
  float count = 0.0; // sum of weights
  float samples = 0.0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      vec2 offset = ((vec2(i, j) + jitter(pixel, uint(j * n + i))) / float(n) * 2.0 - 1.0) * radius;
      float weight = gaussian ? gaussianWeight(length(offset)) : 1.0;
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
