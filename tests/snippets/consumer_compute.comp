#version 460
// A compute-shader user (no derivatives in this stage): lod.glsl's tf_derivs_* are macros, so
// including it needs no option; the uv derivatives come from the shader's own pixel mapping.
// Every snippet that takes explicit derivatives works here: lod, bilinear, trilinear (exact and
// textureLod / textureGrad paths), ewa, ewa_approx, ripmap, barycentric, srgb. The extension is
// for the _options variant's TF_EWA_APPROX_SUBGROUP_LOOP (enabling it costs nothing otherwise).
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "texfilter/lod.glsl"
#include "texfilter/trilinear.glsl"
#include "texfilter/ewa.glsl"
#include "texfilter/ewa_approx.glsl"
#include "texfilter/ripmap.glsl"
#include "texfilter/barycentric.glsl"
#include "texfilter/srgb.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform sampler2D tex;
layout(set = 0, binding = 1) uniform sampler2D atlas;
layout(set = 0, binding = 2, rgba16f) uniform writeonly image2D outImage;
layout(push_constant) uniform Push { vec2 uvOrigin, duvDx, duvDy; ivec2 ripmapBase; } pc;

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(outImage)))) return;
  vec2 uv = pc.uvOrigin + (float(p.x) + 0.5) * pc.duvDx + (float(p.y) + 0.5) * pc.duvDy;
  vec2 dx = pc.duvDx, dy = pc.duvDy, size = vec2(textureSize(tex, 0));
  float lambda = tf_lod(dx, dy, size) + tf_lod_aniso(dx, dy, size, 16.0);
  int texels;
  float lod;
  vec2 level;
  vec4 c = tf_bilinear(tex, uv, 0) + tf_nearest(tex, uv, 1, TF_WRAP_CLAMP)
         + tf_trilinear(tex, uv, dx, dy) + tf_trilinear_lambda(tex, uv, lambda, TF_WRAP_MIRROR)
         + tf_mip_nearest(tex, uv, dx, dy) + tf_trilinear_lod(tex, uv, dx, dy)
         + tf_trilinear_lod2(tex, uv, dx, dy) + tf_trilinear_grad_lambda(tex, uv, lambda)
         + tf_ewa(tex, uv, dx, dy, 16.0) + tf_ewa(tex, uv, dx, dy, 8.0, TF_WRAP_CLAMP, texels, lod)
         + tf_ewa_lavapipe(tex, uv, dx, dy)
         + tf_ewa_approx(tex, uv, dx, dy, 16.0)
         + tf_ripmap(atlas, uv, dx, dy, pc.ripmapBase, TF_WRAP_REPEAT, texels, level)
         + tf_srgb_to_linear(texelFetch(atlas, p, 0)) + vec4(tf_srgb_to_linear(vec3(0.5)), 0.0);
  vec3 w = tf_barycentric(uv, vec2(0.0), vec2(1.0, 0.0), vec2(0.0, 1.0));
  imageStore(outImage, p, c + vec4(w, lod + float(texels) + level.x));
}
