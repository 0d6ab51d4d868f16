// summed_area.h — inside the gpu layer: each texture's summed-area table (texfilter/sat.glsl),
// built on the device by shaders/sat_build.comp from the texels quantised on the host
// (core/reference_sat.h), and the 1x1 stand-in bound where a texture has none.
#pragma once

#include "gpu/render.h"

/// Builds the table of every texture whose satProblem is empty (renderer.textures[i].sat,
/// RGBA32UI, SHADER_READ_ONLY_OPTIMAL), one compute submit per texture; adds their bytes to
/// renderer.satBytes. `textures` are the scene's, in renderer.textures' order. False with an
/// error when the compute shader's SPIR-V cannot be read.
bool buildSummedAreas(Renderer& renderer, const std::vector<TextureData>& textures, std::string& error);

/// The zero 1x1 RGBA32UI image bound at kBindingSat for textures without a table.
void createSatStandIn(Renderer& renderer);
