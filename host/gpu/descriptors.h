// descriptors.h — inside the gpu layer: the renderer's descriptor set layout, pool and sets (one
// set per filter and texture) and the samplers they hold (one per SamplerKey, built on first use).
#pragma once

#include "gpu/render.h"

/// The set layout (shared.h bindings), a pool with one set per filter and texture, the ripmap's
/// sampler and the summed-area tables'. Needs renderer.textures' count.
void createDescriptors(Renderer& renderer);

/// This filter's descriptor set for texture `texture` (an index into renderer.textures), (re)written
/// when the sampler it needs (its config, the texture's wrap, and for hw-* the LOD bias) is not the
/// one it holds. The set must not be in use by pending commands.
VkDescriptorSet filterDescriptorSet(Renderer& renderer, const FilterInfo& filter, float lodBias, int texture);

/// Destroys the samplers, the pool (and its sets) and the set layout.
void destroyDescriptors(Renderer& renderer);
