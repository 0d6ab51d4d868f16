// shader_compiler.cpp — glslang's C++ API with a file includer (glslang/Public/ShaderLang.h,
// SPIRV/GlslangToSpv.h). Errors come back as glslang prints them, rewritten to the compiler-style
// "file:line: error: message" so that editors and terminals can jump to them.
#include "gpu/shader_compiler.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

static bool readText(const std::string& path, std::string& text) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return false;
  std::ostringstream stream;
  stream << file.rdbuf();
  text = stream.str();
  return true;
}

// Resolves `#include "x"` (and <x>) next to the including file, then in each include folder,
// like glslc -I. Records every file it opens as a dependency.
class FileIncluder : public glslang::TShader::Includer {
public:
  FileIncluder(const std::vector<std::string>& dirs, std::vector<std::string>& deps) : dirs_(dirs), deps_(deps) {}

  IncludeResult* includeLocal(const char* header, const char* includer, size_t) override {
    fs::path base = fs::path(includer).parent_path();
    if (IncludeResult* found = tryOpen(base / header)) return found;
    return includeSystem(header, includer, 0);
  }

  IncludeResult* includeSystem(const char* header, const char*, size_t) override {
    for (const std::string& dir : dirs_)
      if (IncludeResult* found = tryOpen(fs::path(dir) / header)) return found;
    return nullptr; // glslang reports "cannot find include file" at the #include line
  }

  void releaseInclude(IncludeResult* result) override {
    if (!result) return;
    delete static_cast<std::string*>(result->userData);
    delete result;
  }

private:
  IncludeResult* tryOpen(const fs::path& candidate) {
    std::error_code ec;
    if (!fs::is_regular_file(candidate, ec)) return nullptr;
    auto* text = new std::string;
    if (!readText(candidate.string(), *text)) { delete text; return nullptr; }
    std::string name = fs::weakly_canonical(candidate, ec).string();
    deps_.push_back(name);
    return new IncludeResult(name, text->data(), text->size(), text);
  }

  const std::vector<std::string>& dirs_;
  std::vector<std::string>& deps_;
};

static bool stageOf(const std::string& path, EShLanguage& stage) {
  std::string ext = fs::path(path).extension().string();
  if (ext == ".vert") stage = EShLangVertex;
  else if (ext == ".frag") stage = EShLangFragment;
  else if (ext == ".comp") stage = EShLangCompute;
  else return false;
  return true;
}

// glslang writes "ERROR: <file>:<line>: <message>"; make it "<file>:<line>: error: <message>".
static std::string rewriteLog(const std::string& log) {
  std::istringstream lines(log);
  std::string line, out;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    const char* kinds[2][2] = {{"ERROR: ", "error"}, {"WARNING: ", "warning"}};
    bool done = false;
    for (auto& kind : kinds) {
      size_t n = std::char_traits<char>::length(kind[0]);
      if (line.compare(0, n, kind[0]) != 0) continue;
      std::string rest = line.substr(n);
      // "<file>:<line>: msg" — the file may itself contain ':' only in odd paths; split at ": ".
      size_t sep = rest.find(": ");
      if (sep != std::string::npos && rest.find(':') < sep) {
        std::string message = rest.substr(sep + 2);
        if (message.compare(0, 6, "'' :  ") == 0) message = message.substr(6); // no token to name
        out += rest.substr(0, sep) + ": " + kind[1] + ": " + message + "\n";
      } else if (rest.find("compilation terminated") == std::string::npos &&
                 rest.find("compilation errors") == std::string::npos) {
        out += std::string(kind[1]) + ": " + rest + "\n";
      }
      done = true;
      break;
    }
    if (!done) out += line + "\n";
  }
  return out;
}

bool compileShaderFile(const std::string& path, const std::vector<std::string>& includeDirs, ShaderCompileResult& result) {
  static bool initialized = glslang::InitializeProcess(); // once per process; freed at exit
  (void)initialized;
  result = ShaderCompileResult{};

  EShLanguage stage;
  if (!stageOf(path, stage)) {
    result.log = path + ": error: unknown shader stage (expected .vert, .frag or .comp)\n";
    return false;
  }
  std::string source;
  if (!readText(path, source)) {
    result.log = path + ": error: cannot read the file\n";
    return false;
  }
  std::error_code ec;
  std::string name = fs::weakly_canonical(path, ec).string();
  result.dependencies.push_back(name);

  glslang::TShader shader(stage);
  const char* strings[] = {source.c_str()};
  const int lengths[] = {int(source.size())};
  const char* names[] = {name.c_str()};
  shader.setStringsWithLengthsAndNames(strings, lengths, names, 1);
  // glslc --target-env=vulkan1.2: Vulkan 1.2 client, SPIR-V 1.5.
  shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_2);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_5);
  EShMessages messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules);

  FileIncluder includer(includeDirs, result.dependencies);
  bool ok = shader.parse(GetDefaultResources(), 100, ENoProfile, false, false, messages, includer);
  std::string log = shader.getInfoLog();
  if (ok) {
    glslang::TProgram program;
    program.addShader(&shader);
    ok = program.link(messages);
    log += program.getInfoLog();
    if (ok) {
      glslang::SpvOptions options;
      options.disableOptimizer = true;
      spv::SpvBuildLogger logger;
      glslang::GlslangToSpv(*program.getIntermediate(stage), result.spirv, &logger, &options);
      log += logger.getAllMessages();
      ok = !result.spirv.empty();
    }
  }
  result.log = rewriteLog(log);
  return ok;
}
