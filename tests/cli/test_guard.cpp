// test_guard.cpp — runGuarded (commands/cli.h): what main does with an exception that escapes a
// command. No device needed.
#include "commands/cli.h"

#include <gtest/gtest.h>

#include <new>
#include <stdexcept>

TEST(Guard, EscapingExceptionIsExit1WithMessage) {
  testing::internal::CaptureStderr();
  int code = runGuarded([]() -> int { throw std::runtime_error("boom in the middle"); });
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, kExitFailure);
  EXPECT_EQ(err, "texfilter: internal error: an exception escaped: boom in the middle\n");
}

TEST(Guard, VulkanErrorAndBadAllocAreExit1WithMessage) {
  testing::internal::CaptureStderr();
  int code = runGuarded([]() -> int { vkFatal("vkQueueSubmit", VK_ERROR_DEVICE_LOST, "render.cpp", 12); });
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, kExitFailure);
  EXPECT_EQ(err, "texfilter: Vulkan error VK_ERROR_DEVICE_LOST (the device was lost) in vkQueueSubmit (render.cpp:12)\n");
  testing::internal::CaptureStderr();
  code = runGuarded([]() -> int { throw std::bad_alloc(); });
  err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, kExitFailure);
  EXPECT_EQ(err.rfind("texfilter: out of host memory (", 0), 0u) << err;
}

TEST(Guard, ExitCodesPassThrough) {
  EXPECT_EQ(runGuarded([] { return int(kExitBadInput); }), kExitBadInput);
  EXPECT_EQ(runGuarded([] { return int(kExitOk); }), kExitOk);
}
