// cli.cpp — helpers shared by the subcommands.
#include "commands/cli.h"

#include "shared.h"

#include <cmath>
#include <cstdio>
#include <fstream>

bool parseDerivMode(int& mode, const std::string& text, std::string& error) {
  if (text == "fine") { mode = tf::kDerivsFine; return true; }
  if (text == "coarse") { mode = tf::kDerivsCoarse; return true; }
  error = "--derivs " + text + ": expected fine or coarse";
  return false;
}

bool hasImageExtension(const std::string& path) {
  auto endsWith = [&](const char* ext) {
    std::string e(ext);
    return path.size() > e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  return endsWith(".png") || endsWith(".exr");
}

bool loadSceneForCommand(Scene& scene, CommonOptions& options) {
  std::string error;
  if (!loadScene(scene, options.scenePath, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return false;
  }
  if (options.width > 0) scene.width = options.width;
  if (options.height > 0) scene.height = options.height;
  if (options.affine) scene.affineUv = true;
  options.settings.affineUv = scene.affineUv;
  options.settings.pixelFilter = options.pixelFilter == "gaussian" ? tf::kPixelFilterGaussian : tf::kPixelFilterBox;
  options.settings.emulation = (options.emulateLavapipe ? tf::kEmulateLavapipe : 0) |
                               (options.mipFractionBits << tf::kEmulateFractionShift);
  if (!parseDerivMode(options.settings.derivMode, options.derivs, error)) {
    std::fprintf(stderr, "texfilter: %s\n", error.c_str());
    return false;
  }
  return true;
}

bool openDevice(Device& device, const std::string& deviceName, bool swapchain,
                const std::vector<const char*>& instanceExtensions) {
  DeviceOptions options;
  options.deviceName = deviceName;
  options.swapchain = swapchain;
  options.instanceExtensions = instanceExtensions;
  std::string error;
  if (!createDevice(device, options, error)) {
    std::fprintf(stderr, "texfilter: no usable Vulkan device: %s\n", error.c_str());
    destroyDevice(device);
    return false;
  }
  return true;
}

int closeDevice(Device& device, int exitCode) {
  int messages = device.validationMessages;
  destroyDevice(device);
  if (messages > 0) {
    std::fprintf(stderr, "texfilter: %d validation message(s): failing\n", messages);
    return exitCode == kExitOk ? kExitFailure : exitCode;
  }
  return exitCode;
}

bool writeJsonFile(const std::string& path, const nlohmann::json& document, std::string& error) {
  std::ofstream file(path);
  file << document.dump(2) << "\n";
  file.close();
  if (!file) error = path + ": cannot write";
  return bool(file);
}

nlohmann::json finiteOrNull(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
