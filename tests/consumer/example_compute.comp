#version 460
#extension GL_GOOGLE_include_directive : require
#include "texfilter/ewa.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform sampler2D src;                  // with its mip chain
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2D dst;
// An affine resample: dst pixel centre p maps to src uv = origin + p.x * axis_x + p.y * axis_y
// (any scale, rotation or shear: a thumbnail, a rotated copy, a decal).
layout(push_constant) uniform Map { vec2 origin, axis_x, axis_y; } map;

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(dst)))) return;
  vec2 centre = vec2(p) + 0.5;
  vec2 uv = map.origin + centre.x * map.axis_x + centre.y * map.axis_y;
  // Compute has no dFdx: the derivatives are the map's own, d uv / dx = axis_x, d uv / dy = axis_y.
  imageStore(dst, p, tf_ewa(src, uv, map.axis_x, map.axis_y, 16.0, TF_WRAP_CLAMP));
}
