#include "sim/world/sensor_noise.h"

#include <cmath>

#include <gtest/gtest.h>

namespace fleet::sim {
namespace {

TEST(SensorNoise, HasTheConfiguredSigma) {
  SensorNoise dut(0.05, 0.0, 7);
  const int n = 20000;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double e = dut.apply(5.0, true, 10.0).range_m - 5.0;
    sum += e;
    sum_sq += e * e;
  }
  const double mean = sum / n;
  const double sigma = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.002);
  EXPECT_NEAR(sigma, 0.05, 0.002);
}

TEST(SensorNoise, DropoutReportsNothingAtTheConfiguredRate) {
  SensorNoise dut(0.0, 0.2, 9);
  int dropped = 0;
  for (int i = 0; i < 10000; ++i) {
    const NoisyRange r = dut.apply(3.0, true, 8.0);
    if (!r.hit) {
      ++dropped;
      EXPECT_EQ(r.range_m, 8.0);
    }
  }
  EXPECT_NEAR(dropped / 10000.0, 0.2, 0.015);
}

TEST(SensorNoise, SameSeedSameReadings) {
  SensorNoise a(0.1, 0.1, 5);
  SensorNoise b(0.1, 0.1, 5);
  for (int i = 0; i < 100; ++i) {
    const NoisyRange ra = a.apply(4.0, true, 8.0);
    const NoisyRange rb = b.apply(4.0, true, 8.0);
    ASSERT_EQ(ra.range_m, rb.range_m);
    ASSERT_EQ(ra.hit, rb.hit);
  }
}

TEST(SensorNoise, NoHitStaysAtMaxRange) {
  SensorNoise dut(0.5, 0.0, 1);
  const NoisyRange r = dut.apply(8.0, false, 8.0);
  EXPECT_FALSE(r.hit);
  EXPECT_EQ(r.range_m, 8.0);
}

}  // namespace
}  // namespace fleet::sim
