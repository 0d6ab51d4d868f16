// gpu_device.h — the one Vulkan device of the GPU test process (created by test_gpu.cpp's
// environment), for test files other than test_gpu.cpp. nullptr when none is usable. GpuTest:
// the fixture of a device test.
#pragma once

#include "gpu/device.h"

#include <gtest/gtest.h>

#include <string>

Device* gpuTestDevice();
const std::string& gpuTestDeviceError();

/// Skips the test without a usable device; fails it on any validation message it caused.
class GpuTest : public ::testing::Test {
protected:
  int messagesBefore = 0;
  void SetUp() override {
    if (!gpuTestDevice()) {
      GTEST_SKIP() << "no usable Vulkan device: " << gpuTestDeviceError();
    }
    messagesBefore = gpuTestDevice()->validationMessages;
  }
  void TearDown() override {
    if (gpuTestDevice()) {
      EXPECT_EQ(gpuTestDevice()->validationMessages - messagesBefore, 0) << "validation messages during the test";
    }
  }
};
