// gpu_fixture.h — what every GPU test file shares: the process's one Vulkan device (created by
// test_gpu.cpp's GpuEnvironment before the tests run) and the fixture `Gpu`, which skips a test
// without a usable device and fails it on any validation message it caused.
#pragma once

#include "gpu/device.h"

#include <gtest/gtest.h>

#include <string>

extern Device* gDevice;          // null when no usable device was found
extern std::string gDeviceError; // why not

class Gpu : public ::testing::Test {
protected:
  int messagesBefore = 0;
  void SetUp() override {
    if (!gDevice) {
      GTEST_SKIP() << "no usable Vulkan device: " << gDeviceError;
    }
    messagesBefore = gDevice->validationMessages;
  }
  void TearDown() override {
    if (gDevice) {
      EXPECT_EQ(gDevice->validationMessages - messagesBefore, 0) << "validation messages during the test";
    }
  }
};
