// viewer_hot_reload.h — the viewer's shader hot reload (when built with glslang-dev): the shader
// sources' mtimes are polled; a changed file recompiles the shaders that include it (glslang C++
// API, gpu/shader_compiler.h) and swaps them in with replaceShader; a compile error is printed
// as file:line and the previous shader keeps running.
#pragma once

#include "gpu/render.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

struct HotReload {
  bool enabled = false;
  std::string sourceDir;                               // shaders/ of the source tree
  std::map<std::string, std::filesystem::file_time_type> mtimes;    // watched file -> mtime (min() when missing)
  std::map<std::string, std::vector<std::string>> deps; // shader name -> files it read (known after a compile)
  double nextPoll = 0;
};

/// Finds the shader sources ($TEXFILTER_SHADER_SOURCE_DIR, else the source tree's shaders/) and
/// starts watching them; prints whether hot reload is on.
void initHotReload(HotReload& hotReload);

/// At most every 0.25 s (now: seconds): recompiles the shaders that read a changed file and
/// swaps in each that compiles.
void pollHotReload(HotReload& hotReload, Renderer& renderer, double now);
