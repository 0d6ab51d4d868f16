// timestamps.cpp — timestamp queries.
#include "gpu/timestamps.h"

#include "core/metrics.h"

void createTimestampQueries(TimestampQueries& queries, const Device& device, uint32_t count) {
  queries = TimestampQueries{};
  if (!device.timestamps) return;
  VkQueryPoolCreateInfo info = {VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = count;
  VK_CHECK(vkCreateQueryPool(device.device, &info, nullptr, &queries.pool));
  queries.count = count;
}

void destroyTimestampQueries(TimestampQueries& queries, const Device& device) {
  if (queries.pool) vkDestroyQueryPool(device.device, queries.pool, nullptr);
  queries = TimestampQueries{};
}

void resetTimestamps(VkCommandBuffer commands, const TimestampQueries& queries) {
  vkCmdResetQueryPool(commands, queries.pool, 0, queries.count);
}

void writeTimestamp(VkCommandBuffer commands, const TimestampQueries& queries, uint32_t index,
                    VkPipelineStageFlagBits stage) {
  vkCmdWriteTimestamp(commands, stage, queries.pool, index);
}

std::vector<uint64_t> readTimestamps(const Device& device, const TimestampQueries& queries, uint32_t count) {
  std::vector<uint64_t> stamps(count);
  VK_CHECK(vkGetQueryPoolResults(device.device, queries.pool, 0, count, stamps.size() * sizeof(uint64_t), stamps.data(),
                                 sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  return stamps;
}

double timestampMs(const Device& device, uint64_t start, uint64_t end) {
  return double(end - start) * device.properties.limits.timestampPeriod * 1e-6;
}

double medianFrameMs(const Device& device, const TimestampQueries& queries, int frames) {
  std::vector<uint64_t> stamps = readTimestamps(device, queries, uint32_t(2 * frames));
  std::vector<double> ms;
  for (int i = 0; i < frames; ++i) ms.push_back(timestampMs(device, stamps[2 * i], stamps[2 * i + 1]));
  return median(ms);
}
