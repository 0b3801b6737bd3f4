// The forces of the brief move the robot as documented; it stays upright on
// the floor whatever hits it; contacts become one collision per episode.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "sim/world/world.h"
#include "tests/world/world_fixtures.h"

namespace fleet::sim {
namespace {

int count_collisions(World& world, int steps, BodyKind kind, int* at_fault = nullptr) {
  int n = 0;
  for (int i = 0; i < steps; ++i) {
    world.step();
    for (const Collision& c : world.collisions()) {
      if (c.other.kind != kind) continue;
      ++n;
      if (at_fault != nullptr && c.at_fault) ++*at_fault;
    }
  }
  return n;
}

TEST(WorldPhysics, ForwardForceReachesDampedTerminalSpeed) {
  World dut(testing::open_floor());
  dut.set_robot_input(0, {20.0, 0.0, 1.0});  // terminal speed F / (c m) = 2 m/s
  for (int i = 0; i < 60 * 10; ++i) dut.step();
  const RobotPose pose = dut.robot_pose(0);
  EXPECT_NEAR(pose.velocity_mps.x(), 2.0, 0.02);
  EXPECT_NEAR(pose.velocity_mps.y(), 0.0, 1e-6);
  EXPECT_NEAR(pose.yaw_rad, 0.0, 1e-9);
  EXPECT_NEAR(pose.z_m, 1.0, 1e-9);
}

TEST(WorldPhysics, TurnForceAtTheFrontTurnsLeft) {
  World dut(testing::open_floor());
  dut.set_robot_input(0, {0.0, 10.0, 5.0});
  for (int i = 0; i < 60; ++i) dut.step();
  EXPECT_GT(dut.robot_pose(0).yaw_rad, 0.1);
  EXPECT_GT(dut.robot_pose(0).yaw_rate_radps, 0.0);
}

TEST(WorldPhysics, DrivingIntoAWallIsOneStaticCollisionAndStaysUpright) {
  Scenario s = testing::open_floor();
  s.boxes.push_back({{6.0, 0.0, 1.5}, {1.0, 5.0, 1.5}, 0.0});
  World dut(s);
  dut.set_robot_input(0, {60.0, 0.0, 1.0});
  int at_fault = 0;
  EXPECT_EQ(count_collisions(dut, 60 * 8, BodyKind::kStatic, &at_fault), 1);
  EXPECT_EQ(at_fault, 1) << "it drove into the wall";
  const RobotPose pose = dut.robot_pose(0);
  EXPECT_NEAR(pose.position_m.x(), 4.0, 0.1) << "pressed against the wall face";
  EXPECT_NEAR(pose.z_m, 1.0, 1e-9);
  EXPECT_NEAR(dut.clearance_m(0), 0.0, 0.05);
}

TEST(WorldPhysics, TwoRobotsDrivenTogetherCollideOnceEach) {
  Scenario s = testing::open_floor(1);
  RobotSpec other;
  other.start_m = {8.0, 0.0};
  other.start_yaw_rad = M_PI;
  s.robots.push_back(other);
  World dut(s);
  dut.set_robot_input(0, {40.0, 0.0, 1.0});
  dut.set_robot_input(1, {40.0, 0.0, 1.0});
  int per_robot[2] = {0, 0};
  int at_fault[2] = {0, 0};
  for (int i = 0; i < 60 * 6; ++i) {
    dut.step();
    for (const Collision& c : dut.collisions()) {
      ASSERT_EQ(c.other.kind, BodyKind::kRobot);
      ++per_robot[c.robot_id];
      at_fault[c.robot_id] += c.at_fault ? 1 : 0;
    }
  }
  EXPECT_EQ(per_robot[0], 1);
  EXPECT_EQ(per_robot[1], 1);
  EXPECT_EQ(at_fault[0], 1) << "both drove in: both at fault";
  EXPECT_EQ(at_fault[1], 1);
}

// The open floor with one obstacle shuttling along y = lane_y_m at 1 m/s from
// x = -10 and a robot parked at `robot_m`.
Scenario one_shuttle(double lane_y_m, const Eigen::Vector2d& robot_m) {
  Scenario s = testing::open_floor();
  MovingObstacleSpec m;
  m.pattern = MovingPattern::kBackAndForth;
  m.waypoints_m = {{-10.0, lane_y_m}, {10.0, lane_y_m}};
  m.speed_mps = 1.0;
  s.moving.push_back(m);
  s.robots[0].start_m = robot_m;
  return s;
}

TEST(WorldPhysics, MovingObstaclePushesAParkedRobot) {
  World dut(one_shuttle(0.0, {0.0, 0.0}));
  dut.set_robot_input(0, brake_input());
  int at_fault = 0;
  EXPECT_EQ(count_collisions(dut, 60 * 12, BodyKind::kMoving, &at_fault), 1);
  EXPECT_EQ(at_fault, 0) << "parked: struck";
  EXPECT_GT(dut.robot_pose(0).position_m.x(), 0.5) << "kinematic obstacles push, they are not pushed";
  EXPECT_NEAR(dut.robot_pose(0).z_m, 1.0, 1e-9);
}

// Moving obstacles sleep in ODE between contacts: the world moves one that
// touches nothing where ODE would have (its path's position a step later), and
// one that reaches a robot is woken into the robot's island and pushes it.
TEST(WorldPhysics, AMovingObstacleTouchingNothingMovesOnAsItsPathSays) {
  World dut(one_shuttle(5.0, {0.0, -10.0}));
  dut.set_robot_input(0, brake_input());
  std::vector<BodySnapshot> bodies;
  for (int i = 0; i < 120; ++i) dut.step();
  dut.snapshot_moving(bodies);
  ASSERT_FALSE(bodies.empty());
  EXPECT_NEAR(bodies[0].center_m.x(), -10.0 + 120.0 * dut.dt_s(), 1e-9);
  EXPECT_NEAR(bodies[0].center_m.y(), 5.0, 1e-12);
}

TEST(WorldPhysics, ARobotRearEndedWhileWaitingIsStruckItsRammerAtFault) {
  Scenario s = testing::open_floor(1);
  s.robots[0].start_m = {6.0, 0.0};  // waits ahead
  RobotSpec rammer;
  rammer.start_m = {0.0, 0.0};
  s.robots.push_back(rammer);
  World dut(s);
  dut.set_robot_input(0, brake_input());
  dut.set_robot_input(1, {40.0, 0.0, 1.0});
  std::vector<Collision> all;
  for (int i = 0; i < 60 * 6; ++i) {
    dut.step();
    all.insert(all.end(), dut.collisions().begin(), dut.collisions().end());
  }
  ASSERT_EQ(all.size(), 2u);
  for (const Collision& c : all) EXPECT_EQ(c.at_fault, c.robot_id == 1) << "robot " << c.robot_id;
}

TEST(WorldPhysics, ASideSwipeOfARobotDrivingPastIsStruck) {
  // A robot drives +x at 1 m/s; an obstacle crossing from the left at 1 m/s meets its left face.
  Scenario s = testing::open_floor();
  MovingObstacleSpec m;
  m.pattern = MovingPattern::kBackAndForth;
  m.waypoints_m = {{9.0, 10.0}, {9.0, -30.0}};  // covers the robot's front-left corner when they meet
  m.half_extents_m = {2.0, 1.0, 1.0};
  m.speed_mps = 1.0;
  s.moving.push_back(m);
  World dut(s);
  dut.set_robot_input(0, {10.0, 0.0, 1.0});  // terminal speed 1 m/s
  std::vector<Collision> all;
  for (int i = 0; i < 60 * 12 && all.empty(); ++i) {
    dut.step();
    all.insert(all.end(), dut.collisions().begin(), dut.collisions().end());
  }
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].other.kind, BodyKind::kMoving);
  EXPECT_FALSE(all[0].at_fault);
}

}  // namespace
}  // namespace fleet::sim
