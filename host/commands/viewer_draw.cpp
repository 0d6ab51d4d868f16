// viewer_draw.cpp — the commands of one viewer frame: filters, overlays, readbacks, present blit.
#include "commands/viewer_draw.h"

#include "core/errors.h"
#include "core/image_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

static constexpr VkFormat kDisplayFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
static constexpr int kLensSize = 192; // lens inset size in render pixels

void createOverlay(Overlay& o, const Device& device, int width, int height) {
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

void destroyOverlay(Overlay& o, const Device& device) {
  destroyImage(o.display, device);
  destroyImage(o.palette, device);
}

static void transferBarrier(VkCommandBuffer cmd) { // orders overlapping transfer writes
  memoryBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT);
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

// The zoom lens: lensSize / zoom pixels around the cursor, blitted nearest (every pixel becomes a
// zoom x zoom block) into the lens, centred on the cursor and kept inside the image, then framed.
static void recordLens(VkCommandBuffer cmd, const Renderer& r, const Overlay& o, const ViewState& s) {
  int w = r.width, h = r.height;
  int size = std::min({kLensSize, w - 8, h - 8});
  int src = std::max(size / s.lensZoom, 1);
  size = src * s.lensZoom;
  if (size < 4) return;
  int cx = int(s.cursorX), cy = int(s.cursorY);
  int sx = std::clamp(cx - src / 2, 0, w - src), sy = std::clamp(cy - src / 2, 0, h - src);
  int dx = std::clamp(cx - size / 2, 2, w - size - 2), dy = std::clamp(cy - size / 2, 2, h - size - 2);
  VkImageBlit blit = blitRegion(sx, sy, sx + src, sy + src, dx, dy, dx + size, dy + size);
  vkCmdBlitImage(cmd, r.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, o.display.image,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_NEAREST);
  frameRect(cmd, o, dx, dy, dx + size, dy + size);
}

bool recordScene(VkCommandBuffer cmd, Renderer& r, const Overlay& o, const ViewState& s, const RenderSettings& settings,
                 const TimestampQueries& queries, std::string& error) {
  recordTargetsForDrawing(r, cmd);

  int w = r.width, h = r.height;
  int split = s.right >= 0 ? std::clamp(int(std::lround(s.divider * w)), 1, w - 1) : w;
  if (queries.pool) {
    resetTimestamps(cmd, queries);
    writeTimestamp(cmd, queries, 0, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
  }
  if (!recordFilterDraw(r, cmd, *s.filters[s.left], settings, {{0, 0}, {uint32_t(split), uint32_t(h)}}, true, error))
    return false;
  if (queries.pool) writeTimestamp(cmd, queries, 1, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
  if (s.right >= 0 &&
      !recordFilterDraw(r, cmd, *s.filters[s.right], settings, {{split, 0}, {uint32_t(w - split), uint32_t(h)}}, true, error))
    return false;
  if (queries.pool) writeTimestamp(cmd, queries, 2, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);

  // Compose: copy the image, then the divider, then the lens and its frame.
  recordTargetsForCopy(r, cmd);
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
  if (s.lens && s.cursorX >= 0) recordLens(cmd, r, o, s);
  transitionImage(cmd, o.display.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  return true;
}

void recordReadbacks(VkCommandBuffer cmd, Renderer& r, const Overlay& o, const ViewState& s, bool screenshot) {
  if (screenshot) // the display image has the colour target's size and format
    copyImageToBuffer(cmd, o.display.image, r.readback.buffer, r.readbackLayout.colorOffset, {0, 0},
                      {o.display.width, o.display.height});
  if (s.cursorX >= 0)
    copyImageToBuffer(cmd, r.stats.image, r.readback.buffer, r.readbackLayout.statsOffset,
                      {int(s.cursorX), int(s.cursorY)}, {1, 1});
  hostReadBarrier(cmd);
}

void recordPresentBlit(VkCommandBuffer cmd, const Overlay& o, const Swapchain& sc, uint32_t index) {
  transitionImage(cmd, sc.images[index], VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
  VkImageBlit blit = blitRegion(0, 0, int(o.display.width), int(o.display.height), 0, 0, int(sc.extent.width),
                                int(sc.extent.height));
  vkCmdBlitImage(cmd, o.display.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, sc.images[index],
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_NEAREST);
  transitionImage(cmd, sc.images[index], VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
}

bool saveScreenshot(const Renderer& r, const std::string& path) {
  ImageF image;
  readbackColor(r, image);
  std::string error;
  if (!writeImage(image, path, error)) {
    printError(error);
    return false;
  }
  std::printf("texfilter view: wrote %s\n", path.c_str());
  return true;
}

