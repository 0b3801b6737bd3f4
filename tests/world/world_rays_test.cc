// A ray's range against a box equals the analytic distance, for several robot
// poses and box yaws; a robot never sees itself; a low box is invisible.
#include <cmath>

#include <gtest/gtest.h>

#include "sim/geometry/planar_geometry.h"
#include "sim/world/world.h"
#include "tests/world/world_fixtures.h"

namespace fleet::sim {
namespace {

struct RayCase {
  Eigen::Vector2d robot_m;
  double robot_yaw_rad;
  Eigen::Vector2d box_m;
  double box_yaw_rad;
};

class WorldRays : public ::testing::TestWithParam<RayCase> {};

TEST_P(WorldRays, RangeEqualsAnalyticDistance) {
  const RayCase c = GetParam();
  Scenario s = testing::open_floor();
  s.robots[0].start_m = c.robot_m;
  s.robots[0].start_yaw_rad = c.robot_yaw_rad;
  const BoxSpec box{{c.box_m.x(), c.box_m.y(), 1.5}, {1.5, 2.5, 1.5}, c.box_yaw_rad};
  s.boxes.push_back(box);
  World dut(s);
  std::vector<RayHit> hits;
  dut.cast_rays(0, hits);
  ASSERT_EQ(hits.size(), s.sensors.rays.size());
  const OrientedRect rect{c.box_m, {1.5, 2.5}, c.box_yaw_rad};
  int seen = 0;
  for (size_t i = 0; i < hits.size(); ++i) {
    const double a = c.robot_yaw_rad + s.sensors.rays[i].angle_rad;
    const auto expected = ray_rect_distance_m(c.robot_m, {std::cos(a), std::sin(a)}, rect);
    const bool in_reach = expected && *expected <= s.sensors.rays[i].max_range_m;
    ASSERT_EQ(hits[i].hit, in_reach) << "ray " << i;
    if (in_reach) {
      ++seen;
      EXPECT_NEAR(hits[i].range_m, *expected, 1e-6) << "ray " << i;
      EXPECT_EQ(hits[i].what.kind, BodyKind::kStatic);
    } else {
      EXPECT_EQ(hits[i].range_m, s.sensors.rays[i].max_range_m);
    }
  }
  EXPECT_GT(seen, 0) << "the case should put the box in view";
}

INSTANTIATE_TEST_SUITE_P(
    PosesAndYaws, WorldRays,
    ::testing::Values(RayCase{{0.0, 0.0}, 0.0, {6.0, 0.0}, 0.0}, RayCase{{0.0, 0.0}, 0.0, {6.0, 0.0}, 0.4},
                      RayCase{{1.0, -2.0}, 0.7, {5.0, 2.0}, -0.3}, RayCase{{0.0, 0.0}, M_PI, {-5.0, 1.0}, 1.0},
                      RayCase{{3.0, 3.0}, -M_PI / 2.0, {3.0, -3.5}, 0.2},
                      RayCase{{0.0, 0.0}, 0.3, {3.0, 5.0}, M_PI / 5.0}));

TEST(WorldRaysSelf, RobotNeverSeesItselfAndSeesOthersAsRobots) {
  Scenario s = testing::open_floor(1);
  RobotSpec other;
  other.start_m = {5.0, 0.0};
  other.goal_m = {-20.0, 0.0};
  s.robots.push_back(other);
  World dut(s);
  std::vector<RayHit> hits;
  dut.cast_rays(0, hits);
  EXPECT_TRUE(hits[0].hit);
  EXPECT_EQ(hits[0].what.kind, BodyKind::kRobot);
  EXPECT_EQ(hits[0].what.id, 1);
  EXPECT_NEAR(hits[0].range_m, 4.0, 1e-6);  // other robot's near face at 5 - 1
  for (size_t i = 1; i < hits.size(); ++i) EXPECT_FALSE(hits[i].hit) << "ray " << i;
}

TEST(WorldRaysHeight, BoxBelowTheSensorPlaneIsInvisible) {
  Scenario s = testing::open_floor();
  s.sensors.height_m = 0.5;
  s.boxes.push_back({{5.0, 0.0, 0.2}, {1.0, 1.0, 0.2}, 0.0});  // top at 0.4 m
  s.boxes.push_back({{-5.0, 0.0, 0.3}, {1.0, 1.0, 0.3}, 0.0});  // top at 0.6 m
  s.robots[0].start_yaw_rad = 0.0;
  World dut(s);
  std::vector<RayHit> hits;
  dut.cast_rays(0, hits);
  EXPECT_FALSE(hits[0].hit) << "the low box ahead must not be seen";
  s.robots[0].start_yaw_rad = M_PI;
  World turned(s);
  turned.cast_rays(0, hits);
  EXPECT_TRUE(hits[0].hit) << "the box reaching above the sensor plane is seen";
  EXPECT_NEAR(hits[0].range_m, 4.0, 1e-6);
}

}  // namespace
}  // namespace fleet::sim
