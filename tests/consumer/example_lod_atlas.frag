#version 460
#extension GL_GOOGLE_include_directive : require
#include "texfilter/lod.glsl"

layout(set = 0, binding = 0) uniform sampler2D atlas;   // LINEAR / LINEAR / mipmap LINEAR sampler
layout(push_constant) uniform Tile { vec2 origin, size; float max_lod; } tile; // tile in atlas uv
layout(location = 0) in vec2 uv;                          // uv inside the tile, repeating
layout(location = 0) out vec4 color;

void main() {
  // The LOD from the continuous uv: fract() below would make the hardware's implicit LOD jump to
  // the coarsest level along every tile seam. Clamp to the tile's own mips (no bleeding).
  float lambda = tf_lod(dFdx(uv) * tile.size, dFdy(uv) * tile.size, vec2(textureSize(atlas, 0)));
  lambda = tf_lod_bias_clamp(lambda, 0.0, 0.0, tile.max_lod);
  color = textureLod(atlas, tile.origin + fract(uv) * tile.size, lambda);
}
