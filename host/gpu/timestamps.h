// timestamps.h — a timestamp query pool and its readout in milliseconds (the GPU times of
// render --time, compare, bench and the viewer's title).
#pragma once

#include "gpu/device.h"

#include <vector>

struct TimestampQueries {
  VkQueryPool pool = VK_NULL_HANDLE; // VK_NULL_HANDLE when the device's queue has no timestamps
  uint32_t count = 0;
};

/// Creates a pool of `count` timestamps; leaves `queries` empty when device.timestamps is false.
void createTimestampQueries(TimestampQueries& queries, const Device& device, uint32_t count);
void destroyTimestampQueries(TimestampQueries& queries, const Device& device);

/// Records the reset of every query of the pool (before the first writeTimestamp of a submit).
void resetTimestamps(VkCommandBuffer commands, const TimestampQueries& queries);

/// Records timestamp `index` once the commands before it reached `stage`.
void writeTimestamp(VkCommandBuffer commands, const TimestampQueries& queries, uint32_t index,
                    VkPipelineStageFlagBits stage);

/// Waits for the first `count` timestamps and returns their ticks.
std::vector<uint64_t> readTimestamps(const Device& device, const TimestampQueries& queries, uint32_t count);

/// Milliseconds from tick `start` to tick `end` (timestampPeriod: nanoseconds per tick).
double timestampMs(const Device& device, uint64_t start, uint64_t end);

/// The median duration of `frames` frames timed as pairs (2 i: start, 2 i + 1: end of frame i).
double medianFrameMs(const Device& device, const TimestampQueries& queries, int frames);
