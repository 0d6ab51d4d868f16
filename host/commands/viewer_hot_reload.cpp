// viewer_hot_reload.cpp — polling the shader sources and swapping recompiled shaders in.
#include "commands/viewer_hot_reload.h"

#include "core/errors.h"
#ifdef TEXFILTER_HOT_RELOAD
#include "gpu/shader_compiler.h"
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <set>

namespace fs = std::filesystem;

static std::string shaderSourceDir() {
  if (const char* dir = std::getenv("TEXFILTER_SHADER_SOURCE_DIR")) return dir;
#ifdef TEXFILTER_SHADER_SOURCE_DIR
  return TEXFILTER_SHADER_SOURCE_DIR;
#else
  return "";
#endif
}

// shaders/*.vert, *.frag, *.glsl, *.h and shaders/include/texfilter/*.glsl (canonical paths).
static std::vector<std::string> watchedFiles(const std::string& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const fs::path& folder : {fs::path(dir), fs::path(dir) / "include" / "texfilter"}) {
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
      std::string ext = it->path().extension().string();
      if (ext == ".vert" || ext == ".frag" || ext == ".glsl" || ext == ".h")
        files.push_back(fs::weakly_canonical(it->path(), ec).string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

static std::map<std::string, fs::file_time_type> statFiles(const std::vector<std::string>& files) {
  std::map<std::string, fs::file_time_type> mtimes;
  for (const std::string& file : files) {
    std::error_code ec;
    fs::file_time_type t = fs::last_write_time(file, ec);
    mtimes[file] = ec ? fs::file_time_type::min() : t;
  }
  return mtimes;
}

void initHotReload(HotReload& hr) {
#ifdef TEXFILTER_HOT_RELOAD
  hr.sourceDir = shaderSourceDir();
  std::error_code ec;
  if (hr.sourceDir.empty() || !fs::is_directory(hr.sourceDir, ec)) {
    std::printf("texfilter view: hot reload off (no shader sources at '%s'; set TEXFILTER_SHADER_SOURCE_DIR)\n",
                hr.sourceDir.c_str());
    return;
  }
  hr.sourceDir = fs::weakly_canonical(hr.sourceDir, ec).string();
  hr.mtimes = statFiles(watchedFiles(hr.sourceDir));
  hr.enabled = true;
  std::printf("texfilter view: hot reload on: watching %zu files under %s\n", hr.mtimes.size(), hr.sourceDir.c_str());
#else
  (void)hr;
  std::printf("texfilter view: hot reload off (built without glslang-dev)\n");
#endif
}

void pollHotReload(HotReload& hr, Renderer& renderer, double now) {
#ifdef TEXFILTER_HOT_RELOAD
  if (!hr.enabled || now < hr.nextPoll) return;
  hr.nextPoll = now + 0.25;
  std::vector<std::string> files = watchedFiles(hr.sourceDir);
  for (const auto& [file, t] : hr.mtimes) // a watched file that vanished (editor saving by rename)
    if (std::find(files.begin(), files.end(), file) == files.end()) files.push_back(file);
  std::map<std::string, fs::file_time_type> mtimes = statFiles(files);
  std::set<std::string> changed;
  for (const auto& [file, t] : mtimes) {
    auto old = hr.mtimes.find(file);
    if (old == hr.mtimes.end() || old->second != t) changed.insert(file);
  }
  if (changed.empty()) return;
  hr.mtimes = mtimes;
  std::vector<std::string> includeDirs = {hr.sourceDir, hr.sourceDir + "/include"};
  for (const auto& [file, t] : mtimes) {
    std::string ext = fs::path(file).extension().string();
    if ((ext != ".vert" && ext != ".frag") || t == fs::file_time_type::min()) continue;
    std::string name = fs::path(file).filename().string();
    auto known = hr.deps.find(name);
    bool affected = known == hr.deps.end() || changed.count(file); // unknown deps: assume affected
    if (known != hr.deps.end())
      for (const std::string& dep : known->second) affected = affected || changed.count(dep);
    if (!affected) continue;
    auto start = std::chrono::steady_clock::now();
    ShaderCompileResult result;
    bool ok = compileShaderFile(file, includeDirs, result);
    if (!result.dependencies.empty()) hr.deps[name] = result.dependencies;
    if (!ok) {
      std::fprintf(stderr, "%s", result.log.c_str());
      printError("hot reload: " + name + " failed to compile; the previous shader keeps running");
      hr.deps.erase(name); // an include may be what is broken: retry on any change
      continue;
    }
    if (!result.log.empty()) std::fprintf(stderr, "%s", result.log.c_str());
    replaceShader(renderer, name, result.spirv);
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("texfilter view: hot reload: %s recompiled and swapped in (%.0f ms)\n", name.c_str(), ms);
  }
  std::fflush(stdout);
#else
  (void)hr, (void)renderer, (void)now;
#endif
}

