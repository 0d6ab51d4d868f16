#version 460
// hardware.frag — the hw-* filters: one texture() call through the sampler the host configured
// (filter modes, mipmap mode, anisotropy, lod bias and max LOD come from VkSamplerCreateInfo).
#extension GL_GOOGLE_include_directive : require
#include "harness.glsl"

void main() {
  vec2 uv = harnessUv();
  outColor = texture(sceneTexture, uv);
  // Report the LOD the implementation computed (before bias/clamp) and 0 texels: the sampler's
  // reads are not visible to the shader (compare counts texels of the manual filters only).
  outStats = vec2(0.0, textureQueryLod(sceneTexture, uv).y);
}
