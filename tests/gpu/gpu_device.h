// gpu_device.h — the one Vulkan device of the GPU test process (created by test_gpu.cpp's
// environment), for test files other than test_gpu.cpp. nullptr when none is usable.
#pragma once

#include "gpu/device.h"

#include <string>

Device* gpuTestDevice();
const std::string& gpuTestDeviceError();
