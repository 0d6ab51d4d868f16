// pipelines.h — inside the gpu layer: the renderer's shader modules, pipeline layout and
// graphics pipelines (one per PipelineKey, built on first use). render.h has the public part
// (replaceShader, shaderDirectory).
#pragma once

#include "gpu/render.h"

// The targets' formats (attachments kAttachmentColor, kAttachmentStats of shared.h, and depth)
// and the stages that read the push constants.
inline constexpr VkFormat kColorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
inline constexpr VkFormat kStatsFormat = VK_FORMAT_R32G32_SFLOAT;
inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
inline constexpr VkShaderStageFlags kPushConstantStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

/// The shader module `name` ("classic.frag", "sat_build.comp") from shaderDirectory(), loaded on
/// first use and kept in renderer.shaders. False with an error naming the file if it cannot be read.
bool loadShader(Renderer& renderer, const std::string& name, VkShaderModule& module, std::string& error);

/// The pipeline layout: the renderer's descriptor set layout and the push constant block.
void createPipelineLayout(Renderer& renderer);

/// The pipeline that draws this filter with these settings on texture `texture` (an index into
/// renderer.textures: its wrap mode and atlas format are specialization constants) for `pass`,
/// built on first use; textures alike share it. Returns false with an error when a shader's SPIR-V
/// cannot be read.
bool filterPipeline(Renderer& renderer, const FilterInfo& filter, const RenderSettings& settings, int texture,
                    PipelinePass pass, VkPipeline& pipeline, std::string& error);

/// Destroys the pipelines, the shader modules and the pipeline layout.
void destroyPipelines(Renderer& renderer);
