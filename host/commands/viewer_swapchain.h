// viewer_swapchain.h — the viewer's swapchain: images the display image is blitted to, one
// present semaphore per image; recreated when the window changes size.
#pragma once

#include "gpu/device.h"

#include <string>
#include <vector>

struct GLFWwindow;

struct Swapchain {
  VkSwapchainKHR swapchain = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent = {};
  std::vector<VkImage> images;
  std::vector<VkSemaphore> presentReady; // one per image: signalled by the frame's submit
};

/// Creates the swapchain for the window's current size, or replaces `swapchain` (the caller has
/// waited for the device). A minimized window (size 0) leaves no swapchain (swapchain.swapchain
/// null) and returns true. Returns false with an error when the surface cannot take blits.
bool createSwapchain(Swapchain& swapchain, const Device& device, VkSurfaceKHR surface, GLFWwindow* window,
                     std::string& error);

void destroySwapchain(Swapchain& swapchain, const Device& device);
