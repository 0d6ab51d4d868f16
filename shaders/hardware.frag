#version 460
// hardware.frag — the hw-* filters: one texture() call through the sampler the host configured
// (filter modes, mipmap mode, anisotropy, lod bias and max LOD come from VkSamplerCreateInfo).
// hw-trilinear-lod (kFilterHardwareLod) asks the sampler for the LOD it would use
// (textureQueryLod) and passes it back through textureLod: the same image as hw-trilinear, but
// through the explicit-LOD path, so its draw time is what any per-pixel LOD computed in the shader
// (trilinear-lod, ewa-approx's probes) pays on this device before computing anything.
#extension GL_GOOGLE_include_directive : require
#include "harness.glsl"

void main() {
  vec2 uv = harnessUv();
  // The LOD the implementation computed (lambda': with the sampler's bias, before the clamp),
  // reported in outStats with 0 texels: the sampler's reads are not visible to the shader (compare
  // counts texels of the manual filters only).
  float lod = textureQueryLod(sceneTexture, uv).y;
  if (kFilterId == kFilterHardwareLod) {
    // textureLod adds the sampler's mipLodBias (= pc.lodBias for hw-*) once more, so take it off:
    // then the image equals hw-trilinear's at any --lod-bias (tested on lavapipe at -2, 0, 1.5).
    outColor = textureLod(sceneTexture, uv, lod - pc.lodBias);
  } else {
    outColor = texture(sceneTexture, uv);
  }
  outStats = vec2(0.0, lod);
}
