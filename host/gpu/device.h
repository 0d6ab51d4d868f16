// device.h — the Vulkan instance and device: lavapipe by default, any device by name, validation
// layer and message counting on request (TEXFILTER_VALIDATION=1).
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

/// Exit codes of the command line (docs/cli.md, "Exit codes").
enum ExitCode { kExitOk = 0, kExitFailure = 1, kExitBadInput = 2, kExitNoDevice = 77 };

#define VK_CHECK(call)                                                                          \
  do {                                                                                          \
    VkResult vkCheckResult_ = (call);                                                           \
    if (vkCheckResult_ != VK_SUCCESS) vkFatal(#call, vkCheckResult_, __FILE__, __LINE__);       \
  } while (0)

/// Prints the failed call and exits with kExitFailure (a Vulkan error mid-work is not recoverable).
[[noreturn]] void vkFatal(const char* call, VkResult result, const char* file, int line);

struct DeviceOptions {
  std::string deviceName;                      // substring of the device name; empty: prefer a CPU device
  std::vector<const char*> instanceExtensions; // e.g. the surface extensions GLFW asks for
  bool swapchain = false;                      // enable VK_KHR_swapchain (viewer)
};

struct Device {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queueFamily = 0;
  VkCommandPool commandPool = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties = {};
  VkPhysicalDeviceDriverProperties driver = {};
  VkPhysicalDeviceSubgroupProperties subgroup = {};
  bool quadDerivatives = false; // subgroup quad operations in fragment shaders (--derivs coarse)
  bool subgroupArithmetic = false; // subgroup arithmetic in fragment shaders (aniso.frag's probe loop)
  bool timestamps = false;
  bool validation = false;
  int validationMessages = 0;   // counted by the debug messenger; any message fails the command
};

/// Creates instance, device, queue and command pool. On failure returns false and sets error
/// (the caller exits with kExitNoDevice when no usable device was found).
bool createDevice(Device& device, const DeviceOptions& options, std::string& error);

void destroyDevice(Device& device);

/// Prints the device name, driver and the sampler limits to stdout (`texfilter info`).
void printDeviceInfo(const Device& device);

/// "llvmpipe (LLVM 15.0.6, 256 bits) / Mesa 22.3.6": what reports and reference images record.
std::string deviceDescription(const Device& device);

