// viewer_input.cpp — keys, mouse and the orbit camera of `texfilter view`; the window title.
#include "commands/viewer_input.h"

#include "shared.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

static constexpr int kDividerGrab = 8; // a drag starting this close to the divider moves it

static void orbitFromDesc(OrbitCamera& c) {
  glm::vec3 offset = c.desc.eye - c.desc.target;
  c.distance = std::max(glm::length(offset), 1e-3f);
  c.yaw = std::atan2(offset.x, offset.z);
  c.pitch = std::asin(std::clamp(offset.y / c.distance, -1.0f, 1.0f));
}

static glm::vec3 orbitDirection(const OrbitCamera& c) { // unit vector target -> eye (y up)
  return {std::cos(c.pitch) * std::sin(c.yaw), std::sin(c.pitch), std::cos(c.pitch) * std::cos(c.yaw)};
}

static void descFromOrbit(OrbitCamera& c) { c.desc.eye = c.desc.target + orbitDirection(c) * c.distance; }

int filterIndex(const ViewState& s, const std::string& name) {
  for (size_t i = 0; i < s.filters.size(); ++i)
    if (name == s.filters[i]->name) return int(i);
  return -1;
}

static void keyCallback(GLFWwindow* window, int key, int, int action, int mods) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  ViewState& s = *static_cast<ViewState*>(glfwGetWindowUserPointer(window));
  int n = int(s.filters.size());
  bool shift = mods & GLFW_MOD_SHIFT, ctrl = mods & GLFW_MOD_CONTROL;
  s.titleDirty = true;
  if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) {
    int index = (key == GLFW_KEY_0 ? 9 : key - GLFW_KEY_1) + (shift ? 10 : 0); // 1..9,0; Shift: 11..20
    if (index >= n) return;
    if (ctrl) s.right = s.lastRight = index;
    else s.left = index;
    return;
  }
  switch (key) {
  case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(window, GLFW_TRUE); break;
  case GLFW_KEY_TAB: s.left = (s.left + (shift ? n - 1 : 1)) % n; break;
  case GLFW_KEY_RIGHT_BRACKET:
  case GLFW_KEY_LEFT_BRACKET:
    s.right = (std::max(s.right, 0) + (key == GLFW_KEY_LEFT_BRACKET ? n - 1 : 1)) % n;
    s.lastRight = s.right;
    break;
  case GLFW_KEY_R: s.right = s.lastRight = filterIndex(s, "supersample"); break;
  case GLFW_KEY_T: { // the left filter's hardware twin
    int twin = filterIndex(s, s.filters[s.left]->twin);
    if (twin >= 0) s.right = s.lastRight = twin;
    break;
  }
  case GLFW_KEY_X:
    if (s.right >= 0) s.right = -1;
    else s.right = s.lastRight >= 0 ? s.lastRight : filterIndex(s, "supersample");
    break;
  case GLFW_KEY_L: s.lens = !s.lens; break;
  case GLFW_KEY_EQUAL:
  case GLFW_KEY_KP_ADD: s.lensZoom = std::min(s.lensZoom * 2, 32); break;
  case GLFW_KEY_MINUS:
  case GLFW_KEY_KP_SUBTRACT: s.lensZoom = std::max(s.lensZoom / 2, 2); break;
  case GLFW_KEY_P: s.screenshotRequested = true; break;
  case GLFW_KEY_HOME: // back to the scene's camera
    s.camera.desc = s.home;
    orbitFromDesc(s.camera);
    s.cameraChanged = true;
    break;
  default: s.titleDirty = false; break;
  }
}

// Window coordinates -> render-target pixels (the swapchain may be scaled, HiDPI may differ).
static void toRenderPixels(GLFWwindow* window, const ViewState& s, double& x, double& y) {
  int ww, wh;
  glfwGetWindowSize(window, &ww, &wh);
  x = ww > 0 ? x * s.renderWidth / ww : -1;
  y = wh > 0 ? y * s.renderHeight / wh : -1;
}

static void cursorCallback(GLFWwindow* window, double x, double y) {
  ViewState& s = *static_cast<ViewState*>(glfwGetWindowUserPointer(window));
  toRenderPixels(window, s, x, y);
  bool inside = x >= 0 && y >= 0 && x < s.renderWidth && y < s.renderHeight;
  s.cursorX = inside ? x : -1;
  s.cursorY = inside ? y : -1;
  if (s.dragging) {
    double dx = x - s.lastX, dy = y - s.lastY;
    if (s.draggingDivider) {
      s.divider = float(std::clamp(x / s.renderWidth, 0.02, 0.98));
    } else { // orbit around the target: a full drag across the image is half a turn
      s.camera.yaw -= float(dx / s.renderWidth) * glm::pi<float>();
      s.camera.pitch = std::clamp(s.camera.pitch + float(dy / s.renderHeight) * glm::half_pi<float>(), -1.55f, 1.55f);
      s.cameraChanged = true;
    }
  }
  s.lastX = x;
  s.lastY = y;
}

static void buttonCallback(GLFWwindow* window, int button, int action, int) {
  if (button != GLFW_MOUSE_BUTTON_LEFT) return;
  ViewState& s = *static_cast<ViewState*>(glfwGetWindowUserPointer(window));
  if (action == GLFW_PRESS) {
    double x, y;
    glfwGetCursorPos(window, &x, &y);
    toRenderPixels(window, s, x, y);
    s.dragging = true;
    s.draggingDivider = s.right >= 0 && std::abs(x - s.divider * s.renderWidth) <= kDividerGrab;
    s.lastX = x;
    s.lastY = y;
  } else if (action == GLFW_RELEASE) {
    s.dragging = s.draggingDivider = false;
  }
}

static void scrollCallback(GLFWwindow* window, double, double dy) { // wheel: dolly towards the target
  ViewState& s = *static_cast<ViewState*>(glfwGetWindowUserPointer(window));
  s.camera.distance = std::clamp(s.camera.distance * std::pow(0.9f, float(dy)), 1e-3f, 1e5f);
  s.cameraChanged = true;
}

void initCamera(ViewState& s, const CameraDesc& camera) {
  s.camera.desc = s.home = camera;
  orbitFromDesc(s.camera);
}

void installInputCallbacks(GLFWwindow* window, ViewState& s) {
  glfwSetWindowUserPointer(window, &s);
  glfwSetKeyCallback(window, keyCallback);
  glfwSetCursorPosCallback(window, cursorCallback);
  glfwSetMouseButtonCallback(window, buttonCallback);
  glfwSetScrollCallback(window, scrollCallback);
}

bool takeCameraChange(ViewState& s, CameraDesc& camera) {
  if (!s.cameraChanged) return false;
  descFromOrbit(s.camera);
  camera = s.camera.desc;
  s.cameraChanged = false;
  return true;
}

// Speed scales with the distance to the target.
void moveCamera(GLFWwindow* window, ViewState& s, float dt) {
  glm::vec3 forward = -orbitDirection(s.camera);
  glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
  glm::vec3 move(0.0f);
  if (glfwGetKey(window, GLFW_KEY_W) == GLFW_PRESS) move += forward;
  if (glfwGetKey(window, GLFW_KEY_S) == GLFW_PRESS) move -= forward;
  if (glfwGetKey(window, GLFW_KEY_D) == GLFW_PRESS) move += right;
  if (glfwGetKey(window, GLFW_KEY_A) == GLFW_PRESS) move -= right;
  if (glfwGetKey(window, GLFW_KEY_E) == GLFW_PRESS) move.y += 1.0f;
  if (glfwGetKey(window, GLFW_KEY_Q) == GLFW_PRESS) move.y -= 1.0f;
  if (move == glm::vec3(0.0f)) return;
  float speed = std::max(s.camera.distance, 1.0f) * 0.5f * dt;
  if (glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS)
    speed *= 4.0f;
  s.camera.desc.target += glm::normalize(move) * speed;
  s.cameraChanged = true;
}

void printKeys() {
  std::printf("texfilter view: 1..9,0 filter 1-10, Shift+1..0 filter 11-20, Tab / Shift+Tab next / previous;\n"
              "  split: Ctrl+digit right filter, [ ] previous / next, R reference (supersample), T twin, X on/off,\n"
              "  drag the divider to move it; drag elsewhere orbits, wheel dollies, WASD moves, Q/E down / up,\n"
              "  Shift faster, Home resets; L lens on/off, + / - lens zoom; P screenshot; Esc quits.\n");
}

void updateTitle(GLFWwindow* window, const Scene& scene, const ViewState& s, double msLeft, double msRight,
                        const glm::vec2* probe) {
  char timing[64] = "";
  if (msLeft >= 0) {
    if (s.right >= 0) std::snprintf(timing, sizeof(timing), " - %.2f ms | %.2f ms", msLeft, msRight);
    else std::snprintf(timing, sizeof(timing), " - %.2f ms", msLeft);
  }
  char cursor[96] = "";
  if (probe && s.cursorX >= 0 && probe->x >= 0.0f) { // stats x < 0: no geometry under the cursor
    if (probe->y != tf::kNoLod) std::snprintf(cursor, sizeof(cursor), " - D %.2f, %.0f texels", probe->y, probe->x);
    else std::snprintf(cursor, sizeof(cursor), " - %.0f texels", probe->x);
  }
  std::string title = "texfilter view - " + scene.name + " - " + s.filters[s.left]->name;
  if (s.right >= 0) title += std::string(" | ") + s.filters[s.right]->name;
  title += timing;
  title += cursor;
  if (s.lens) title += " - lens " + std::to_string(s.lensZoom) + "x";
  glfwSetWindowTitle(window, title.c_str());
}

