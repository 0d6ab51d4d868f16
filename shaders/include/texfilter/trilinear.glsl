// texfilter/trilinear.glsl — minification with mipmaps by hand: manual LOD D (texfilter/lod.glsl),
// then mip-nearest (bilinear on the rounded level) or trilinear (bilinear on the two neighbouring
// levels, blended by the fraction of D). Two paths:
//   exact (texelFetch, wrap handled here: no sampler state involved, works on any sampler2D);
//   fast  (textureLod through the sampler bound to t: what a texture atlas or virtual texture
//          needs when the hardware's implicit LOD is wrong for it). The sampler must have LINEAR
//          min/mag filters; tf_trilinear_lod also needs mipmapMode LINEAR.
//
// use: vec4 tf_mip_nearest(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy [, int wrap])
// use: vec4 tf_mip_nearest_lambda(sampler2D t, vec2 uv, float lambda [, int wrap])
// use: vec4 tf_trilinear(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy [, int wrap])
// use: vec4 tf_trilinear_lambda(sampler2D t, vec2 uv, float lambda [, int wrap])
// use: vec4 tf_trilinear_lod(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy)    // 1 textureLod
// use: vec4 tf_trilinear_lod_lambda(sampler2D t, vec2 uv, float lambda)
// use: vec4 tf_trilinear_lod2(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy)   // 2 textureLod
// use: vec4 tf_trilinear_grad_lambda(sampler2D t, vec2 uv, float lambda)         // 1 textureGrad
// use: vec4 tf_trilinear_lod2_lambda(sampler2D t, vec2 uv, float lambda)
// use: int  tf_mip_level_nearest(float lambda, int level_count)
//
// duv_dx, duv_dy: uv derivatives per pixel (dFdx(uv), or tf_derivs_* of texfilter/lod.glsl).
// lambda: a level of detail relative to level 0 (tf_lod(...) plus any bias: tf_lod_bias_clamp).
// wrap: TF_WRAP_* of texfilter/bilinear.glsl (default TF_DEFAULT_WRAP).
//
// Formulas (Vulkan spec, "LOD Operation" and "Texel Filtering"; the lecture's mipmapping):
//   D = log2 L (tf_lod), q = textureQueryLevels(t) - 1.
//   magnification, D <= 0: bilinear on level 0.
//   mip-nearest: level d = ceil(D + 0.5) - 1 for D > 0.5 (the spec's nearest-level rounding,
//     round half down), 0 otherwise, clamped to q; bilinear on level d.
//   trilinear: d0 = floor(D), f = fract(D); d0 >= q: bilinear on q; otherwise
//     lerp(bilinear(d0), bilinear(d0 + 1), f).
//   trilinear-lod: textureLod(t, uv, D): the sampler blends the two levels itself (with its own
//     mip-fraction precision: at least mipmapPrecisionBits, 4 on lavapipe's advertised limits).
//   trilinear-grad: textureGrad(t, uv, (2^D / w, 0), (0, 2^D / h)): the manual D handed to the
//     sampler as an axis-aligned isotropic footprint of 2^D texels. For such a footprint every
//     rho the spec allows (from the largest component up to sqrt(2) times their sum, "Scale
//     Factor Operation") is 2^D, so any conformant sampler selects LOD D (within its log2
//     precision). Some implementations run explicit gradients faster than a per-pixel explicit
//     LOD (lavapipe: see the README's benchmark), others slower: measure on yours.
//   trilinear-lod2: lerp(textureLod(t, uv, d0), textureLod(t, uv, d0 + 1), f): two taps at integer
//     levels, so the blend weight is the exact fraction f whatever the sampler's precision.
//
// Options (#define before the #include):
//   TF_MIP_FRACTION_BITS  if > 0, the trilinear blend fraction f of the exact path is truncated to
//                         this many bits (tf_lod_quantize), to emulate a sampler: 8 matches
//                         lavapipe's 8-bit UNORM (AoS) path, 4 Vulkan's minimum
//                         mipmapPrecisionBits. Default 0: exact.
//   and those of texfilter/lod.glsl (TF_LAVAPIPE_LOD ...) and texfilter/bilinear.glsl.
#ifndef TF_TRILINEAR_GLSL
#define TF_TRILINEAR_GLSL

#include "texfilter/lod.glsl"
#include "texfilter/bilinear.glsl"

#ifndef TF_MIP_FRACTION_BITS
#define TF_MIP_FRACTION_BITS 0
#endif

/// Spec nearest-level rounding: 0 for lambda <= 0.5, else ceil(lambda + 0.5) - 1, clamped to
/// level_count - 1.
int tf_mip_level_nearest(float lambda, int level_count) {
  int q = max(level_count - 1, 0);
  if (!(lambda > 0.5)) return 0; // also catches NaN
  float d = ceil(min(lambda, float(q)) + 0.5) - 1.0;
  return clamp(int(d), 0, q);
}

/// Mip-nearest (GL's LINEAR_MIPMAP_NEAREST): bilinear on the level nearest to lambda. 4 texels.
vec4 tf_mip_nearest_lambda(sampler2D t, vec2 uv, float lambda, int wrap) {
  return tf_bilinear(t, uv, tf_mip_level_nearest(lambda, textureQueryLevels(t)), wrap);
}

vec4 tf_mip_nearest_lambda(sampler2D t, vec2 uv, float lambda) {
  return tf_mip_nearest_lambda(t, uv, lambda, TF_DEFAULT_WRAP);
}

/// Mip-nearest with D = tf_lod(duv_dx, duv_dy, level-0 size).
vec4 tf_mip_nearest(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, int wrap) {
  return tf_mip_nearest_lambda(t, uv, tf_lod(duv_dx, duv_dy, vec2(textureSize(t, 0))), wrap);
}

vec4 tf_mip_nearest(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy) {
  return tf_mip_nearest(t, uv, duv_dx, duv_dy, TF_DEFAULT_WRAP);
}

/// Trilinear on the exact path: bilinear (texelFetch) on floor(lambda) and floor(lambda) + 1,
/// lerped by fract(lambda); lambda <= 0 -> bilinear level 0; clamped at the last level.
/// Reads 8 texels (4 when magnified, at the last level or when the fraction is 0).
vec4 tf_trilinear_lambda(sampler2D t, vec2 uv, float lambda, int wrap) {
  int q = textureQueryLevels(t) - 1;
  if (!(lambda > 0.0)) return tf_bilinear(t, uv, 0, wrap); // magnification (and NaN)
  float l = tf_lod_quantize(min(lambda, float(q)), TF_MIP_FRACTION_BITS);
  float d0 = floor(l);
  float f = l - d0;
  int level0 = int(d0);
  if (level0 >= q) return tf_bilinear(t, uv, q, wrap);
  vec4 c0 = tf_bilinear(t, uv, level0, wrap);
  if (f <= 0.0) return c0;
  vec4 c1 = tf_bilinear(t, uv, level0 + 1, wrap);
  return mix(c0, c1, f);
}

vec4 tf_trilinear_lambda(sampler2D t, vec2 uv, float lambda) {
  return tf_trilinear_lambda(t, uv, lambda, TF_DEFAULT_WRAP);
}

/// Trilinear with D = tf_lod(duv_dx, duv_dy, level-0 size) on the exact path.
vec4 tf_trilinear(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, int wrap) {
  return tf_trilinear_lambda(t, uv, tf_lod(duv_dx, duv_dy, vec2(textureSize(t, 0))), wrap);
}

vec4 tf_trilinear(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy) {
  return tf_trilinear(t, uv, duv_dx, duv_dy, TF_DEFAULT_WRAP);
}

/// The fast path: one textureLod at lambda; the sampler (LINEAR, mipmapMode LINEAR) does the
/// bilinear taps and the level blend, and applies its wrap mode. 1 sample instruction.
vec4 tf_trilinear_lod_lambda(sampler2D t, vec2 uv, float lambda) {
  return textureLod(t, uv, lambda);
}

/// The fast path through textureGrad: the sampler filters at LOD lambda, given as an isotropic
/// axis-aligned footprint of 2^lambda texels (see the header). Use with anisotropy off.
vec4 tf_trilinear_grad_lambda(sampler2D t, vec2 uv, float lambda) {
  vec2 footprint = exp2(clamp(lambda, -32.0, 32.0)) / vec2(textureSize(t, 0));
  return textureGrad(t, uv, vec2(footprint.x, 0.0), vec2(0.0, footprint.y));
}

/// The fast path with D = tf_lod(duv_dx, duv_dy, level-0 size).
vec4 tf_trilinear_lod(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy) {
  return tf_trilinear_lod_lambda(t, uv, tf_lod(duv_dx, duv_dy, vec2(textureSize(t, 0))));
}

/// The fast path with an exact blend: two textureLod taps at the integer levels floor(lambda) and
/// floor(lambda) + 1 (the sampler's LINEAR filter does the bilinear), lerped by fract(lambda) in
/// the shader, so the sampler's mip-fraction precision does not matter (mipmapMode may be NEAREST
/// or LINEAR). 2 sample instructions (1 when magnified or at the last level).
vec4 tf_trilinear_lod2_lambda(sampler2D t, vec2 uv, float lambda) {
  float q = float(textureQueryLevels(t) - 1);
  if (!(lambda > 0.0)) return textureLod(t, uv, 0.0);
  float l = min(lambda, q);
  float d0 = floor(l);
  float f = l - d0;
  if (d0 >= q) return textureLod(t, uv, q);
  return mix(textureLod(t, uv, d0), textureLod(t, uv, d0 + 1.0), f);
}

/// The two-tap fast path with D = tf_lod(duv_dx, duv_dy, level-0 size).
vec4 tf_trilinear_lod2(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy) {
  return tf_trilinear_lod2_lambda(t, uv, tf_lod(duv_dx, duv_dy, vec2(textureSize(t, 0))));
}

#endif // TF_TRILINEAR_GLSL
