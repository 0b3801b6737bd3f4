#include "sim/world/body_grid.h"

#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace fleet::sim {
namespace {

TEST(BodyGrid, EqualsBruteForceOverRandomScenes) {
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> pos(-50.0, 50.0);
  std::uniform_real_distribution<double> size(0.3, 6.0);
  std::uniform_real_distribution<double> yaw(-3.14, 3.14);
  for (int scene = 0; scene < 20; ++scene) {
    std::vector<OrientedRect> statics;
    std::vector<OrientedRect> dynamics;
    std::vector<int> owners;
    for (int i = 0; i < 40; ++i) statics.push_back({{pos(random), pos(random)}, {size(random), size(random)}, yaw(random)});
    for (int i = 0; i < 30; ++i) {
      dynamics.push_back({{pos(random), pos(random)}, {1.0, 1.0}, yaw(random)});
      owners.push_back(i);
    }
    BodyGrid dut(60.0, 60.0, 4.0);
    dut.set_static(statics);
    dut.set_dynamic(dynamics, owners);
    for (int self = 0; self < 30; ++self) {
      double expected = std::numeric_limits<double>::infinity();
      for (const auto& r : statics) expected = std::min(expected, rect_distance_m(dynamics[self], r));
      for (int j = 0; j < 30; ++j) {
        if (j != self) expected = std::min(expected, rect_distance_m(dynamics[self], dynamics[j]));
      }
      ASSERT_DOUBLE_EQ(dut.clearance_m(dynamics[self], self), expected) << "scene " << scene << " robot " << self;
    }
  }
}

TEST(BodyGrid, NothingElseIsInfinity) {
  BodyGrid dut(10.0, 10.0, 4.0);
  dut.set_static({});
  dut.set_dynamic({{{0.0, 0.0}, {1.0, 1.0}, 0.0}}, {0});
  EXPECT_EQ(dut.clearance_m({{0.0, 0.0}, {1.0, 1.0}, 0.0}, 0), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace fleet::sim
