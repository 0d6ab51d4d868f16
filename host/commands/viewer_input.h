// viewer_input.h — the viewer's window state and what changes it: keys, mouse, the orbit camera
// (GLFW callbacks write ViewState), and the window title that shows it.
#pragma once

#include "core/scene.h"
#include "gpu/filters.h"

#include <string>
#include <vector>

struct GLFWwindow;

struct OrbitCamera {
  CameraDesc desc;          // eye / target recomputed from the orbit below
  float yaw = 0, pitch = 0; // direction from the target to the eye
  float distance = 1;
};

struct ViewState {
  std::vector<const FilterInfo*> filters; // allFilters(), for the number keys
  int left = 0;             // index into filters
  int right = -1;           // -1: no split
  int lastRight = -1;       // what X brings back
  float divider = 0.5f;     // split position, fraction of the width
  bool lens = true;
  int lensZoom = 8;
  OrbitCamera camera;
  CameraDesc home;          // the scene's camera (Home key)
  bool cameraChanged = false;
  // Mouse.
  bool dragging = false, draggingDivider = false;
  double lastX = 0, lastY = 0;
  double cursorX = -1, cursorY = -1; // render-target pixels; < 0 when outside
  bool screenshotRequested = false;
  bool titleDirty = true;
  int renderWidth = 0, renderHeight = 0;
};

/// Index of the filter called `name` in state.filters, or -1.
int filterIndex(const ViewState& state, const std::string& name);

/// Starts the orbit at the scene's camera (the Home key comes back to it).
void initCamera(ViewState& state, const CameraDesc& camera);

/// Points the window's user pointer at `state` and installs the key, cursor, button and scroll
/// callbacks that update it.
void installInputCallbacks(GLFWwindow* window, ViewState& state);

/// WASD (and Q/E down/up, Shift 4x) move eye and target together over dt seconds.
void moveCamera(GLFWwindow* window, ViewState& state, float dt);

/// The camera after the orbit's latest changes (clears cameraChanged); false when unchanged.
bool takeCameraChange(ViewState& state, CameraDesc& camera);

/// The key help printed when the viewer runs interactively.
void printKeys();

/// "texfilter view - scene - filter | filter - ms | ms - D, texels - lens": probe is the stats
/// texel under the cursor (texels read, D), or nullptr.
void updateTitle(GLFWwindow* window, const Scene& scene, const ViewState& state, double msLeft, double msRight,
                 const glm::vec2* probe);
