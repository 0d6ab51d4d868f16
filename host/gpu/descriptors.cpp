// descriptors.cpp — the descriptor set layout (shared.h bindings), one descriptor set per filter,
// and the samplers they bind, cached by their state.
#include "gpu/descriptors.h"

#include <algorithm>

static VkSampler createSampler(const Device& device, const SamplerConfig& config, int wrapMode, float lodBias, bool nearestOnly) {
  VkSamplerCreateInfo info = {VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = nearestOnly ? VK_FILTER_NEAREST : config.filter;
  info.minFilter = info.magFilter;
  info.mipmapMode = config.mipmapMode;
  info.addressModeU = info.addressModeV = info.addressModeW = addressMode(wrapMode);
  info.mipLodBias = lodBias;
  info.anisotropyEnable = config.anisotropy > 0.0f ? VK_TRUE : VK_FALSE;
  info.maxAnisotropy = std::min(config.anisotropy > 0.0f ? config.anisotropy : 1.0f, device.properties.limits.maxSamplerAnisotropy);
  info.minLod = 0.0f;
  info.maxLod = config.levelZeroOnly ? 0.0f : VK_LOD_CLAMP_NONE;
  info.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
  VkSampler sampler;
  VK_CHECK(vkCreateSampler(device.device, &info, nullptr, &sampler));
  return sampler;
}

void createDescriptors(Renderer& r) {
  VkDevice device = r.device->device;
  VkDescriptorSetLayoutBinding bindings[5] = {};
  bindings[0] = {uint32_t(tf::kBindingTexture), VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  bindings[1] = {uint32_t(tf::kBindingRipmap), VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  bindings[2] = {uint32_t(tf::kBindingVertices), VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1,
                 VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  bindings[3] = {uint32_t(tf::kBindingNoise), VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  bindings[4] = {uint32_t(tf::kBindingSat), VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo setInfo = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  setInfo.bindingCount = 5;
  setInfo.pBindings = bindings;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &r.setLayout));

  // One set per filter and texture: 4 combined image samplers and 1 storage buffer each.
  uint32_t sets = uint32_t(allFilters().size() * std::max<size_t>(r.textures.size(), 1));
  VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 4 * sets},
                                   {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, sets}};
  VkDescriptorPoolCreateInfo poolInfo = {VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.maxSets = sets;
  poolInfo.poolSizeCount = 2;
  poolInfo.pPoolSizes = sizes;
  VK_CHECK(vkCreateDescriptorPool(device, &poolInfo, nullptr, &r.descriptorPool));

  // The ripmap (and the noise tile and the summed-area table) are read with texelFetch only, so
  // this sampler's address mode plays no part.
  r.ripmapSampler = createSampler(*r.device, SamplerConfig{}, tf::kWrapRepeat, 0.0f, true);
  // An integer format has no linear filtering: the summed-area table's sampler is nearest in every
  // respect (texelFetch ignores it, but the validation layer checks it against the format).
  SamplerConfig nearest = {.filter = VK_FILTER_NEAREST, .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST, .levelZeroOnly = true};
  r.satSampler = createSampler(*r.device, nearest, tf::kWrapClamp, 0.0f, true);
}

static VkDescriptorSet allocateDescriptorSet(const Renderer& r) {
  VkDescriptorSetAllocateInfo alloc = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = r.descriptorPool;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &r.setLayout;
  VkDescriptorSet set;
  VK_CHECK(vkAllocateDescriptorSets(r.device->device, &alloc, &set));
  return set;
}

static VkSampler filterSampler(Renderer& r, const FilterInfo& filter, float lodBias, int wrapMode) {
  // Only hw-* filters take the bias through the sampler; manual filters add it to their own D.
  SamplerKey key = {filter.sampler, filter.family == FilterFamily::Hardware ? lodBias : 0.0f, wrapMode};
  auto found = r.samplers.find(key);
  if (found != r.samplers.end()) return found->second;
  VkSampler sampler = createSampler(*r.device, key.config, wrapMode, key.lodBias, false);
  r.samplers[key] = sampler;
  return sampler;
}

static void writeDescriptors(const Renderer& r, VkDescriptorSet set, VkSampler sampler, const GpuTexture& texture) {
  VkDescriptorImageInfo textureInfo = {sampler, texture.image.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkDescriptorImageInfo ripmapInfo = {r.ripmapSampler, texture.ripmap.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkDescriptorImageInfo noiseInfo = {r.ripmapSampler, r.noise.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}; // texelFetch
  VkImageView satView = texture.sat.view ? texture.sat.view : r.satStandIn.view;
  VkDescriptorImageInfo satInfo = {r.satSampler, satView, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}; // texelFetch
  VkDescriptorBufferInfo bufferInfo = {r.vertices.buffer, 0, VK_WHOLE_SIZE};
  VkWriteDescriptorSet writes[5] = {};
  for (VkWriteDescriptorSet& write : writes) {
    write.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    write.dstSet = set;
    write.descriptorCount = 1;
  }
  writes[0].dstBinding = tf::kBindingTexture;
  writes[0].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  writes[0].pImageInfo = &textureInfo;
  writes[1].dstBinding = tf::kBindingRipmap;
  writes[1].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  writes[1].pImageInfo = &ripmapInfo;
  writes[2].dstBinding = tf::kBindingVertices;
  writes[2].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  writes[2].pBufferInfo = &bufferInfo;
  writes[3].dstBinding = tf::kBindingNoise;
  writes[3].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  writes[3].pImageInfo = &noiseInfo;
  writes[4].dstBinding = tf::kBindingSat;
  writes[4].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  writes[4].pImageInfo = &satInfo;
  vkUpdateDescriptorSets(r.device->device, 5, writes, 0, nullptr);
}

VkDescriptorSet filterDescriptorSet(Renderer& r, const FilterInfo& filter, float lodBias, int texture) {
  const GpuTexture& gpuTexture = r.textures[size_t(texture)];
  Renderer::FilterSet& entry = r.filterSets[{filter.name, texture}];
  if (!entry.set) entry.set = allocateDescriptorSet(r);
  VkSampler sampler = filterSampler(r, filter, lodBias, gpuTexture.wrapMode);
  if (entry.sampler != sampler) {
    writeDescriptors(r, entry.set, sampler, gpuTexture);
    entry.sampler = sampler;
  }
  return entry.set;
}

void destroyDescriptors(Renderer& r) {
  VkDevice device = r.device->device;
  for (auto& [key, sampler] : r.samplers) vkDestroySampler(device, sampler, nullptr);
  vkDestroySampler(device, r.ripmapSampler, nullptr);
  vkDestroySampler(device, r.satSampler, nullptr);
  vkDestroyDescriptorPool(device, r.descriptorPool, nullptr);
  vkDestroyDescriptorSetLayout(device, r.setLayout, nullptr);
  r.samplers.clear();
  r.filterSets.clear();
  r.ripmapSampler = r.satSampler = VK_NULL_HANDLE;
  r.descriptorPool = VK_NULL_HANDLE;
  r.setLayout = VK_NULL_HANDLE;
}
