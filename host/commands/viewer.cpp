// viewer.cpp — `texfilter view`: a GLFW window over the same Renderer as the offscreen path.
//
// Each frame draws the filter (and, split screen, a second one right of the divider) into the
// Renderer's RGBA32F target with recordFilterDraw, copies it to a "display" RGBA32F image, adds
// the overlays there with blits (divider, zoom lens: an 8x nearest-neighbour inset of the texels
// under the cursor, its frame), then blits the display image to the swapchain image (the blit
// converts linear float to the swapchain's sRGB format). Screenshots read the display image back:
// linear floats, written with writeImage like every other image of the suite.
//
// This file is the command and its frame loop; the frame's commands are in viewer_draw.cpp, keys
// and camera in viewer_input.cpp, the swapchain in viewer_swapchain.cpp, shader hot reload in
// viewer_hot_reload.cpp. glfwInit is called here only: the offscreen commands never touch GLFW.
#include "commands/viewer.h"

#include "commands/viewer_draw.h"
#include "commands/viewer_hot_reload.h"
#include "commands/viewer_input.h"
#include "commands/viewer_swapchain.h"
#include "core/image_io.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <csignal>
#include <cstdio>

// SIGINT / SIGTERM end the viewer like Esc does: cleanly (validation checked, --screenshot written).
static volatile std::sig_atomic_t gStopRequested = 0;
static void onStopSignal(int) { gStopRequested = 1; }

/// Everything the frame loop works with. One frame in flight: record, submit, present; the next
/// frame waits for the fence, reads the timestamps and the probe, then records again.
struct Viewer {
  const ViewCommand* command = nullptr;
  RenderSession* session = nullptr;
  ViewState state;
  GLFWwindow* window = nullptr;
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  Swapchain swapchain;
  Overlay overlay;
  TimestampQueries queries;  // kFrameTimestamps
  VkSemaphore acquired = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  HotReload hotReload;
  // The loop.
  int frame = 0;             // frames submitted
  int framesShown = 0;       // frames finished (the summary line's count)
  bool submitted = false;    // a frame is (or was) in flight
  bool probed = false;       // the in-flight frame reads back the stats under the cursor
  bool wantScreenshot = false;
  bool done = false;         // the last frame is submitted
  double msLeft = -1, msRight = -1; // draw times of the last finished frame (timestamps)
  double lastTitle = -1, lastTime = 0;
  int exitCode = kExitOk;
};

// ---------------------------------------------------------------------------------------------
// Before the loop.

static bool checkViewOptions(const ViewCommand& command, ViewState& state) {
  for (const FilterInfo& f : allFilters()) state.filters.push_back(&f);
  std::string error;
  if (!findFilter(command.filter, error)) {
    printError("--filter: " + error);
    return false;
  }
  if (!command.split.empty() && !findFilter(command.split, error)) {
    printError("--split: " + error);
    return false;
  }
  state.left = filterIndex(state, command.filter);
  state.right = state.lastRight = command.split.empty() ? -1 : filterIndex(state, command.split);
  if (command.frames < 0) {
    printError("--frames " + std::to_string(command.frames) + ": expected a count >= 0");
    return false;
  }
  if (!command.screenshot.empty() && !hasImageExtension(command.screenshot)) {
    printError("--screenshot " + command.screenshot + ": expected a .png or .exr file name");
    return false;
  }
  return true;
}

// The window system first: its instance extensions go into the Vulkan instance.
static int startGlfw(DeviceOptions& options) {
  glfwSetErrorCallback([](int code, const char* description) {
    char text[32];
    std::snprintf(text, sizeof text, "GLFW error 0x%x: ", code);
    printError(text + std::string(description));
  });
  if (!glfwInit()) {
    printError("cannot initialise GLFW (no display? try xvfb-run)");
    return kExitFailure;
  }
  if (!glfwVulkanSupported()) {
    printError("GLFW finds no Vulkan loader with window-system support");
    glfwTerminate();
    return kExitNoDevice;
  }
  uint32_t count = 0;
  const char** extensions = glfwGetRequiredInstanceExtensions(&count);
  options.instanceExtensions.assign(extensions, extensions + count);
  options.swapchain = true;
  return kExitOk;
}

/// The window, its surface and the first swapchain; returns an exit code.
static int openWindow(Viewer& v) {
  const Device& device = v.session->device;
  const Scene& scene = v.session->scene;
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  v.window = glfwCreateWindow(scene.width, scene.height, "texfilter view", nullptr, nullptr);
  if (!v.window) {
    printError("cannot create a window");
    return kExitFailure;
  }
  if (glfwCreateWindowSurface(device.instance, v.window, nullptr, &v.surface) != VK_SUCCESS) {
    printError("cannot create a Vulkan surface for the window");
    return kExitFailure;
  }
  VkBool32 presentable = VK_FALSE;
  vkGetPhysicalDeviceSurfaceSupportKHR(device.physical, device.queueFamily, v.surface, &presentable);
  if (!presentable) {
    printError(std::string(device.properties.deviceName) + " cannot present to this window");
    return kExitNoDevice;
  }
  std::string error;
  if (!createSwapchain(v.swapchain, device, v.surface, v.window, error)) {
    printError(error);
    return kExitFailure;
  }
  return kExitOk;
}

/// The overlay images, timestamps, the frame's semaphore, fence and command buffer.
static void createFrameResources(Viewer& v) {
  const Device& device = v.session->device;
  createOverlay(v.overlay, device, v.session->renderer.width, v.session->renderer.height);
  createTimestampQueries(v.queries, device, kFrameTimestamps);
  VkSemaphoreCreateInfo semaphoreInfo = {VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VK_CHECK(vkCreateSemaphore(device.device, &semaphoreInfo, nullptr, &v.acquired));
  VkFenceCreateInfo fenceInfo = {VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  fenceInfo.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  VK_CHECK(vkCreateFence(device.device, &fenceInfo, nullptr, &v.fence));
  v.cmd = allocateCommandBuffer(device);
}

// ---------------------------------------------------------------------------------------------
// The steps of one turn of the frame loop.

/// Events, WASD movement and hot reload; returns the time (seconds).
static double pollInput(Viewer& v) {
  glfwPollEvents();
  double now = glfwGetTime();
  moveCamera(v.window, v.state, float(std::min(now - v.lastTime, 0.1)));
  v.lastTime = now;
  pollHotReload(v.hotReload, v.session->renderer, now);
  return now;
}

/// Waits for the frame in flight; reads its draw times and writes its screenshot when asked.
static void finishFrame(Viewer& v) {
  const Device& device = v.session->device;
  VK_CHECK(vkWaitForFences(device.device, 1, &v.fence, VK_TRUE, UINT64_MAX));
  if (!v.submitted) return;
  if (v.queries.pool) {
    std::vector<uint64_t> stamps = readTimestamps(device, v.queries, kFrameTimestamps);
    v.msLeft = timestampMs(device, stamps[0], stamps[1]);
    v.msRight = timestampMs(device, stamps[1], stamps[2]);
  }
  v.framesShown = v.frame;
  if (v.wantScreenshot) {
    std::string path = v.command->screenshot.empty() ? "texfilter-view.png" : v.command->screenshot;
    if (!saveScreenshot(v.session->renderer, path)) v.exitCode = kExitFailure;
    v.wantScreenshot = false;
  }
}

/// The title at most every 0.25 s (or at once after a key); the camera after mouse or keys.
static void refreshView(Viewer& v, double now) {
  if (now - v.lastTitle > 0.25 || v.state.titleDirty) {
    // recordReadbacks copied the stats texel under the cursor to the start of the stats part.
    const glm::vec2* probe = v.probed ? readbackStats(v.session->renderer) : nullptr;
    updateTitle(v.window, v.session->scene, v.state, v.msLeft, v.msRight, probe);
    v.lastTitle = now;
    v.state.titleDirty = false;
  }
  Renderer& renderer = v.session->renderer;
  CameraDesc camera;
  if (takeCameraChange(v.state, camera))
    renderer.viewProj = cameraViewProj(camera, float(renderer.width) / float(renderer.height));
}

/// A new swapchain for the window's size (after the device is idle); false after an error.
static bool recreateSwapchain(Viewer& v) {
  const Device& device = v.session->device;
  VK_CHECK(vkDeviceWaitIdle(device.device));
  std::string error;
  if (createSwapchain(v.swapchain, device, v.surface, v.window, error)) return true;
  printError(error);
  v.exitCode = kExitFailure;
  return false;
}

/// The next swapchain image; false when there is none this turn (the swapchain was out of date
/// and is recreated, or recreating it failed: exitCode says which).
static bool acquireImage(Viewer& v, uint32_t& index) {
  VkResult result = vkAcquireNextImageKHR(v.session->device.device, v.swapchain.swapchain, UINT64_MAX, v.acquired,
                                          VK_NULL_HANDLE, &index);
  if (result == VK_ERROR_OUT_OF_DATE_KHR) {
    recreateSwapchain(v);
    return false;
  }
  if (result != VK_SUBOPTIMAL_KHR) VK_CHECK(result);
  return true;
}

/// Records the frame into v.cmd; false (exit 2) when a filter cannot be drawn with these settings.
static bool recordFrame(Viewer& v, uint32_t index, bool lastFrame) {
  Renderer& renderer = v.session->renderer;
  v.wantScreenshot = (lastFrame && !v.command->screenshot.empty()) || v.state.screenshotRequested;
  v.state.screenshotRequested = false;
  VK_CHECK(vkResetCommandBuffer(v.cmd, 0));
  VkCommandBufferBeginInfo begin = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(v.cmd, &begin));
  std::string error;
  if (!recordScene(v.cmd, renderer, v.overlay, v.state, v.command->common.settings, v.queries, error)) {
    printError(error);
    v.exitCode = kExitBadInput;
    VK_CHECK(vkEndCommandBuffer(v.cmd));
    return false;
  }
  recordReadbacks(v.cmd, renderer, v.overlay, v.state, v.wantScreenshot);
  v.probed = v.state.cursorX >= 0;
  recordPresentBlit(v.cmd, v.overlay, v.swapchain, index);
  VK_CHECK(vkEndCommandBuffer(v.cmd));
  return true;
}

/// Submits the frame (after the image is acquired; signals the image's present semaphore).
static void submitFrame(Viewer& v, uint32_t index, bool lastFrame) {
  const Device& device = v.session->device;
  VK_CHECK(vkResetFences(device.device, 1, &v.fence));
  VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
  VkSubmitInfo submit = {VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.waitSemaphoreCount = 1;
  submit.pWaitSemaphores = &v.acquired;
  submit.pWaitDstStageMask = &waitStage;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &v.cmd;
  submit.signalSemaphoreCount = 1;
  submit.pSignalSemaphores = &v.swapchain.presentReady[index];
  VK_CHECK(vkQueueSubmit(device.queue, 1, &submit, v.fence));
  v.submitted = true;
  v.done = lastFrame;
  ++v.frame;
}

/// Presents the image; a swapchain out of date (or suboptimal) is recreated. False after an error.
static bool presentFrame(Viewer& v, uint32_t index) {
  VkPresentInfoKHR present = {VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  present.waitSemaphoreCount = 1;
  present.pWaitSemaphores = &v.swapchain.presentReady[index];
  present.swapchainCount = 1;
  present.pSwapchains = &v.swapchain.swapchain;
  present.pImageIndices = &index;
  VkResult result = vkQueuePresentKHR(v.session->device.queue, &present);
  if (result == VK_ERROR_OUT_OF_DATE_KHR || result == VK_SUBOPTIMAL_KHR) return recreateSwapchain(v);
  VK_CHECK(result);
  return true;
}

/// The frame loop, until --frames N, Esc, the window closed, SIGINT / SIGTERM or an error. The
/// last frame is read back for --screenshot before the loop ends.
static void runFrames(Viewer& v) {
  for (;;) {
    double now = pollInput(v);
    finishFrame(v);
    if (v.done || v.exitCode != kExitOk) return;
    bool stop = glfwWindowShouldClose(v.window) || gStopRequested;
    if (stop && (v.command->screenshot.empty() || !v.submitted)) return;
    refreshView(v, now);
    if (!v.swapchain.swapchain) { // minimized: wait until the window has a size again
      if (stop) return;
      glfwWaitEventsTimeout(0.25);
      if (!recreateSwapchain(v)) return;
      continue;
    }
    uint32_t index;
    if (!acquireImage(v, index)) {
      if (v.exitCode != kExitOk) return;
      continue;
    }
    bool lastFrame = stop || (v.command->frames > 0 && v.frame + 1 >= v.command->frames);
    if (!recordFrame(v, index, lastFrame)) return;
    submitFrame(v, index, lastFrame);
    if (!presentFrame(v, index)) return;
  }
}

// ---------------------------------------------------------------------------------------------

/// What the title showed, for logs and tests: "texfilter view: N frames: left | right: ms | ms".
static void printSummary(const Viewer& v) {
  const ViewState& s = v.state;
  std::printf("texfilter view: %d frames: %s", v.framesShown, s.filters[s.left]->name);
  if (s.right >= 0) std::printf(" | %s", s.filters[s.right]->name);
  if (v.msLeft >= 0 && s.right >= 0) std::printf(": %.2f ms | %.2f ms", v.msLeft, v.msRight);
  else if (v.msLeft >= 0) std::printf(": %.2f ms", v.msLeft);
  std::printf("\n");
}

static void destroyViewer(Viewer& v) {
  const Device& device = v.session->device;
  vkDeviceWaitIdle(device.device);
  if (v.cmd) vkFreeCommandBuffers(device.device, device.commandPool, 1, &v.cmd);
  if (v.fence) vkDestroyFence(device.device, v.fence, nullptr);
  if (v.acquired) vkDestroySemaphore(device.device, v.acquired, nullptr);
  destroyTimestampQueries(v.queries, device);
  destroyOverlay(v.overlay, device);
  destroySwapchain(v.swapchain, device);
  if (v.surface) vkDestroySurfaceKHR(device.instance, v.surface, nullptr);
  if (v.window) glfwDestroyWindow(v.window);
}

int runView(ViewCommand& command, const std::string& deviceName) {
  Viewer v;
  v.command = &command;
  if (!checkViewOptions(command, v.state)) return kExitBadInput;
  bool glfwStarted = false;
  RendererRequest request;
  request.beforeDevice = [&](DeviceOptions& options) {
    int code = startGlfw(options);
    glfwStarted = code == kExitOk;
    return code;
  };
  RenderSession session;
  int code = openRenderer(session, command.common, deviceName, request);
  if (code != kExitOk) {
    if (glfwStarted) glfwTerminate();
    return code;
  }
  v.session = &session;
  v.state.renderWidth = session.renderer.width;
  v.state.renderHeight = session.renderer.height;
  initCamera(v.state, session.scene.camera);

  v.exitCode = openWindow(v);
  if (v.exitCode == kExitOk) {
    installInputCallbacks(v.window, v.state);
    createFrameResources(v);
    if (command.frames == 0) printKeys();
    initHotReload(v.hotReload);
    std::fflush(stdout);
    std::signal(SIGINT, onStopSignal);
    std::signal(SIGTERM, onStopSignal);
    v.lastTime = glfwGetTime();
    runFrames(v);
  }
  if (v.exitCode == kExitOk) printSummary(v);
  destroyViewer(v);
  code = closeRenderer(session, v.exitCode);
  glfwTerminate();
  return code;
}
