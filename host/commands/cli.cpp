// cli.cpp — helpers shared by the subcommands.
#include "commands/cli.h"

#include "core/files.h"
#include "core/pixel_filter.h"
#include "shared.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <new>

bool parseDerivMode(int& mode, const std::string& text, std::string& error) {
  if (text == "fine") { mode = tf::kDerivsFine; return true; }
  if (text == "coarse") { mode = tf::kDerivsCoarse; return true; }
  error = "--derivs " + text + ": expected fine or coarse";
  return false;
}

bool parseNoiseKind(int& kind, const std::string& text, std::string& error) {
  for (int k : {tf::kNoiseWhite, tf::kNoiseR2, tf::kNoiseBlue})
    if (text == noiseName(k)) { kind = k; return true; }
  error = "--noise " + text + ": expected white, r2 or blue";
  return false;
}

const char* noiseName(int kind) {
  return kind == tf::kNoiseWhite ? "white" : kind == tf::kNoiseR2 ? "r2" : "blue";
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
    printError(error);
    return false;
  }
  if (options.width > 0) scene.width = options.width;
  if (options.height > 0) scene.height = options.height;
  if (options.affine) scene.affineUv = true;
  options.settings.affineUv = scene.affineUv;
  options.settings.pixelFilter = options.pixelFilter == "gaussian" ? tf::kPixelFilterGaussian : tf::kPixelFilterBox;
  // EWA's footprint radius follows the truth's pixel filter unless --ewa-radius overrides it.
  options.settings.ewaRadius = options.ewaRadius > 0.0f ? options.ewaRadius : ewaRadiusForPixelFilter(options.settings.pixelFilter);
  options.settings.emulation = (options.emulateLavapipe ? tf::kEmulateLavapipe : 0) |
                               (options.mipFractionBits << tf::kEmulateFractionShift);
  if (!parseDerivMode(options.settings.derivMode, options.derivs, error) ||
      !parseNoiseKind(options.settings.noise, options.noise, error)) {
    printError(error);
    return false;
  }
  return true;
}

bool openDevice(Device& device, const DeviceOptions& options) {
  std::string error;
  if (!createDevice(device, options, error)) {
    printError("no usable Vulkan device: " + error);
    destroyDevice(device);
    return false;
  }
  return true;
}

int closeDevice(Device& device, int exitCode) {
  int messages = device.validationMessages;
  destroyDevice(device);
  if (messages > 0) {
    printError(std::to_string(messages) + " validation message(s): failing");
    return exitCode == kExitOk ? kExitFailure : exitCode;
  }
  return exitCode;
}

int checkRenderOutput(const RenderOutput& output, const Scene& scene, std::string& error) {
  size_t covered = 0, nonFinite = 0;
  for (const glm::vec4& s : output.stats.pixels) covered += s.x >= 0.0f; // the stats clear is x = -1
  for (const glm::vec4& p : output.color.pixels)
    nonFinite += !(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b) && std::isfinite(p.a));
  if (covered == 0) {
    error = scene.path + ": no pixel shows the scene: the camera sees none of its meshes (check [camera] eye, "
                         "target, near, far and the [[mesh]] tables)";
    return kExitBadInput;
  }
  if (nonFinite > 0) {
    error = scene.path + ": " + std::to_string(nonFinite) + " pixel(s) rendered NaN or infinite";
    return kExitFailure;
  }
  return kExitOk;
}

bool writeJsonFile(const std::string& path, const nlohmann::json& document, std::string& error) {
  // Invalid UTF-8 (a scene path is any bytes) is replaced, not thrown about; the file appears whole or not at all.
  return writeFileAtomic(path, document.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n", error);
}

nlohmann::json finiteOrNull(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int openRenderer(RenderSession& s, CommonOptions& options, const std::string& deviceName, const RendererRequest& request) {
  if (!loadSceneForCommand(s.scene, options)) return kExitBadInput;
  DeviceOptions deviceOptions;
  deviceOptions.deviceName = deviceName;
  if (request.beforeDevice) {
    int code = request.beforeDevice(deviceOptions);
    if (code != kExitOk) return code;
  }
  if (!openDevice(s.device, deviceOptions)) return kExitNoDevice;
  if (request.timestampsNeededBy && !s.device.timestamps) {
    printError(std::string(request.timestampsNeededBy) + " needs timestamp queries, which this device lacks");
    return closeDevice(s.device, kExitFailure);
  }
  std::string error;
  if (!createRenderer(s.renderer, s.device, s.scene, s.scene.width, s.scene.height, error, request.withRipmap, request.withSat)) {
    printError(error);
    return closeDevice(s.device, kExitBadInput);
  }
  return kExitOk;
}

int closeRenderer(RenderSession& s, int exitCode) {
  destroyRenderer(s.renderer);
  return closeDevice(s.device, exitCode);
}

int runGuarded(const std::function<int()>& body) {
  int code = kExitFailure;
  // Every failure is meant to be an error message and an exit code; an exception reaching here is a
  // bug (or a Vulkan error mid-work), reported as a failure rather than an abort. Unwinding runs the
  // destructors on the way, so staged outputs (core/files.h) are discarded.
  try {
    code = body();
  } catch (const VulkanError& e) {
    printError(e.what());
  } catch (const std::bad_alloc& e) {
    printError(std::string("out of host memory (") + e.what() + ")");
  } catch (const std::exception& e) {
    printError(std::string("internal error: an exception escaped: ") + e.what());
  }
  // Output on stdout (filters, info, bench tables) is part of the result: a failed write fails.
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    printError(std::string("cannot write to standard output: ") + std::strerror(errno));
    if (code == kExitOk) code = kExitFailure;
  }
  return code;
}

int openRendererWithOutput(RenderSession& session, StagedFolder& out, const std::string& outDir, CommonOptions& options,
                           const std::string& deviceName, RendererRequest request, std::string& error) {
  std::function<int(DeviceOptions&)> before = request.beforeDevice;
  request.beforeDevice = [&](DeviceOptions& device) { // the output folder once the scene is known good
    if (before) {
      if (int code = before(device); code != kExitOk) return code;
    }
    if (beginStagedFolder(out, outDir, error)) return int(kExitOk);
    printError("--out " + error);
    return int(kExitBadInput);
  };
  int code = openRenderer(session, options, deviceName, request);
  if (code != kExitOk) discardStagedFolder(out);
  return code;
}

int finishOutput(StagedFolder& out, int code, std::string& error) {
  if (code == kExitOk && !publishStagedFolder(out, error))
    code = out.blocked ? kExitBadInput : kExitFailure; // something of the user's in the way is bad input
  if (code != kExitOk) {
    nameTargetInError(out, error); // before the staging folder is gone
    printError(error);
    discardStagedFolder(out);
  }
  return code;
}
