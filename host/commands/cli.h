// cli.h — what the subcommands share: the options common to render / compare / bench / view and
// the steps every command takes (openRenderer: load the scene, open the device, create the
// renderer; closeRenderer: tear down, validation messages fail the command). Errors are printed
// with printError (core/errors.h): "texfilter: <message>".
#pragma once

#include "core/errors.h"
#include "core/files.h"
#include "core/scene.h"
#include "gpu/device.h"
#include "gpu/render.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <functional>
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
  float ewaRadius = 0.0f;      // --ewa-radius in px; 0: matched to the pixel filter (core/pixel_filter.h)
  std::string noise = "blue";  // --noise white|r2|blue (stochastic filters)
};

/// What a rendering command works with; openRenderer fills it. Renderer points at device: keep
/// the session where it was opened.
struct RenderSession {
  Scene scene;
  Device device;
  Renderer renderer;
};

/// What a command asks of openRenderer beyond the common options.
struct RendererRequest {
  bool withRipmap = true;      // false: no ripmap atlas (the aniso family's filters then refuse)
  bool withSat = true;         // false: no summed-area tables (sat then refuses)
  const char* timestampsNeededBy = nullptr; // e.g. "bench": no timestamp queries fails it (exit 1)
  // Runs after the scene is loaded and before the device opens, for what must come in between:
  // compare creates its output folder, view starts GLFW and adds its instance extensions. Returns
  // an exit code; anything but kExitOk ends openRenderer with it (the hook printed why).
  std::function<int(DeviceOptions& device)> beforeDevice;
};

/// The steps every rendering command takes, in this order: load the scene and apply the options
/// (bad scene or option: kExitBadInput), request.beforeDevice, open the device (none usable:
/// kExitNoDevice), create the renderer at the scene's size (bad texture: kExitBadInput). Prints
/// each error; on failure closes what it opened and returns the exit code, else kExitOk.
int openRenderer(RenderSession& session, CommonOptions& options, const std::string& deviceName,
                 const RendererRequest& request = {});

/// openRenderer for a command that writes an output folder (compare, sequence, converge): `out`
/// is begun at outDir once the scene is known good (after request.beforeDevice, if set), so a
/// failure before any work leaves no folder behind; it is discarded when the renderer cannot open.
int openRendererWithOutput(RenderSession& session, StagedFolder& out, const std::string& outDir, CommonOptions& options,
                           const std::string& deviceName, RendererRequest request, std::string& error);

/// The end of such a command: after success (code kExitOk) the folder is published, and a publish
/// that fails gives kExitBadInput when something of the user's is in the way, else kExitFailure;
/// after a failure the error is printed, naming the file where the user will look, and the folder
/// discarded. Returns the command's exit code.
int finishOutput(StagedFolder& out, int code, std::string& error);

/// Destroys the renderer and the device; returns exitCode, or kExitFailure for a command that
/// succeeded but raised validation messages.
int closeRenderer(RenderSession& session, int exitCode);

/// Loads the scene and applies size / affine overrides. Prints "file:line: message" on error.
bool loadSceneForCommand(Scene& scene, CommonOptions& options);

/// Opens the device or prints why not (the caller exits with kExitNoDevice).
bool openDevice(Device& device, const DeviceOptions& options);

/// Destroys the device and turns validation messages into a failure: returns the exit code.
int closeDevice(Device& device, int exitCode);

/// Parses "white" / "r2" / "blue" into a kNoise* value.
bool parseNoiseKind(int& kind, const std::string& text, std::string& error);

/// The --noise name of a kNoise* value.
const char* noiseName(int kind);

/// Parses "fine" / "coarse" into a kDerivs* value.
bool parseDerivMode(int& mode, const std::string& text, std::string& error);

/// True when path ends in .png or .exr (what writeImage can write).
bool hasImageExtension(const std::string& path);

/// A render that is not a result: no pixel shows the scene (the camera sees none of its geometry:
/// an all-background image, exit 2) or some pixel is NaN or infinite (exit 1). Returns kExitOk
/// or that code, with the error naming the scene.
int checkRenderOutput(const RenderOutput& output, const Scene& scene, std::string& error);

/// Runs body (a command) and returns its exit code, except that an exception escaping it (a
/// VulkanError mid-work, std::bad_alloc, any std::exception) is printed and gives kExitFailure, and
/// so does a failed write to stdout after a command that succeeded.
int runGuarded(const std::function<int()>& body);

/// The whole command line (main.cpp): parses and runs the command under runGuarded.
int runCommandLine(int argc, char** argv);
/// Writes the JSON document, indented by 2, to path. False with an error naming the path.
bool writeJsonFile(const std::string& path, const nlohmann::json& document, std::string& error);

/// A number for a JSON report: JSON has no NaN or infinity, so those become null.
nlohmann::json finiteOrNull(double value);

/// Wall-clock seconds since start (progress lines).
double secondsSince(std::chrono::steady_clock::time_point start);
