// viewer.cpp — `texfilter view`: a GLFW window over the same Renderer as the offscreen path.
//
// Each frame draws the filter (and, split screen, a second one right of the divider) into the
// Renderer's RGBA32F target with recordFilterDraw, copies it to a "display" RGBA32F image, adds
// the overlays there with blits (divider, zoom lens: an 8x nearest-neighbour inset of the texels
// under the cursor, its frame), then blits the display image to the swapchain image (the blit
// converts linear float to the swapchain's sRGB format). Screenshots read the display image back:
// linear floats, written with writeImage like every other image of the suite.
//
// Hot reload (when built with glslang-dev): the shader sources' mtimes are polled; a changed file
// recompiles the shaders that include it (glslang C++ API, shader_compiler.h) and swaps them in
// with replaceShader; a compile error is printed as file:line and the previous shader keeps
// running. glfwInit is called here only: the offscreen commands never touch GLFW.
#include "commands/viewer.h"

#include "gpu/filters.h"
#include "core/image_io.h"
#include "shared.h"
#ifdef TEXFILTER_HOT_RELOAD
#include "gpu/shader_compiler.h"
#endif

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>

namespace fs = std::filesystem;

static constexpr VkFormat kDisplayFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
static constexpr int kLensSize = 192;    // lens inset size in render pixels
static constexpr int kDividerGrab = 8;   // a drag starting this close to the divider moves it
static constexpr int kQueries = 3;       // timestamps: before A, between A and B, after B

// SIGINT / SIGTERM end the viewer like Esc does: cleanly (validation checked, --screenshot written).
static volatile std::sig_atomic_t gStopRequested = 0;
static void onStopSignal(int) { gStopRequested = 1; }

// ---------------------------------------------------------------------------------------------
// Window state, written by the GLFW callbacks.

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

static int filterIndex(const ViewState& s, const std::string& name) {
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

// WASD (and Q/E down/up, Shift 4x) move eye and target together; speed scales with the distance.
static void moveCamera(GLFWwindow* window, ViewState& s, float dt) {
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

static void printKeys() {
  std::printf("texfilter view: 1..9,0 filter 1-10, Shift+1..0 filter 11-20, Tab / Shift+Tab next / previous;\n"
              "  split: Ctrl+digit right filter, [ ] previous / next, R reference (supersample), T twin, X on/off,\n"
              "  drag the divider to move it; drag elsewhere orbits, wheel dollies, WASD moves, Q/E down / up,\n"
              "  Shift faster, Home resets; L lens on/off, + / - lens zoom; P screenshot; Esc quits.\n");
}

// ---------------------------------------------------------------------------------------------
// Swapchain.

struct Swapchain {
  VkSwapchainKHR swapchain = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent = {};
  std::vector<VkImage> images;
  std::vector<VkSemaphore> presentReady; // one per image: signalled by the frame's submit
};

static bool chooseSurfaceFormat(const Device& device, VkSurfaceKHR surface, VkSurfaceFormatKHR& chosen, std::string& error) {
  uint32_t count = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical, surface, &count, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(count);
  vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical, surface, &count, formats.data());
  auto blittable = [&](VkFormat format) {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(device.physical, format, &props);
    return (props.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT) != 0;
  };
  // sRGB first: the blit encodes the linear floats as sRGB, as writeImage does for PNGs.
  for (int pass = 0; pass < 2; ++pass)
    for (const VkSurfaceFormatKHR& f : formats) {
      bool srgb = f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB;
      if ((pass == 0 ? srgb : true) && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR && blittable(f.format)) {
        chosen = f;
        return true;
      }
    }
  error = "the window surface offers no format that can be a blit destination";
  return false;
}

static void destroySwapchain(Swapchain& sc, const Device& device);

static bool createSwapchain(Swapchain& sc, const Device& device, VkSurfaceKHR surface, GLFWwindow* window, std::string& error) {
  VkSurfaceCapabilitiesKHR caps;
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device.physical, surface, &caps));
  if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT)) {
    error = "the window surface's images cannot be transfer destinations";
    return false;
  }
  VkSurfaceFormatKHR format;
  if (!chooseSurfaceFormat(device, surface, format, error)) return false;
  VkExtent2D extent = caps.currentExtent;
  if (extent.width == UINT32_MAX) {
    int w, h;
    glfwGetFramebufferSize(window, &w, &h);
    extent = {uint32_t(w), uint32_t(h)};
  }
  extent.width = std::clamp(extent.width, caps.minImageExtent.width, caps.maxImageExtent.width);
  extent.height = std::clamp(extent.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  if (extent.width == 0 || extent.height == 0) { // minimized: no swapchain until it has a size again
    destroySwapchain(sc, device);                  // (the caller has waited for the device)
    return true;
  }

  VkSwapchainCreateInfoKHR info = {VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = surface;
  info.minImageCount = caps.maxImageCount ? std::min(caps.minImageCount + 1, caps.maxImageCount) : caps.minImageCount + 1;
  info.imageFormat = format.format;
  info.imageColorSpace = format.colorSpace;
  info.imageExtent = extent;
  info.imageArrayLayers = 1;
  info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                            ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                            : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
  info.presentMode = VK_PRESENT_MODE_FIFO_KHR; // always supported; vsync keeps an idle viewer cheap
  info.clipped = VK_TRUE;
  info.oldSwapchain = sc.swapchain;
  VkSwapchainKHR created;
  VK_CHECK(vkCreateSwapchainKHR(device.device, &info, nullptr, &created));
  if (sc.swapchain) vkDestroySwapchainKHR(device.device, sc.swapchain, nullptr);
  for (VkSemaphore semaphore : sc.presentReady) vkDestroySemaphore(device.device, semaphore, nullptr);
  sc.swapchain = created;
  sc.format = format.format;
  sc.extent = extent;
  uint32_t count = 0;
  vkGetSwapchainImagesKHR(device.device, sc.swapchain, &count, nullptr);
  sc.images.resize(count);
  vkGetSwapchainImagesKHR(device.device, sc.swapchain, &count, sc.images.data());
  sc.presentReady.resize(count);
  VkSemaphoreCreateInfo semaphoreInfo = {VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  for (VkSemaphore& semaphore : sc.presentReady) VK_CHECK(vkCreateSemaphore(device.device, &semaphoreInfo, nullptr, &semaphore));
  return true;
}

static void destroySwapchain(Swapchain& sc, const Device& device) {
  for (VkSemaphore semaphore : sc.presentReady) vkDestroySemaphore(device.device, semaphore, nullptr);
  if (sc.swapchain) vkDestroySwapchainKHR(device.device, sc.swapchain, nullptr);
  sc = Swapchain{};
}

// ---------------------------------------------------------------------------------------------
// Hot reload.

struct HotReload {
  bool enabled = false;
  std::string sourceDir;                               // shaders/ of the source tree
  std::map<std::string, fs::file_time_type> mtimes;    // watched file -> mtime (min() when missing)
  std::map<std::string, std::vector<std::string>> deps; // shader name -> files it read (known after a compile)
  double nextPoll = 0;
};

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

static void initHotReload(HotReload& hr) {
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

// Recompiles the shaders that read a changed file; swaps in each that compiles.
static void pollHotReload(HotReload& hr, Renderer& renderer, double now) {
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
      std::fprintf(stderr, "%stexfilter view: hot reload: %s failed to compile; the previous shader keeps running\n",
                   result.log.c_str(), name.c_str());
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

// ---------------------------------------------------------------------------------------------
// The frame.

struct Overlay {
  Image display;  // RGBA32F: the rendered image plus overlays; blitted to the swapchain
  Image palette;  // 2x1 RGBA32F: white, black; blitted to rectangles for the divider and lens frame
};

static void createOverlay(Overlay& o, const Device& device, int width, int height) {
  createImage(o.display, device, width, height, 1, kDisplayFormat,
              VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
  createImage(o.palette, device, 2, 1, 1, kDisplayFormat, VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
  Buffer staging;
  float texels[8] = {1, 1, 1, 1, 0, 0, 0, 1};
  createBuffer(staging, device, sizeof(texels), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  std::memcpy(staging.mapped, texels, sizeof(texels));
  VkCommandBuffer cmd = beginOneTimeCommands(device);
  transitionImage(cmd, o.palette.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
  VkBufferImageCopy copy = {};
  copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  copy.imageExtent = {2, 1, 1};
  vkCmdCopyBufferToImage(cmd, staging.buffer, o.palette.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
  transitionImage(cmd, o.palette.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  endOneTimeCommands(device, cmd);
  destroyBuffer(staging, device);
}

static void transferBarrier(VkCommandBuffer cmd) { // orders overlapping transfer writes
  VkMemoryBarrier barrier = {VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

static VkImageBlit blitRegion(int sx0, int sy0, int sx1, int sy1, int dx0, int dy0, int dx1, int dy1) {
  VkImageBlit blit = {};
  blit.srcSubresource = blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.srcOffsets[0] = {sx0, sy0, 0};
  blit.srcOffsets[1] = {sx1, sy1, 1};
  blit.dstOffsets[0] = {dx0, dy0, 0};
  blit.dstOffsets[1] = {dx1, dy1, 1};
  return blit;
}

// A solid rectangle on the display image (palette texel 0 white, 1 black).
static void fillRect(VkCommandBuffer cmd, const Overlay& o, int texel, int x0, int y0, int x1, int y1) {
  x0 = std::clamp(x0, 0, int(o.display.width)), x1 = std::clamp(x1, 0, int(o.display.width));
  y0 = std::clamp(y0, 0, int(o.display.height)), y1 = std::clamp(y1, 0, int(o.display.height));
  if (x0 >= x1 || y0 >= y1) return;
  VkImageBlit blit = blitRegion(texel, 0, texel + 1, 1, x0, y0, x1, y1);
  vkCmdBlitImage(cmd, o.palette.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, o.display.image,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_NEAREST);
}

static void frameRect(VkCommandBuffer cmd, const Overlay& o, int x0, int y0, int x1, int y1) {
  fillRect(cmd, o, 1, x0 - 2, y0 - 2, x1 + 2, y0); // black outer, white inner line: visible anywhere
  fillRect(cmd, o, 1, x0 - 2, y1, x1 + 2, y1 + 2);
  fillRect(cmd, o, 1, x0 - 2, y0, x0, y1);
  fillRect(cmd, o, 1, x1, y0, x1 + 2, y1);
  transferBarrier(cmd);
  fillRect(cmd, o, 0, x0 - 1, y0 - 1, x1 + 1, y0);
  fillRect(cmd, o, 0, x0 - 1, y1, x1 + 1, y1 + 1);
  fillRect(cmd, o, 0, x0 - 1, y0, x0, y1);
  fillRect(cmd, o, 0, x1, y0, x1 + 1, y1);
}

// Draws the filters into the Renderer's targets and composes the display image (layouts at the
// end: renderer colour TRANSFER_SRC, stats TRANSFER_SRC, display TRANSFER_SRC).
static bool recordScene(VkCommandBuffer cmd, Renderer& r, const Overlay& o, const ViewState& s,
                        const RenderSettings& settings, VkQueryPool queries, std::string& error) {
  recordTargetsForDrawing(r, cmd);

  int w = r.width, h = r.height;
  int split = s.right >= 0 ? std::clamp(int(std::lround(s.divider * w)), 1, w - 1) : w;
  if (queries) {
    vkCmdResetQueryPool(cmd, queries, 0, kQueries);
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, queries, 0);
  }
  if (!recordFilterDraw(r, cmd, *s.filters[s.left], settings, {{0, 0}, {uint32_t(split), uint32_t(h)}}, true, error))
    return false;
  if (queries) vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queries, 1);
  if (s.right >= 0 &&
      !recordFilterDraw(r, cmd, *s.filters[s.right], settings, {{split, 0}, {uint32_t(w - split), uint32_t(h)}}, true, error))
    return false;
  if (queries) vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queries, 2);

  // Compose: copy the image, then the divider, then the lens and its frame.
  transitionImage(cmd, r.color.image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  transitionImage(cmd, r.stats.image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  transitionImage(cmd, o.display.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
  VkImageCopy copy = {};
  copy.srcSubresource = copy.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  copy.extent = {uint32_t(w), uint32_t(h), 1};
  vkCmdCopyImage(cmd, r.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, o.display.image,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
  transferBarrier(cmd);
  if (s.right >= 0) {
    fillRect(cmd, o, 1, split - 1, 0, split + 1, h);
    transferBarrier(cmd);
    fillRect(cmd, o, 0, split, 0, split + 1, h);
    transferBarrier(cmd);
  }
  if (s.lens && s.cursorX >= 0) {
    // Source: lensSize / zoom pixels around the cursor; destination: the lens, centred on the
    // cursor and kept inside the image. Nearest: every pixel becomes a zoom x zoom block.
    int size = std::min({kLensSize, w - 8, h - 8});
    int src = std::max(size / s.lensZoom, 1);
    size = src * s.lensZoom;
    if (size >= 4) {
      int cx = int(s.cursorX), cy = int(s.cursorY);
      int sx = std::clamp(cx - src / 2, 0, w - src), sy = std::clamp(cy - src / 2, 0, h - src);
      int dx = std::clamp(cx - size / 2, 2, w - size - 2), dy = std::clamp(cy - size / 2, 2, h - size - 2);
      VkImageBlit blit = blitRegion(sx, sy, sx + src, sy + src, dx, dy, dx + size, dy + size);
      vkCmdBlitImage(cmd, r.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, o.display.image,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_NEAREST);
      frameRect(cmd, o, dx, dy, dx + size, dy + size);
    }
  }
  transitionImage(cmd, o.display.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  return true;
}

// Copies the display image to renderer.readback (bytes [0, 16 W H)) and the stats texel under the
// cursor right after it, for the screenshot and the title's probe.
static void recordReadbacks(VkCommandBuffer cmd, Renderer& r, const Overlay& o, const ViewState& s, bool screenshot) {
  VkBufferImageCopy copy = {};
  copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  if (screenshot) {
    copy.imageExtent = {o.display.width, o.display.height, 1};
    vkCmdCopyImageToBuffer(cmd, o.display.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.readback.buffer, 1, &copy);
  }
  if (s.cursorX >= 0) {
    copy.bufferOffset = VkDeviceSize(r.width) * r.height * 16;
    copy.imageOffset = {int(s.cursorX), int(s.cursorY), 0};
    copy.imageExtent = {1, 1, 1};
    vkCmdCopyImageToBuffer(cmd, r.stats.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.readback.buffer, 1, &copy);
    copy.bufferOffset += 16;
    vkCmdCopyImageToBuffer(cmd, r.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.readback.buffer, 1, &copy);
  }
  VkMemoryBarrier barrier = {VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

// Display image -> swapchain image (scaled if the window is not the render size; the blit
// converts RGBA32F linear to the swapchain's 8-bit sRGB).
static void recordPresentBlit(VkCommandBuffer cmd, const Overlay& o, const Swapchain& sc, uint32_t index) {
  transitionImage(cmd, sc.images[index], VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
  VkImageBlit blit = blitRegion(0, 0, int(o.display.width), int(o.display.height), 0, 0, int(sc.extent.width),
                                int(sc.extent.height));
  vkCmdBlitImage(cmd, o.display.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, sc.images[index],
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_NEAREST);
  transitionImage(cmd, sc.images[index], VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
}

static bool saveScreenshot(const Renderer& r, const std::string& path) {
  ImageF image;
  image.width = r.width;
  image.height = r.height;
  image.pixels.resize(size_t(r.width) * r.height);
  std::memcpy(image.pixels.data(), r.readback.mapped, image.pixels.size() * 16);
  std::string error;
  if (!writeImage(image, path, error)) {
    std::fprintf(stderr, "texfilter: %s\n", error.c_str());
    return false;
  }
  std::printf("texfilter view: wrote %s\n", path.c_str());
  return true;
}

static void updateTitle(GLFWwindow* window, const Scene& scene, const ViewState& s, double msLeft, double msRight,
                        const float* probe) {
  char timing[64] = "";
  if (msLeft >= 0) {
    if (s.right >= 0) std::snprintf(timing, sizeof(timing), " - %.2f ms | %.2f ms", msLeft, msRight);
    else std::snprintf(timing, sizeof(timing), " - %.2f ms", msLeft);
  }
  char cursor[96] = "";
  if (probe && s.cursorX >= 0 && probe[0] >= 0.0f) { // stats x < 0: no geometry under the cursor
    if (probe[1] > -999.0f) std::snprintf(cursor, sizeof(cursor), " - D %.2f, %.0f texels", probe[1], probe[0]);
    else std::snprintf(cursor, sizeof(cursor), " - %.0f texels", probe[0]);
  }
  std::string title = "texfilter view - " + scene.name + " - " + s.filters[s.left]->name;
  if (s.right >= 0) title += std::string(" | ") + s.filters[s.right]->name;
  title += timing;
  title += cursor;
  if (s.lens) title += " - lens " + std::to_string(s.lensZoom) + "x";
  glfwSetWindowTitle(window, title.c_str());
}

// ---------------------------------------------------------------------------------------------

int runView(ViewCommand& command, const std::string& deviceName) {
  Scene scene;
  if (!loadSceneForCommand(scene, command.common)) return kExitBadInput;
  ViewState state;
  for (const FilterInfo& f : allFilters()) state.filters.push_back(&f);
  state.left = filterIndex(state, command.filter);
  state.right = command.split.empty() ? -1 : filterIndex(state, command.split);
  std::string error;
  if (!findFilter(command.filter, error) || (!command.split.empty() && !findFilter(command.split, error))) {
    std::fprintf(stderr, "texfilter: view: %s\n", error.c_str());
    return kExitBadInput;
  }
  state.lastRight = state.right;
  if (command.frames < 0) {
    std::fprintf(stderr, "texfilter: view: --frames %d: expected a count >= 0\n", command.frames);
    return kExitBadInput;
  }
  if (!command.screenshot.empty() && !hasImageExtension(command.screenshot)) {
    std::fprintf(stderr, "texfilter: view: --screenshot %s: expected a .png or .exr file name\n", command.screenshot.c_str());
    return kExitBadInput;
  }

  // The window system first: its instance extensions go into the Vulkan instance.
  glfwSetErrorCallback([](int code, const char* description) {
    std::fprintf(stderr, "texfilter: view: GLFW error 0x%x: %s\n", code, description);
  });
  if (!glfwInit()) {
    std::fprintf(stderr, "texfilter: view: cannot initialise GLFW (no display? try xvfb-run)\n");
    return kExitFailure;
  }
  if (!glfwVulkanSupported()) {
    std::fprintf(stderr, "texfilter: view: GLFW finds no Vulkan loader with window-system support\n");
    glfwTerminate();
    return kExitNoDevice;
  }
  uint32_t extensionCount = 0;
  const char** extensions = glfwGetRequiredInstanceExtensions(&extensionCount);
  Device device;
  if (!openDevice(device, deviceName, true, std::vector<const char*>(extensions, extensions + extensionCount))) {
    glfwTerminate();
    return kExitNoDevice;
  }
  Renderer renderer;
  if (!createRenderer(renderer, device, scene, scene.width, scene.height, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    glfwTerminate();
    return closeDevice(device, kExitBadInput);
  }
  state.renderWidth = renderer.width;
  state.renderHeight = renderer.height;
  state.camera.desc = state.home = scene.camera;
  orbitFromDesc(state.camera);

  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  GLFWwindow* window = glfwCreateWindow(scene.width, scene.height, "texfilter view", nullptr, nullptr);
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  int exitCode = kExitOk;
  Swapchain swapchain;
  Overlay overlay;
  VkQueryPool queries = VK_NULL_HANDLE;
  VkSemaphore acquired = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkBool32 presentable = VK_FALSE;
  double lastMsLeft = -1, lastMsRight = -1; // draw times of the last frame (timestamp queries)
  int frameCount = 0;
  if (!window) {
    std::fprintf(stderr, "texfilter: view: cannot create a window\n");
    exitCode = kExitFailure;
  } else if (glfwCreateWindowSurface(device.instance, window, nullptr, &surface) != VK_SUCCESS) {
    std::fprintf(stderr, "texfilter: view: cannot create a Vulkan surface for the window\n");
    exitCode = kExitFailure;
  } else if (vkGetPhysicalDeviceSurfaceSupportKHR(device.physical, device.queueFamily, surface, &presentable),
             !presentable) {
    std::fprintf(stderr, "texfilter: view: %s cannot present to this window\n", device.properties.deviceName);
    exitCode = kExitNoDevice;
  } else if (!createSwapchain(swapchain, device, surface, window, error)) {
    std::fprintf(stderr, "texfilter: view: %s\n", error.c_str());
    exitCode = kExitFailure;
  }

  if (exitCode == kExitOk) {
    glfwSetWindowUserPointer(window, &state);
    glfwSetKeyCallback(window, keyCallback);
    glfwSetCursorPosCallback(window, cursorCallback);
    glfwSetMouseButtonCallback(window, buttonCallback);
    glfwSetScrollCallback(window, scrollCallback);
    createOverlay(overlay, device, renderer.width, renderer.height);
    if (device.timestamps) {
      VkQueryPoolCreateInfo queryInfo = {VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
      queryInfo.queryType = VK_QUERY_TYPE_TIMESTAMP;
      queryInfo.queryCount = kQueries;
      VK_CHECK(vkCreateQueryPool(device.device, &queryInfo, nullptr, &queries));
    }
    VkSemaphoreCreateInfo semaphoreInfo = {VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VK_CHECK(vkCreateSemaphore(device.device, &semaphoreInfo, nullptr, &acquired));
    VkFenceCreateInfo fenceInfo = {VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    fenceInfo.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    VK_CHECK(vkCreateFence(device.device, &fenceInfo, nullptr, &fence));
    VkCommandBufferAllocateInfo allocInfo = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    allocInfo.commandPool = device.commandPool;
    allocInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    allocInfo.commandBufferCount = 1;
    VK_CHECK(vkAllocateCommandBuffers(device.device, &allocInfo, &cmd));
    if (command.frames == 0) printKeys();
    HotReload hotReload;
    initHotReload(hotReload);
    std::fflush(stdout);

    // One frame in flight: record, submit, present; the next frame waits for the fence, reads
    // the timestamps and the probe, then records again. The last frame (--frames N, Esc, window
    // closed, SIGINT / SIGTERM) is read back for --screenshot before the loop ends.
    std::signal(SIGINT, onStopSignal);
    std::signal(SIGTERM, onStopSignal);
    bool submitted = false, probed = false, wantScreenshot = false, done = false;
    double msLeft = -1, msRight = -1, lastTitle = -1, lastTime = glfwGetTime();
    int frame = 0;
    for (;;) {
      glfwPollEvents();
      double now = glfwGetTime();
      moveCamera(window, state, float(std::min(now - lastTime, 0.1)));
      lastTime = now;
      pollHotReload(hotReload, renderer, now);

      VK_CHECK(vkWaitForFences(device.device, 1, &fence, VK_TRUE, UINT64_MAX));
      if (submitted) {
        if (queries) {
          uint64_t stamps[kQueries];
          VK_CHECK(vkGetQueryPoolResults(device.device, queries, 0, kQueries, sizeof(stamps), stamps, 8,
                                         VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
          double period = device.properties.limits.timestampPeriod * 1e-6;
          msLeft = double(stamps[1] - stamps[0]) * period;
          msRight = double(stamps[2] - stamps[1]) * period;
          lastMsLeft = msLeft, lastMsRight = msRight;
        }
        frameCount = frame;
        if (wantScreenshot) {
          std::string path = command.screenshot.empty() ? "texfilter-view.png" : command.screenshot;
          if (!saveScreenshot(renderer, path)) exitCode = kExitFailure;
          wantScreenshot = false;
        }
      }
      if (done || exitCode != kExitOk) break;
      bool stop = glfwWindowShouldClose(window) || gStopRequested;
      if (stop && (command.screenshot.empty() || !submitted)) break;
      if (now - lastTitle > 0.25 || state.titleDirty) {
        const float* probe = probed ? reinterpret_cast<const float*>(static_cast<const uint8_t*>(renderer.readback.mapped) +
                                                                     size_t(renderer.width) * renderer.height * 16)
                                    : nullptr;
        updateTitle(window, scene, state, msLeft, msRight, probe);
        lastTitle = now;
        state.titleDirty = false;
      }
      if (state.cameraChanged) {
        descFromOrbit(state.camera);
        renderer.viewProj = cameraViewProj(state.camera.desc, float(renderer.width) / float(renderer.height));
        state.cameraChanged = false;
      }
      if (!swapchain.swapchain) { // minimized
        if (stop) break;
        glfwWaitEventsTimeout(0.25);
        if (!createSwapchain(swapchain, device, surface, window, error)) { exitCode = kExitFailure; break; }
        continue;
      }

      uint32_t imageIndex;
      VkResult acquire = vkAcquireNextImageKHR(device.device, swapchain.swapchain, UINT64_MAX, acquired, VK_NULL_HANDLE, &imageIndex);
      if (acquire == VK_ERROR_OUT_OF_DATE_KHR) {
        VK_CHECK(vkDeviceWaitIdle(device.device));
        if (!createSwapchain(swapchain, device, surface, window, error)) { exitCode = kExitFailure; break; }
        continue;
      }
      if (acquire != VK_SUBOPTIMAL_KHR) VK_CHECK(acquire);

      bool lastFrame = stop || (command.frames > 0 && frame + 1 >= command.frames);
      wantScreenshot = (lastFrame && !command.screenshot.empty()) || state.screenshotRequested;
      state.screenshotRequested = false;
      VK_CHECK(vkResetCommandBuffer(cmd, 0));
      VkCommandBufferBeginInfo begin = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
      begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
      VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
      if (!recordScene(cmd, renderer, overlay, state, command.common.settings, queries, error)) {
        std::fprintf(stderr, "texfilter: view: %s\n", error.c_str());
        exitCode = kExitBadInput;
        VK_CHECK(vkEndCommandBuffer(cmd));
        break;
      }
      recordReadbacks(cmd, renderer, overlay, state, wantScreenshot);
      probed = state.cursorX >= 0;
      recordPresentBlit(cmd, overlay, swapchain, imageIndex);
      VK_CHECK(vkEndCommandBuffer(cmd));

      VK_CHECK(vkResetFences(device.device, 1, &fence));
      VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
      VkSubmitInfo submit = {VK_STRUCTURE_TYPE_SUBMIT_INFO};
      submit.waitSemaphoreCount = 1;
      submit.pWaitSemaphores = &acquired;
      submit.pWaitDstStageMask = &waitStage;
      submit.commandBufferCount = 1;
      submit.pCommandBuffers = &cmd;
      submit.signalSemaphoreCount = 1;
      submit.pSignalSemaphores = &swapchain.presentReady[imageIndex];
      VK_CHECK(vkQueueSubmit(device.queue, 1, &submit, fence));
      submitted = true;
      done = lastFrame;
      ++frame;

      VkPresentInfoKHR present = {VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
      present.waitSemaphoreCount = 1;
      present.pWaitSemaphores = &swapchain.presentReady[imageIndex];
      present.swapchainCount = 1;
      present.pSwapchains = &swapchain.swapchain;
      present.pImageIndices = &imageIndex;
      VkResult presented = vkQueuePresentKHR(device.queue, &present);
      if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) {
        VK_CHECK(vkDeviceWaitIdle(device.device));
        if (!createSwapchain(swapchain, device, surface, window, error)) { exitCode = kExitFailure; break; }
      } else {
        VK_CHECK(presented);
      }
    }
  }

  if (exitCode == kExitOk && state.left >= 0) { // what the title showed, for logs and tests
    std::printf("texfilter view: %d frames: %s", frameCount, state.filters[state.left]->name);
    if (state.right >= 0) std::printf(" | %s", state.filters[state.right]->name);
    if (lastMsLeft >= 0 && state.right >= 0) std::printf(": %.2f ms | %.2f ms", lastMsLeft, lastMsRight);
    else if (lastMsLeft >= 0) std::printf(": %.2f ms", lastMsLeft);
    std::printf("\n");
  }
  if (device.device) vkDeviceWaitIdle(device.device);
  if (cmd) vkFreeCommandBuffers(device.device, device.commandPool, 1, &cmd);
  if (fence) vkDestroyFence(device.device, fence, nullptr);
  if (acquired) vkDestroySemaphore(device.device, acquired, nullptr);
  if (queries) vkDestroyQueryPool(device.device, queries, nullptr);
  destroyImage(overlay.display, device);
  destroyImage(overlay.palette, device);
  destroySwapchain(swapchain, device);
  destroyRenderer(renderer);
  if (surface) vkDestroySurfaceKHR(device.instance, surface, nullptr);
  if (window) glfwDestroyWindow(window);
  exitCode = closeDevice(device, exitCode);
  glfwTerminate();
  return exitCode;
}
