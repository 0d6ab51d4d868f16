// texfilter/barycentric.glsl: barycentric coordinates, perspective-correct interpolation.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the texfilter authors; the licence text: texfilter's LICENSE file.
//
// What the rasterizer does for a plain `in` varying, done by hand: for vertex pulling,
// visibility buffers, ray hits or a custom rasterizer.
//
// use: vec3 tf_barycentric(vec2 p, vec2 a, vec2 b, vec2 c)                 // (alpha, beta, gamma)
// use: float tf_signed_area(vec2 a, vec2 b, vec2 c)                        // > 0 counter-clockwise
// use: vec3 tf_perspective_weights(vec3 screen_bary, vec3 inv_w)
// use: T tf_interpolate(vec3 weights, T va, T vb, T vc)              // T: float, vec2, vec3, vec4
// use: T tf_interpolate_perspective(vec3 screen_bary, vec3 inv_w, T va, T vb, T vc)
//            // T: float, vec2, vec3, vec4
//
// inv_w: the vertices' 1 / w (clip w). A degenerate triangle (|2A| <= TF_BARY_EPSILON times
// the longest edge squared, or not finite) gives the centroid (1/3, 1/3, 1/3);
// tf_perspective_weights returns screen_bary when sum(bary_i / w_i) is 0 or not finite.
//
// options (#define before the first texfilter #include):
//   TF_BARY_EPSILON = 1e-7    relative area below which a triangle is degenerate
//
// formula: A(a, b, c) = ((b - a) x (c - a)) / 2; alpha = A(p, b, c) / A(a, b, c),
//   beta = A(a, p, c) / A(a, b, c), gamma = 1 - alpha - beta. Perspective-correct:
//   weight_i = (bary_i / w_i) / sum_j(bary_j / w_j), f = sum_i weight_i f_i (interpolating with
//   the screen-space bary directly is the affine error).
//
// requires: GLSL 130, GLSL ES 300 (isinf)
//
// cite: Vulkan spec, "Basic Polygon Rasterization"; the lecture's barycentric interpolation.
//   More: docs/snippets.md.
#ifndef TF_BARYCENTRIC_GLSL
#define TF_BARYCENTRIC_GLSL

#ifndef TF_BARY_EPSILON
#define TF_BARY_EPSILON 1e-7
#endif

/// Signed area of triangle (a, b, c): positive when counter-clockwise (y up).
float tf_signed_area(vec2 a, vec2 b, vec2 c) {
  vec2 e1 = b - a;
  vec2 e2 = c - a;
  return 0.5 * (e1.x * e2.y - e2.x * e1.y);
}

/// Barycentric coordinates (alpha, beta, gamma) of p in triangle (a, b, c), closed form from
/// signed areas; p outside the triangle gives negative components. Degenerate triangle:
/// (1/3, 1/3, 1/3).
vec3 tf_barycentric(vec2 p, vec2 a, vec2 b, vec2 c) {
  float area = tf_signed_area(a, b, c);
  vec2 e1 = b - a;
  vec2 e2 = c - a;
  vec2 e3 = c - b;
  float scale = max(max(dot(e1, e1), dot(e2, e2)), dot(e3, e3));
  // Degenerate (or NaN) triangle: the comparison is false for NaN too.
  if (!(abs(2.0 * area) > TF_BARY_EPSILON * scale)) return vec3(1.0 / 3.0);
  float alpha = tf_signed_area(p, b, c) / area;
  float beta = tf_signed_area(a, p, c) / area;
  return vec3(alpha, beta, 1.0 - alpha - beta);
}

/// Perspective-correct weights from screen-space barycentrics and the vertices' 1/w (clip w):
/// bary_i * inv_w_i / sum_j(bary_j * inv_w_j).
vec3 tf_perspective_weights(vec3 screen_bary, vec3 inv_w) {
  vec3 v = screen_bary * inv_w;
  float s = v.x + v.y + v.z;
  if (!(abs(s) > 0.0) || isinf(s)) return screen_bary;
  return v / s;
}

/// weights.x * va + weights.y * vb + weights.z * vc.
float tf_interpolate(vec3 weights, float va, float vb, float vc) {
  return weights.x * va + weights.y * vb + weights.z * vc;
}
vec2 tf_interpolate(vec3 weights, vec2 va, vec2 vb, vec2 vc) {
  return weights.x * va + weights.y * vb + weights.z * vc;
}
vec3 tf_interpolate(vec3 weights, vec3 va, vec3 vb, vec3 vc) {
  return weights.x * va + weights.y * vb + weights.z * vc;
}
vec4 tf_interpolate(vec3 weights, vec4 va, vec4 vb, vec4 vc) {
  return weights.x * va + weights.y * vb + weights.z * vc;
}

/// Perspective-correct interpolation of a vertex attribute from screen-space barycentrics and the
/// vertices' 1/w.
float tf_interpolate_perspective(vec3 screen_bary, vec3 inv_w, float va, float vb, float vc) {
  return tf_interpolate(tf_perspective_weights(screen_bary, inv_w), va, vb, vc);
}
vec2 tf_interpolate_perspective(vec3 screen_bary, vec3 inv_w, vec2 va, vec2 vb, vec2 vc) {
  return tf_interpolate(tf_perspective_weights(screen_bary, inv_w), va, vb, vc);
}
vec3 tf_interpolate_perspective(vec3 screen_bary, vec3 inv_w, vec3 va, vec3 vb, vec3 vc) {
  return tf_interpolate(tf_perspective_weights(screen_bary, inv_w), va, vb, vc);
}
vec4 tf_interpolate_perspective(vec3 screen_bary, vec3 inv_w, vec4 va, vec4 vb, vec4 vc) {
  return tf_interpolate(tf_perspective_weights(screen_bary, inv_w), va, vb, vc);
}

#endif // TF_BARYCENTRIC_GLSL
