// gpu_fixture.h — what the GoogleTest files of texfilter_gpu_tests share: the one Vulkan device of
// the process (gpu_device.h; created by test_gpu.cpp's GpuEnvironment), the Gpu fixture that skips without a
// device and fails a test on any validation message it caused, and small scene/render helpers.
#pragma once

#include "core/scene.h"
#include "core/textures.h"
#include "gpu/device.h"
#include "gpu/filters.h"
#include "gpu/render.h"
#include "gpu_device.h"
#include "testkit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <filesystem>
#include <string>
#include <vector>

#ifndef TEXFILTER_SOURCE_DIR
#error TEXFILTER_SOURCE_DIR must name the source tree
#endif


// Skips without a device, fails the test on any validation message it caused (gpu_device.h).
class Gpu : public GpuTest {};

inline std::string sourcePath(const std::string& relative) { return std::string(TEXFILTER_SOURCE_DIR) + "/" + relative; }

inline std::string outPath(const std::string& name) {
  std::filesystem::path dir = std::filesystem::path(TEXFILTER_TEST_OUT_DIR);
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

inline Scene loadOrDie(const std::string& path) {
  Scene scene;
  std::string error;
  EXPECT_TRUE(loadScene(scene, path, error)) << error;
  return scene;
}

// Debian's assimp-testmodels, which the file-mesh scenes read (tools/setup.sh installs it).
inline const char* kAssimpModelsDir = "/usr/share/assimp/models";

// scenes/*.toml, sorted; without assimp-testmodels the scenes that name its folder are left out,
// saying so.
inline std::vector<std::string> shippedScenes() {
  std::vector<std::string> scenes;
  for (const auto& entry : std::filesystem::directory_iterator(sourcePath("scenes"))) {
    if (entry.path().extension() != ".toml") continue;
    std::ifstream file(entry.path());
    std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    if (!std::filesystem::is_directory(kAssimpModelsDir) && text.find(kAssimpModelsDir) != std::string::npos) {
      std::printf("%s: skipped, %s (Debian assimp-testmodels) is missing\n", entry.path().c_str(), kAssimpModelsDir);
      continue;
    }
    scenes.push_back(entry.path().string());
  }
  std::sort(scenes.begin(), scenes.end());
  EXPECT_FALSE(scenes.empty()) << "no scenes/*.toml";
  return scenes;
}

// A scene with its texture as uploaded and the exact per-pixel geometry at w x h (testkit.h).
struct SceneSetup {
  Scene scene;
  TextureData texture;
  std::vector<ImageF> levels;          // quantizedLevels(texture)
  std::vector<PixelGeometry> geometry; // scenePixelGeometry(scene, w, h)
};

// Call as ASSERT_NO_FATAL_FAILURE(setUpScene(...)).
inline void setUpScene(SceneSetup& s, const std::string& path, int w, int h) {
  s.scene = loadOrDie(path);
  std::string error;
  ASSERT_TRUE(buildSceneTexture(s.texture, s.scene.texture, error)) << error;
  s.levels = quantizedLevels(s.texture);
  s.geometry = scenePixelGeometry(s.scene, w, h);
}

struct Render {
  Renderer renderer;
  bool ok = false;
  Render(const Scene& scene, int w, int h) {
    std::string error;
    ok = createRenderer(renderer, *gpuTestDevice(), scene, w, h, error);
    EXPECT_TRUE(ok) << scene.path << ": " << error;
  }
  ~Render() { destroyRenderer(renderer); }
  RenderOutput run(const std::string& filter, RenderSettings settings = {}) {
    RenderOutput out;
    std::string error;
    const FilterInfo* info = findFilter(filter);
    EXPECT_NE(info, nullptr) << filter;
    if (info && ok) {
      EXPECT_TRUE(renderFilter(renderer, *info, settings, out, error)) << filter << ": " << error;
    }
    return out;
  }
};
