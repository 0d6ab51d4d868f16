// device.cpp — instance, physical device selection, logical device, validation messenger.
#include "gpu/device.h"

#include "core/errors.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

std::string vkResultText(VkResult result) {
  switch (result) {
  case VK_ERROR_OUT_OF_HOST_MEMORY: return "VK_ERROR_OUT_OF_HOST_MEMORY (the driver ran out of host memory)";
  case VK_ERROR_OUT_OF_DEVICE_MEMORY: return "VK_ERROR_OUT_OF_DEVICE_MEMORY (the device is out of memory)";
  case VK_ERROR_OUT_OF_POOL_MEMORY: return "VK_ERROR_OUT_OF_POOL_MEMORY";
  case VK_ERROR_DEVICE_LOST: return "VK_ERROR_DEVICE_LOST (the device was lost)";
  case VK_ERROR_INITIALIZATION_FAILED: return "VK_ERROR_INITIALIZATION_FAILED";
  case VK_ERROR_FEATURE_NOT_PRESENT: return "VK_ERROR_FEATURE_NOT_PRESENT";
  case VK_ERROR_FORMAT_NOT_SUPPORTED: return "VK_ERROR_FORMAT_NOT_SUPPORTED";
  case VK_ERROR_SURFACE_LOST_KHR: return "VK_ERROR_SURFACE_LOST_KHR";
  case VK_ERROR_OUT_OF_DATE_KHR: return "VK_ERROR_OUT_OF_DATE_KHR";
  default: return "VkResult " + std::to_string(int(result));
  }
}

void vkFatal(const char* call, VkResult result, const char* file, int line) {
  throw VulkanError("Vulkan error " + vkResultText(result) + " in " + call + " (" + file + ":" + std::to_string(line) + ")");
}

static VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                    VkDebugUtilsMessageTypeFlagsEXT,
                                                    const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                    void* user) {
  // Only warnings and errors reach here (see the messenger's severity mask).
  Device* device = static_cast<Device*>(user);
  device->validationMessages++;
  const char* kind = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
  printError(std::string("validation ") + kind + ": " + data->pMessage);
  return VK_FALSE;
}

static bool validationRequested() {
  const char* value = std::getenv("TEXFILTER_VALIDATION");
  return value && std::strcmp(value, "0") != 0 && value[0] != '\0';
}

static bool hasInstanceLayer(const char* name) {
  uint32_t count = 0;
  vkEnumerateInstanceLayerProperties(&count, nullptr);
  std::vector<VkLayerProperties> layers(count);
  vkEnumerateInstanceLayerProperties(&count, layers.data());
  for (const VkLayerProperties& layer : layers)
    if (std::strcmp(layer.layerName, name) == 0) return true;
  return false;
}

static VkDebugUtilsMessengerCreateInfoEXT messengerInfo(Device& device) {
  VkDebugUtilsMessengerCreateInfoEXT info = {VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = debugCallback;
  info.pUserData = &device;
  return info;
}

static bool createInstance(Device& device, const DeviceOptions& options, std::string& error) {
  std::vector<const char*> extensions = options.instanceExtensions;
  std::vector<const char*> layers;
  VkDebugUtilsMessengerCreateInfoEXT debugInfo = messengerInfo(device);
  device.validation = validationRequested();
  if (device.validation) {
    if (!hasInstanceLayer("VK_LAYER_KHRONOS_validation")) {
      error = "TEXFILTER_VALIDATION is set but VK_LAYER_KHRONOS_validation is not installed (vulkan-validationlayers)";
      return false;
    }
    layers.push_back("VK_LAYER_KHRONOS_validation");
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }

  VkApplicationInfo app = {VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "texfilter";
  app.apiVersion = VK_API_VERSION_1_3;

  VkInstanceCreateInfo info = {VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  info.enabledLayerCount = uint32_t(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = uint32_t(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  if (device.validation) info.pNext = &debugInfo; // also catches messages from vkCreateInstance itself

  VkResult result = vkCreateInstance(&info, nullptr, &device.instance);
  if (result != VK_SUCCESS) {
    error = "cannot create a Vulkan 1.3 instance (VkResult " + std::to_string(int(result)) +
            "): is a Vulkan driver installed (mesa-vulkan-drivers) and VK_DRIVER_FILES right?";
    return false;
  }
  if (device.validation) {
    auto create = (PFN_vkCreateDebugUtilsMessengerEXT)vkGetInstanceProcAddr(device.instance, "vkCreateDebugUtilsMessengerEXT");
    VK_CHECK(create(device.instance, &debugInfo, nullptr, &device.messenger));
  }
  return true;
}

/// The names of all physical devices (for the "no such device" message).
static std::vector<std::string> physicalDeviceNames(VkInstance instance) {
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(instance, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(instance, &count, devices.data());
  std::vector<std::string> names;
  for (VkPhysicalDevice physical : devices) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(physical, &props);
    names.push_back(props.deviceName);
  }
  return names;
}

static int graphicsQueueFamily(VkPhysicalDevice physical) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, families.data());
  for (uint32_t i = 0; i < count; ++i)
    if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) return int(i);
  return -1;
}

// Picks the device whose name contains options.deviceName; with no name, a CPU device (lavapipe)
// if there is one, else the first device that can draw.
static bool pickPhysicalDevice(Device& device, const DeviceOptions& options, std::string& error) {
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(device.instance, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(device.instance, &count, devices.data());
  VkPhysicalDevice chosen = VK_NULL_HANDLE;
  for (VkPhysicalDevice physical : devices) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(physical, &props);
    if (props.apiVersion < VK_API_VERSION_1_3 || graphicsQueueFamily(physical) < 0) continue;
    if (!options.deviceName.empty()) {
      if (std::strstr(props.deviceName, options.deviceName.c_str())) { chosen = physical; break; }
      continue;
    }
    if (props.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU) { chosen = physical; break; }
    if (chosen == VK_NULL_HANDLE) chosen = physical;
  }
  if (chosen == VK_NULL_HANDLE) {
    std::string names;
    for (const std::string& name : physicalDeviceNames(device.instance)) names += (names.empty() ? "" : ", ") + name;
    if (names.empty()) names = "none";
    error = options.deviceName.empty()
                ? "no Vulkan 1.3 device with a graphics queue (devices: " + names + ")"
                : "no Vulkan 1.3 device named like '" + options.deviceName + "' (devices: " + names + ")";
    return false;
  }
  device.physical = chosen;
  device.queueFamily = uint32_t(graphicsQueueFamily(chosen));
  return true;
}

static void queryProperties(Device& device) {
  device.driver = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  device.subgroup = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceMaintenance3Properties maintenance3 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
  device.driver.pNext = &device.subgroup;
  device.subgroup.pNext = &maintenance3;
  VkPhysicalDeviceProperties2 props2 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props2.pNext = &device.driver;
  vkGetPhysicalDeviceProperties2(device.physical, &props2);
  device.properties = props2.properties;
  device.subgroup.pNext = nullptr;
  device.maxAllocationSize = maintenance3.maxMemoryAllocationSize;
  vkGetPhysicalDeviceMemoryProperties(device.physical, &device.memory);
  bool fragment = device.subgroup.supportedStages & VK_SHADER_STAGE_FRAGMENT_BIT;
  device.quadDerivatives = fragment && (device.subgroup.supportedOperations & VK_SUBGROUP_FEATURE_QUAD_BIT);
  device.subgroupArithmetic = fragment && (device.subgroup.supportedOperations & VK_SUBGROUP_FEATURE_ARITHMETIC_BIT);
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device.physical, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device.physical, &count, families.data());
  device.timestamps = families[device.queueFamily].timestampValidBits > 0 && device.properties.limits.timestampPeriod > 0;
}

static bool createLogicalDevice(Device& device, const DeviceOptions& options, std::string& error) {
  VkPhysicalDeviceFeatures supported;
  vkGetPhysicalDeviceFeatures(device.physical, &supported);
  VkPhysicalDeviceVulkan13Features supported13 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 supported2 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  supported2.pNext = &supported13;
  vkGetPhysicalDeviceFeatures2(device.physical, &supported2);
  if (!supported13.dynamicRendering) {
    error = std::string("device ") + device.properties.deviceName + " lacks dynamicRendering";
    return false;
  }

  VkPhysicalDeviceVulkan13Features features13 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  features13.dynamicRendering = VK_TRUE;
  // Relaxed interface matching: the harness's one vertex shader feeds fragment shaders that use
  // only some of its outputs (avoids a validation performance warning).
  features13.maintenance4 = supported13.maintenance4;
  VkPhysicalDeviceFeatures2 features2 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features2.pNext = &features13;
  features2.features.samplerAnisotropy = supported.samplerAnisotropy;
  features2.features.fragmentStoresAndAtomics = supported.fragmentStoresAndAtomics;

  float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo = {VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = device.queueFamily;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;

  std::vector<const char*> extensions;
  if (options.swapchain) extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);

  VkDeviceCreateInfo info = {VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.pNext = &features2;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queueInfo;
  info.enabledExtensionCount = uint32_t(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VkResult result = vkCreateDevice(device.physical, &info, nullptr, &device.device);
  if (result != VK_SUCCESS) {
    error = "vkCreateDevice failed (VkResult " + std::to_string(int(result)) + ")";
    return false;
  }
  vkGetDeviceQueue(device.device, device.queueFamily, 0, &device.queue);

  VkCommandPoolCreateInfo poolInfo = {VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = device.queueFamily;
  VK_CHECK(vkCreateCommandPool(device.device, &poolInfo, nullptr, &device.commandPool));
  return true;
}

bool createDevice(Device& device, const DeviceOptions& options, std::string& error) {
  if (!createInstance(device, options, error)) return false;
  if (!pickPhysicalDevice(device, options, error)) return false;
  queryProperties(device);
  return createLogicalDevice(device, options, error);
}

void destroyDevice(Device& device) {
  if (device.device) {
    vkDeviceWaitIdle(device.device);
    vkDestroyCommandPool(device.device, device.commandPool, nullptr);
    vkDestroyDevice(device.device, nullptr);
  }
  if (device.messenger) {
    auto destroy = (PFN_vkDestroyDebugUtilsMessengerEXT)vkGetInstanceProcAddr(device.instance, "vkDestroyDebugUtilsMessengerEXT");
    destroy(device.instance, device.messenger, nullptr);
  }
  if (device.instance) vkDestroyInstance(device.instance, nullptr);
  int messages = device.validationMessages; // keep what teardown reported too
  device = Device{};
  device.validationMessages = messages;
}

std::string deviceDescription(const Device& device) {
  return std::string(device.properties.deviceName) + " / " + device.driver.driverInfo;
}

void printDeviceInfo(const Device& device) {
  const VkPhysicalDeviceProperties& p = device.properties;
  const VkPhysicalDeviceLimits& l = p.limits;
  std::printf("device:                %s\n", p.deviceName);
  std::printf("driver:                %s %s\n", device.driver.driverName, device.driver.driverInfo);
  std::printf("driver version:        0x%08x\n", p.driverVersion);
  std::printf("api version:           %u.%u.%u\n", VK_API_VERSION_MAJOR(p.apiVersion), VK_API_VERSION_MINOR(p.apiVersion),
              VK_API_VERSION_PATCH(p.apiVersion));
  std::printf("maxSamplerAnisotropy:  %g\n", l.maxSamplerAnisotropy);
  std::printf("mipmapPrecisionBits:   %u\n", l.mipmapPrecisionBits);
  std::printf("subTexelPrecisionBits: %u\n", l.subTexelPrecisionBits);
  std::printf("maxSamplerLodBias:     %g\n", l.maxSamplerLodBias);
  std::printf("maxImageDimension2D:   %u\n", l.maxImageDimension2D);
  std::printf("timestampPeriod:       %g ns\n", l.timestampPeriod);
  std::printf("quad subgroup ops:     %s (--derivs coarse)\n", device.quadDerivatives ? "yes" : "no");
  std::printf("validation:            %s\n", device.validation ? "on" : "off");
}
