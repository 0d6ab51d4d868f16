// viewer_swapchain.cpp — surface format choice and swapchain (re)creation for `texfilter view`.
#include "commands/viewer_swapchain.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdint>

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

bool createSwapchain(Swapchain& sc, const Device& device, VkSurfaceKHR surface, GLFWwindow* window, std::string& error) {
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

void destroySwapchain(Swapchain& sc, const Device& device) {
  for (VkSemaphore semaphore : sc.presentReady) vkDestroySemaphore(device.device, semaphore, nullptr);
  if (sc.swapchain) vkDestroySwapchainKHR(device.device, sc.swapchain, nullptr);
  sc = Swapchain{};
}

