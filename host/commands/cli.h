// cli.h — what the subcommands share: the options common to render / compare / bench / view and
// the steps every command takes (load the scene, open the device, check validation at the end).
#pragma once

#include "gpu/device.h"
#include "gpu/render.h"
#include "core/scene.h"

#include <string>

/// Options shared by the commands that render.
struct CommonOptions {
  std::string scenePath;
  std::string deviceName;
  int width = 0, height = 0;   // 0: the scene's [output] size
  RenderSettings settings;
  std::string derivs = "fine"; // --derivs fine|coarse
  bool affine = false;         // --affine: force affine uv
  bool emulateLavapipe = false;// --emulate-lavapipe
  int mipFractionBits = 0;     // --mip-fraction-bits
  std::string pixelFilter = "box"; // --pixel-filter box|gaussian
};

/// Loads the scene and applies size / affine overrides. Prints "file:line: message" on error.
bool loadSceneForCommand(Scene& scene, CommonOptions& options);

/// Opens the device or prints why not (the caller exits with kExitNoDevice).
bool openDevice(Device& device, const std::string& deviceName, bool swapchain = false,
                const std::vector<const char*>& instanceExtensions = {});

/// Destroys the device and turns validation messages into a failure: returns the exit code.
int closeDevice(Device& device, int exitCode);

/// Parses "fine" / "coarse" into a kDerivs* value.
bool parseDerivMode(int& mode, const std::string& text, std::string& error);

/// True when path ends in .png or .exr (what writeImage can write).
bool hasImageExtension(const std::string& path);

/// A render that is not a result: no pixel shows the scene (the camera sees none of its geometry:
/// an all-background image, exit 2) or some pixel is NaN or infinite (exit 1). Returns kExitOk
/// or that code, with the error naming the scene.
int checkRenderOutput(const RenderOutput& output, const Scene& scene, std::string& error);

/// The whole command line (main.cpp): parses, runs the command, and turns an escaping exception
/// or a failed write to stdout into kExitFailure with a message. Returns the exit code.
int runCommandLine(int argc, char** argv);
