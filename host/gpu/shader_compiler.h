// shader_compiler.h — GLSL -> SPIR-V at run time with glslang's C++ API (glslang-dev), for the
// viewer's hot reload. Same settings as the build's glslc rule: Vulkan 1.2 target environment,
// `#include` resolved next to the including file, then in each include folder.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

struct ShaderCompileResult {
  std::vector<uint32_t> spirv;
  std::vector<std::string> dependencies; // the source and every file it included (absolute paths)
  std::string log;                       // "file:line: message" lines (errors and warnings)
};

/// Compiles one GLSL file (stage from the extension: .vert, .frag, .comp). Returns false on a
/// read, preprocess, compile or link error; result.log then names file:line of each error.
/// Thread-compatible, not thread-safe (glslang's process state is set up once, on first use).
bool compileShaderFile(const std::string& path, const std::vector<std::string>& includeDirs, ShaderCompileResult& result);
