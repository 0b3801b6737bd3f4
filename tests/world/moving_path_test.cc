#include "sim/world/moving_path.h"

#include <gtest/gtest.h>

namespace fleet::sim {
namespace {

MovingObstacleSpec back_and_forth() {
  MovingObstacleSpec spec;
  spec.pattern = MovingPattern::kBackAndForth;
  spec.waypoints_m = {{0.0, 0.0}, {10.0, 0.0}};
  spec.speed_mps = 2.0;
  return spec;
}

TEST(MovingPath, BackAndForthAtItsSpeed) {
  MovingPath dut(back_and_forth(), 1);
  for (int i = 0; i < 60 * 3; ++i) dut.advance(1.0 / 60.0);
  EXPECT_NEAR(dut.position_m().x(), 6.0, 1e-9);
  EXPECT_NEAR(dut.velocity_mps().norm(), 2.0, 1e-9);
  for (int i = 0; i < 60 * 3; ++i) dut.advance(1.0 / 60.0);  // 12 m travelled: 2 m back from the end
  EXPECT_NEAR(dut.position_m().x(), 8.0, 1e-9);
  EXPECT_LT(dut.velocity_mps().x(), 0.0);
}

TEST(MovingPath, LoopReturnsToItsStart) {
  MovingObstacleSpec spec;
  spec.pattern = MovingPattern::kLoop;
  spec.waypoints_m = {{0.0, 0.0}, {4.0, 0.0}, {4.0, 4.0}, {0.0, 4.0}};
  spec.speed_mps = 1.0;
  MovingPath dut(spec, 1);
  for (int i = 0; i < 16 * 60; ++i) dut.advance(1.0 / 60.0);
  EXPECT_NEAR(dut.position_m().x(), 0.0, 1e-6);
  EXPECT_NEAR(dut.position_m().y(), 0.0, 1e-6);
}

TEST(MovingPath, RandomWalkStaysInItsRegionAndIsSeeded) {
  MovingObstacleSpec spec;
  spec.pattern = MovingPattern::kRandomWalk;
  spec.region_min_m = {-5.0, -2.0};
  spec.region_max_m = {5.0, 2.0};
  spec.speed_mps = 3.0;
  MovingPath a(spec, 42);
  MovingPath b(spec, 42);
  MovingPath c(spec, 43);
  for (int i = 0; i < 60 * 60; ++i) {
    a.advance(1.0 / 60.0);
    b.advance(1.0 / 60.0);
    c.advance(1.0 / 60.0);
    ASSERT_GE(a.position_m().x(), -5.0);
    ASSERT_LE(a.position_m().x(), 5.0);
    ASSERT_GE(a.position_m().y(), -2.0);
    ASSERT_LE(a.position_m().y(), 2.0);
    ASSERT_LE(a.velocity_mps().norm(), 3.0 + 1e-9);  // less only where a step cuts a corner
  }
  EXPECT_EQ(a.position_m(), b.position_m());
  EXPECT_NE(a.position_m(), c.position_m());
}

}  // namespace
}  // namespace fleet::sim
