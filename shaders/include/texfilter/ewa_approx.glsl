// texfilter/ewa_approx.glsl — approximate EWA: a few trilinear probes (textureLod, the fast
// path) along the major axis of the footprint's ellipse, with Gaussian weights.
//
// Instead of reading every texel in the ellipse (texfilter/ewa.glsl), place N isotropic
// trilinear probes on the major axis, each covering a disc of the (clamped) minor axis's size,
// and weigh them by a Gaussian of their distance from the centre along the axis. Cost: N
// hardware trilinear lookups (8 texels each, 4 when magnifying).
//
// use:
//   vec4 tf_ewa_approx(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, float max_aniso);
//   vec4 tf_ewa_approx(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, float max_aniso,
//                      out int texels, out float lod);   // texels read (N x 8 or N x 4), level
//   t:         a texture whose sampler does trilinear filtering (LINEAR / LINEAR / mipmap LINEAR,
//              no anisotropy); the sampler's address mode is the wrap mode
//   duv_dx/dy: screen-space derivatives of uv;  max_aniso: the largest major/minor ratio (>= 1)
//
// Options (#define before the #include):
//   TF_EWA_APPROX_MAX_PROBES  cap on N                                          (default 8)
//   TF_EWA_APPROX_ALPHA       Gaussian falloff along the axis, exp(-alpha s^2)  (default 2.0)
//   TF_EWA_APPROX_SUBGROUP_LOOP  run the probe loop to the subgroup's largest N (needs
//                             GL_KHR_shader_subgroup_arithmetic, enabled here when defined), so
//                             the lookups stay in uniform control flow. Implementations that
//                             sample per lane inside divergent loops gain: lavapipe 22.3 runs a
//                             one-probe footprint 2.6x faster (72 -> 28 ms, plane 1280x720,
//                             max_aniso 1); GPUs mostly do not need it. The reported texel count
//                             stays the lane's own N x 8.                        (default off)
//   (and those of texfilter/ewa.glsl, whose axis helpers this file uses: TF_EWA_RADIUS, the
//   footprint's screen-space radius, scales the ellipse the probes are placed on)
//
// Formula: axes (major, minor) of the footprint's ellipse in texels (texfilter/ewa.glsl,
// tf_ewa_axes: eigenvalues of J J^T), minor widened to major / max_aniso (eccentricity clamp);
//   N = clamp(ceil(major / minor - 1e-3), 1, TF_EWA_APPROX_MAX_PROBES)   (one probe per
//       minor-axis diameter along the major axis; the 1e-3 tolerance keeps a ratio that rounding
//       left just above an integer, such as the clamp's major / (major / max_aniso), at that
//       integer instead of one probe more, so ratios up to m + 1e-3 take m probes; no rounding to
//       odd or even: the probes sit at the centres of N equal cells of the major axis, symmetric
//       about uv for either parity)
//   probe radius r = major / N  (= minor unless the cap on N binds, then larger: Feline)
//   lod = log2(r)               (Feline: the level of the probes' isotropic footprint)
//   probe k = 0 .. N-1 at s_k = (2k + 1 - N) / N along the major semi-axis, in [-1 + 1/N, 1 - 1/N]
//   weight w_k = exp(-alpha s_k^2) (the EWA Gaussian restricted to the axis), normalised.
//
// Papers: J. McCormack, R. Perry, K. Farkas, N. Jouppi, "Feline: Fast Elliptical Lines for
// Anisotropic Texture Mapping" (SIGGRAPH 1999): probes along the major axis, N from the
// eccentricity, level from major / N, Gaussian probe weights; P. Mavridis and G. Papaioannou,
// "High Quality Elliptical Texture Filtering on GPU" (I3D 2011): the same on the GPU with
// hardware trilinear probes, as an approximation of EWA (Heckbert 1989).
#ifndef TF_EWA_APPROX_GLSL
#define TF_EWA_APPROX_GLSL

#include "texfilter/ewa.glsl"
#ifdef TF_EWA_APPROX_SUBGROUP_LOOP
#extension GL_KHR_shader_subgroup_arithmetic : require
#endif

#ifndef TF_EWA_APPROX_MAX_PROBES
#define TF_EWA_APPROX_MAX_PROBES 8
#endif
#ifndef TF_EWA_APPROX_ALPHA
#define TF_EWA_APPROX_ALPHA 2.0
#endif

vec4 tf_ewa_approx(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, float max_aniso,
                   out int texels, out float lod) {
  uv = tf_finite_clamp(uv, 16384.0); // texfilter/bilinear.glsl (through texfilter/ewa.glsl)
  // Convert the derivatives to texels of level 0
  vec2 base = vec2(textureSize(t, 0));
  vec2 jx = duv_dx * (base * float(TF_EWA_RADIUS)); // the footprint radius of texfilter/ewa.glsl
  vec2 jy = duv_dy * (base * float(TF_EWA_RADIUS));
  tf_ewa_sanitize(jx, jy);

  // Compute EWA ellipse axes
  vec4 axes = tf_ewa_axes(jx, jy);
  // Clamp ellipse eccentricity
  axes = tf_ewa_clamp(axes, max_aniso);
  float major = axes.z;
  float minor = axes.w;

  // Number of probes from the clamped eccentricity, capped
  float ratio = minor > 0.0 ? major / minor : 1.0;
  int n = clamp(int(ceil(ratio - 1e-3)), 1, TF_EWA_APPROX_MAX_PROBES);
  // Level of each probe: its radius major / N (Feline), never below the minor axis
  float radius = max(major / float(n), minor);
  lod = radius > 0.0 ? log2(radius) : -16.0;

  // Probes along the major axis with Gaussian weights
  vec2 axis = axes.xy * major / base; // major semi-axis vector in uv
  vec4 sum = vec4(0.0);
  float wsum = 0.0;
#ifdef TF_EWA_APPROX_SUBGROUP_LOOP
  // A loop bound uniform over the subgroup: every lane stays active in the loop, so the texture
  // lookups run in uniform control flow; lanes past their own n add zero-weight probes at the
  // centre (s = 0): no fetch far outside the lane's own footprint, whose Inf in a float texture
  // would make 0 * Inf = NaN.
  int rounds = subgroupMax(n);
#else
  int rounds = n;
#endif
  for (int k = 0; k < rounds; ++k) {
    float s = k < n ? float(2 * k + 1 - n) / float(n) : 0.0;
    float w = k < n ? exp(-float(TF_EWA_APPROX_ALPHA) * s * s) : 0.0;
    sum += w * textureLod(t, uv + s * axis, lod);
    wsum += w;
  }
  texels = n * (lod > 0.0 ? 8 : 4);
  return sum / wsum;
}

vec4 tf_ewa_approx(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, float max_aniso) {
  int texels;
  float lod;
  return tf_ewa_approx(t, uv, duv_dx, duv_dy, max_aniso, texels, lod);
}

#endif
