// texfilter/ripmap.glsl — ripmap sampling by hand: separate x and y levels for axis-aligned
// anisotropy, quadrilinear blending, read with texelFetch from the classic ripmap atlas.
//
// A ripmap stores every level (i, j) of size max(1, w >> i) x max(1, h >> j): the image
// downsampled i times along x and j times along y (4x the memory of the base image, against the
// mip chain's 4/3). A footprint that is long along u and short along v picks a coarse x level
// and a fine y level, so it does not overblur along v as an isotropic mip level would. It only
// helps axis-aligned anisotropy: a diagonal footprint falls back to the blur of its bounding box.
//
// use:
//   vec4 tf_ripmap(sampler2D atlas, vec2 uv, vec2 duv_dx, vec2 duv_dy, ivec2 base_size);
//   vec4 tf_ripmap(sampler2D atlas, vec2 uv, vec2 duv_dx, vec2 duv_dy, ivec2 base_size, int wrap);
//   vec4 tf_ripmap(sampler2D atlas, vec2 uv, vec2 duv_dx, vec2 duv_dy, ivec2 base_size, int wrap,
//                  out int texels, out vec2 level);   // texels weighed (4..16), the (x, y) level used
//   vec2  tf_ripmap_level(vec2 duv_dx, vec2 duv_dy, ivec2 base_size);   // the (x, y) level, clamped
//   ivec2 tf_ripmap_offset(ivec2 base_size, ivec2 ij);                  // atlas origin of level (i, j)
//   atlas:     the ripmap atlas (level 0 of a sampler2D; the sampler's filter does not matter;
//              sRGB bytes in a UNORM format need TF_RIPMAP_SRGB_BYTES, below)
//   uv:        normalized texture coordinates of the base image
//   duv_dx/dy: screen-space derivatives of uv (dFdx(uv), dFdy(uv))
//   base_size: size of level (0, 0) in texels (the image's size, not the atlas's)
//   wrap:      TF_WRAP_REPEAT (default), TF_WRAP_CLAMP or TF_WRAP_MIRROR (texfilter/bilinear.glsl)
//
// Atlas layout (the classic one): level (i, j) sits at
//   x = sum over i' < i of max(1, w >> i'),   y = sum over j' < j of max(1, h >> j'),
// computed here from base_size, in closed form: for i <= floor(log2 w) every term is w >> i', and
//   sum_{i' < i} (w >> i') = 2 (w - (w >> i)) - bitCount(w) + bitCount(w >> i)
// (from sum_{k >= 0} floor(w / 2^k) = 2w - popcount(w)). The atlas is
// (2w - bitCount(w)) x (2h - bitCount(h)) texels; x levels i = 0 .. floor(log2 w), likewise y.
//
// Formula:
//   extent along u: e_u = max(|du/dx|, |du/dy|) * w,  x level = clamp(log2 e_u, 0, last_x)
//   extent along v: e_v = max(|dv/dx|, |dv/dy|) * h,  y level = clamp(log2 e_v, 0, last_y)
//   result = sum over i in {floor(lx), floor(lx)+1}, j in {floor(ly), floor(ly)+1} of
//            wx(i) wy(j) bilinear_ij(uv),  wx = (1 - fract(lx), fract(lx)), wy likewise.
//   bilinear_ij wraps its four texel indices in the level's own size, then adds the level's atlas
//   origin, so a level never bleeds into its neighbours in the atlas. All 16 texels are fetched
//   (uniform control flow); the reported count is of those with non-zero weight: 4 when
//   magnifying or on exact levels, 8 when one axis is exact, 16 in general.
// Degenerate derivatives (0, NaN, Inf) give level 0 or the last level: always a finite colour.
//
// Options (#define before the #include):
//   TF_RIPMAP_SRGB_BYTES  a bool expression (default false; a specialization constant works): when
//                         true, the atlas holds sRGB-encoded bytes read through a UNORM format, and
//                         every texel is decoded with tf_srgb_to_linear (texfilter/srgb.glsl)
//                         before the blend. Same memory as an sRGB atlas; on lavapipe about 1.3x
//                         faster than the driver's sRGB texelFetch (see srgb.glsl). Leave it
//                         false for an sRGB-format atlas (the sampler decodes) or linear data.
//
// Paper: L. Williams, "Pyramidal Parametrics" (SIGGRAPH 1983) for the mip pyramid and its
// trilinear blend, applied per axis; the ripmap's limits (4x memory, axis-aligned footprints only)
// are discussed with the other anisotropic schemes in McCormack et al., "Feline: Fast Elliptical
// Lines for Anisotropic Texture Mapping" (SIGGRAPH 1999).
#ifndef TF_RIPMAP_GLSL
#define TF_RIPMAP_GLSL

#include "texfilter/bilinear.glsl" // tf_wrap_pair, TF_WRAP_*, tf_reduce_uv
#include "texfilter/srgb.glsl"     // tf_srgb_to_linear (TF_RIPMAP_SRGB_BYTES)

#ifndef TF_RIPMAP_SRGB_BYTES
#define TF_RIPMAP_SRGB_BYTES false
#endif

// Atlas origin along one axis of level i of a base size n (i in [0, floor(log2 n)], see the
// header): the sum of max(1, n >> i') over i' < i.
int tf_ripmap_origin(int n, int i) {
  return 2 * (n - (n >> i)) - bitCount(n) + bitCount(n >> i);
}

// Atlas origin of level (i, j); i and j must lie in [0, floor(log2 size)] (see the header).
ivec2 tf_ripmap_offset(ivec2 base_size, ivec2 ij) {
  ivec2 n = max(base_size, ivec2(1));
  return ivec2(tf_ripmap_origin(n.x, ij.x), tf_ripmap_origin(n.y, ij.y));
}

// The (x, y) ripmap level of a footprint: log2 of its texel extent along u and along v, clamped
// to [0, last level] per axis. NaN / Inf / 0 derivatives give a finite level.
vec2 tf_ripmap_level(vec2 duv_dx, vec2 duv_dy, ivec2 base_size) {
  ivec2 n = max(base_size, ivec2(1));
  vec2 last = vec2(findMSB(n));
  // Compute the footprint's texel extent along each axis
  vec2 extent = max(abs(duv_dx), abs(duv_dy)) * vec2(n);
  // log2 of the extent; the comparisons are false for NaN, so NaN becomes level 0
  vec2 level;
  level.x = extent.x > 1.0 ? log2(min(extent.x, 1e30)) : 0.0;
  level.y = extent.y > 1.0 ? log2(min(extent.y, 1e30)) : 0.0;
  return min(level, last);
}

// One axis of a level's bilinear footprint: the two wrapped atlas coordinates along that axis
// (the level's own size, plus the level's atlas origin) in xy and the lerp fraction in z.
// n: the base size along the axis, i: the level, c: uv along the axis (in [0, 1) for repeat).
vec3 tf_ripmap_axis(float c, int n, int i, int wrap) {
  int size = max(n >> i, 1);
  int origin = tf_ripmap_origin(n, i);
  float st = c * float(size) - 0.5;
  float fl = floor(st);
  int i0 = int(fl);
  ivec2 pair;
  if (wrap == TF_WRAP_REPEAT) // c is in [0, 1) here, so i0 is in [-1, size - 1]: no modulo needed
    pair = ivec2(i0 < 0 ? size - 1 : i0, i0 + 1 >= size ? 0 : i0 + 1);
  else
    pair = tf_wrap_pair(i0, size, wrap);
  return vec3(vec2(pair + origin), st - fl);
}

// One atlas texel in linear space (decoded here when the atlas holds sRGB bytes).
vec4 tf_ripmap_texel(sampler2D atlas, ivec2 p) {
  vec4 c = texelFetch(atlas, p, 0);
  return TF_RIPMAP_SRGB_BYTES ? tf_srgb_to_linear(c) : c;
}

// Bilinear filtering of one level from its two axes (tf_ripmap_axis): 4 texelFetch.
vec4 tf_ripmap_fetch(sampler2D atlas, vec3 ax, vec3 ay) {
  ivec2 x = ivec2(ax.xy), y = ivec2(ay.xy);
  vec4 t00 = tf_ripmap_texel(atlas, ivec2(x.x, y.x));
  vec4 t10 = tf_ripmap_texel(atlas, ivec2(x.y, y.x));
  vec4 t01 = tf_ripmap_texel(atlas, ivec2(x.x, y.y));
  vec4 t11 = tf_ripmap_texel(atlas, ivec2(x.y, y.y));
  return mix(mix(t00, t10, ax.z), mix(t01, t11, ax.z), ay.z);
}

vec4 tf_ripmap(sampler2D atlas, vec2 uv, vec2 duv_dx, vec2 duv_dy, ivec2 base_size, int wrap,
               out int texels, out vec2 level) {
  ivec2 n = max(base_size, ivec2(1));
  ivec2 last = findMSB(n);
  // Keep uv finite and small: NaN -> 0; repeat / mirror reduced by their period (exact in the
  // texel indices, and it keeps float precision for large uv); clamp needs no more than [-1, 2].
  uv = tf_reduce_uv(uv, wrap);

  // Choose the x level from the extent along u and the y level from the extent along v
  level = tf_ripmap_level(duv_dx, duv_dy, n);
  ivec2 i0 = ivec2(floor(level));
  vec2 f = level - vec2(i0);
  ivec2 i1 = min(i0 + 1, last);

  // Blend the four neighbouring levels (quadrilinear). Each axis's coordinates are shared by the
  // two levels that use it; all four fetched in uniform control flow (a zero weight adds nothing,
  // and only levels of non-zero weight are counted).
  vec3 x0 = tf_ripmap_axis(uv.x, n.x, i0.x, wrap), x1 = tf_ripmap_axis(uv.x, n.x, i1.x, wrap);
  vec3 y0 = tf_ripmap_axis(uv.y, n.y, i0.y, wrap), y1 = tf_ripmap_axis(uv.y, n.y, i1.y, wrap);
  vec4 w = vec4((1.0 - f.x) * (1.0 - f.y), f.x * (1.0 - f.y), (1.0 - f.x) * f.y, f.x * f.y);
  vec4 sum = w.x * tf_ripmap_fetch(atlas, x0, y0) + w.y * tf_ripmap_fetch(atlas, x1, y0) +
             w.z * tf_ripmap_fetch(atlas, x0, y1) + w.w * tf_ripmap_fetch(atlas, x1, y1);
  texels = 4 * ((w.x > 0.0 ? 1 : 0) + (w.y > 0.0 ? 1 : 0) + (w.z > 0.0 ? 1 : 0) + (w.w > 0.0 ? 1 : 0));
  return sum;
}

vec4 tf_ripmap(sampler2D atlas, vec2 uv, vec2 duv_dx, vec2 duv_dy, ivec2 base_size, int wrap) {
  int texels;
  vec2 level;
  return tf_ripmap(atlas, uv, duv_dx, duv_dy, base_size, wrap, texels, level);
}

vec4 tf_ripmap(sampler2D atlas, vec2 uv, vec2 duv_dx, vec2 duv_dy, ivec2 base_size) {
  return tf_ripmap(atlas, uv, duv_dx, duv_dy, base_size, TF_WRAP_REPEAT);
}

#endif
