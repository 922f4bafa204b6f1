// The triad bandwidth: a plausible figure for any host of this kind (0.5-500 GB/s, the best
// pass at least the median), at least 3 passes, and the floor of a byte count its quotient.
#include "common/memory_bandwidth.h"

#include <gtest/gtest.h>

namespace hv {
namespace {

TEST(MemoryBandwidth, TriadIsPlausibleAndGivesFloors) {
  const TriadBandwidth b = measure_triad_bandwidth(1, 0.05, size_t(16) << 20);
  EXPECT_GE(b.passes, 3);
  EXPECT_GT(b.bytes_per_s, 0.5e9);
  EXPECT_LT(b.bytes_per_s, 500e9);
  EXPECT_GE(b.bytes_per_s, b.median_bytes_per_s);
  EXPECT_EQ(b.array_bytes, size_t(16) << 20);
  EXPECT_DOUBLE_EQ(b.floor_s(2 * b.bytes_per_s), 2.0);
  std::printf("triad, one thread, 3 x 16 MiB: best %.2f GB/s, median %.2f GB/s over %d passes\n",
              b.bytes_per_s / 1e9, b.median_bytes_per_s / 1e9, b.passes);
}

}  // namespace
}  // namespace hv
