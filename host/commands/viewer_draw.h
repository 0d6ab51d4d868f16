// viewer_draw.h — what one viewer frame records: the filters drawn into the Renderer's targets
// (split screen: a second filter right of the divider), copied to a "display" image with the
// overlays blitted on (divider, zoom lens and its frame), read back for the screenshot and the
// cursor probe, and blitted to the swapchain image.
#pragma once

#include "commands/viewer_input.h"
#include "commands/viewer_swapchain.h"
#include "gpu/render.h"

struct Overlay {
  Image display;  // RGBA32F: the rendered image plus overlays; blitted to the swapchain
  Image palette;  // 2x1 RGBA32F: white, black; blitted to rectangles for the divider and lens frame
};

/// Timestamps of a frame: before the left filter, between the two, after the right one.
inline constexpr uint32_t kFrameTimestamps = 3;

void createOverlay(Overlay& overlay, const Device& device, int width, int height);
void destroyOverlay(Overlay& overlay, const Device& device);

/// Draws the filters into the Renderer's targets and composes the display image (layouts at the
/// end: renderer colour TRANSFER_SRC, stats TRANSFER_SRC, display TRANSFER_SRC). Writes the
/// kFrameTimestamps timestamps when `queries` has a pool. Errors as recordFilterDraw.
bool recordScene(VkCommandBuffer commands, Renderer& renderer, const Overlay& overlay, const ViewState& state,
                 const RenderSettings& settings, const TimestampQueries& queries, std::string& error);

/// Copies the display image (screenshot = true) and the stats texel under the cursor into the
/// renderer's readback buffer, where its ReadbackLayout puts colour and stats.
void recordReadbacks(VkCommandBuffer commands, Renderer& renderer, const Overlay& overlay, const ViewState& state,
                     bool screenshot);

/// Blits the display image to swapchain image `index` (scaled to the window; the blit converts
/// linear RGBA32F to the swapchain's sRGB) and leaves it PRESENT_SRC.
void recordPresentBlit(VkCommandBuffer commands, const Overlay& overlay, const Swapchain& swapchain, uint32_t index);

/// Writes the display image that recordReadbacks copied (linear floats, writeImage's formats).
bool saveScreenshot(const Renderer& renderer, const std::string& path);
