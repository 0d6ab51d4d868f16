// descriptors.h — inside the gpu layer: the renderer's descriptor set layout, pool and sets (one
// set per filter) and the samplers they hold (one per SamplerKey, built on first use).
#pragma once

#include "gpu/render.h"

/// The set layout (shared.h bindings), a pool with one set per filter, the ripmap's sampler.
/// Needs renderer.wrapMode.
void createDescriptors(Renderer& renderer);

/// This filter's descriptor set, (re)written when the sampler it needs (its config, and for hw-*
/// the LOD bias) is not the one it holds. The set must not be in use by pending commands.
VkDescriptorSet filterDescriptorSet(Renderer& renderer, const FilterInfo& filter, float lodBias);

/// Destroys the samplers, the pool (and its sets) and the set layout.
void destroyDescriptors(Renderer& renderer);
