// texfilter/srgb.glsl — sRGB-encoded values to linear, in the shader: for texels read from a
// UNORM view (or format) that holds sRGB-encoded bytes, so a manual filter can blend them in
// linear space as the sampler of an sRGB format would (Vulkan spec: sRGB decode happens before
// filtering).
//
// use: vec3 tf_srgb_to_linear(vec3 c)   // c in [0, 1]: the sRGB code / 255 of a UNORM8 read
// use: vec4 tf_srgb_to_linear(vec4 c)   // rgb decoded, alpha (linear in sRGB formats) unchanged
//
// Formula: the sRGB EOTF (IEC 61966-2-1; Khronos Data Format Specification, "sRGB EOTF"):
//   linear = c / 12.92                      for c <= 0.04045
//   linear = ((c + 0.055) / 1.055)^2.4      otherwise.
// The power segment is a degree-6 minimax polynomial in Horner form (tools/fit-srgb.py fits it):
// at most 5.7e-6 off the curve on [0.04045, 1] and on every 8-bit code, about 1/50 of the
// smallest step between two codes there. lavapipe's own sRGB decode is up to 2.3e-4 off
// (docs/testing.md), so this is the more accurate of the two; it costs 7 multiply-adds and a
// select per channel.
//
// Why a shader decode: on lavapipe (Mesa 22.3) a texelFetch from an sRGB format spends most of
// its time in the driver's decode; reading the same bytes through a UNORM format and decoding
// here made the ripmap (16 texelFetch per pixel) about 1.3x faster. On GPUs the sampler's decode
// is free, so there the sRGB format is the simpler choice; both give the same linear values.
#ifndef TF_SRGB_GLSL
#define TF_SRGB_GLSL

/// The sRGB EOTF per channel (see the header): exact linear segment, polynomial power segment.
vec3 tf_srgb_to_linear(vec3 c) {
  vec3 p = -0.0556247594 * c + 0.229899776;
  p = p * c - 0.438630503;
  p = p * c + 0.71951475;
  p = p * c + 0.510679077;
  p = p * c + 0.0332464766;
  p = p * c + 0.000909557775;
  return mix(c * (1.0 / 12.92), p, greaterThan(c, vec3(0.04045)));
}

vec4 tf_srgb_to_linear(vec4 c) {
  return vec4(tf_srgb_to_linear(c.rgb), c.a);
}

#endif // TF_SRGB_GLSL
