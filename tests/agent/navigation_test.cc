// Closed-loop runs on the real world (world_harness.h): goals reached,
// collisions counted.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "agent/controller/control_math.h"
#include "agent/controller/fleet_controller.h"
#include "tests/agent/world_harness.h"

namespace fleet::agent {
namespace {

using testing::WorldHarness;
using testing::SimBox;
using testing::SimRobot;

class AgentNavigationTest : public ::testing::TestWithParam<std::string> {
 protected:
  size_t add(Eigen::Vector2d start, double yaw, Eigen::Vector2d goal) {
    return dut_.add_robot(start, yaw, goal, make_controller(GetParam(), params_));
  }
  SimRobot& robot(size_t i) { return dut_.robots()[i]; }

  ControllerParams params_;
  WorldHarness dut_;
};

TEST_P(AgentNavigationTest, ReachesAGoalBehindItWithNoObstacles) {
  const size_t r = add({0.0, 0.0}, 0.0, {-20.0, 6.0});
  ASSERT_TRUE(dut_.run(60.0)) << GetParam() << " at " << robot(r).position_m.transpose();
  EXPECT_LT(robot(r).time_to_goal_s, 25.0);
  EXPECT_EQ(robot(r).static_collisions + robot(r).robot_collisions, 0);
}

TEST_P(AgentNavigationTest, GoesAroundASingleBox) {
  dut_.add_box(SimBox{{10.0, 0.3}, {2.0, 2.0}, 0.0});
  const size_t r = add({0.0, 0.0}, 0.0, {20.0, 0.0});
  ASSERT_TRUE(dut_.run(60.0)) << GetParam() << " at " << robot(r).position_m.transpose();
  EXPECT_EQ(robot(r).static_collisions, 0);
}

INSTANTIATE_TEST_SUITE_P(AgentBothControllers, AgentNavigationTest,
                         ::testing::Values("thesis", "fleet"),
                         [](const auto& test_info) { return test_info.param; });

class AgentFleetNavigationTest : public ::testing::Test {
 protected:
  size_t add(Eigen::Vector2d start, double yaw, Eigen::Vector2d goal,
             const std::string& name = "fleet") {
    return dut_.add_robot(start, yaw, goal, make_controller(name, params_));
  }
  SimRobot& robot(size_t i) { return dut_.robots()[i]; }
  void report() {
    for (const SimRobot& r : dut_.robots()) {
      std::printf("robot at %.2f %.2f reached %d t %.1f static %d robot %d clearance %.2f\n",
                  r.position_m.x(), r.position_m.y(), r.reached, r.time_to_goal_s,
                  r.static_collisions, r.robot_collisions, r.min_clearance_m);
    }
  }

  ControllerParams params_;
  WorldHarness dut_;
};

TEST_F(AgentFleetNavigationTest, HeadOnSwapOfTwoRobots) {
  add({-12.0, 0.0}, 0.0, {12.0, 0.0});
  add({12.0, 0.0}, kPi, {-12.0, 0.0});
  const bool done = dut_.run(90.0);
  report();
  EXPECT_TRUE(done);
  for (const SimRobot& r : dut_.robots()) EXPECT_EQ(r.robot_collisions, 0);
}

TEST_F(AgentFleetNavigationTest, FourWayCrossing) {
  add({-14.0, 0.0}, 0.0, {14.0, 0.0});
  add({14.0, 0.0}, kPi, {-14.0, 0.0});
  add({0.0, -14.0}, kPi / 2, {0.0, 14.0});
  add({0.0, 14.0}, -kPi / 2, {0.0, -14.0});
  const bool done = dut_.run(120.0);
  report();
  EXPECT_TRUE(done);
  for (const SimRobot& r : dut_.robots()) EXPECT_EQ(r.robot_collisions, 0);
}

// The appendix' U: 6 m cubes at goal - (0, 10) and goal - (+-6, 15), the cup
// open towards the start.
void add_u_shape(WorldHarness& sim, Eigen::Vector2d goal) {
  sim.add_box(SimBox{goal - Eigen::Vector2d(0.0, 10.0), {3.0, 3.0}, 0.0});
  sim.add_box(SimBox{goal - Eigen::Vector2d(-6.0, 15.0), {3.0, 3.0}, 0.0});
  sim.add_box(SimBox{goal - Eigen::Vector2d(6.0, 15.0), {3.0, 3.0}, 0.0});
}

TEST_F(AgentFleetNavigationTest, EscapesTheUShape) {
  const Eigen::Vector2d goal(0.0, 20.0);
  add_u_shape(dut_, goal);
  add({0.0, -10.0}, kPi / 2, goal);
  const bool done = dut_.run(180.0);
  report();
  EXPECT_TRUE(done);
  EXPECT_EQ(robot(0).static_collisions, 0);
}

// A deeper cup of thin walls (6 m deep, 12 m wide): the thesis controller
// oscillates at its bottom; the fleet's wall following has to take it out.
TEST_F(AgentFleetNavigationTest, EscapesADeepUTrapByFollowingTheWall) {
  params_.plan = false;  // the reactive rules alone
  dut_.add_box(SimBox{{0.0, 12.0}, {6.0, 0.5}, 0.0});
  dut_.add_box(SimBox{{-6.0, 7.0}, {0.5, 5.0}, 0.0});
  dut_.add_box(SimBox{{6.0, 7.0}, {0.5, 5.0}, 0.0});
  add({0.0, -6.0}, kPi / 2, {0.0, 20.0});
  bool followed = false;
  while (dut_.time_s() < 180.0 && !robot(0).reached) {
    dut_.step();
    const auto* fleet = dynamic_cast<const FleetController*>(robot(0).controller.get());
    followed = followed || (fleet && fleet->mode() == FleetMode::kFollow);
  }
  report();
  EXPECT_TRUE(robot(0).reached);
  EXPECT_TRUE(followed);
  EXPECT_EQ(robot(0).static_collisions, 0);
}

TEST_F(AgentFleetNavigationTest, AntipodalCircleOfEight) {
  for (int i = 0; i < 8; ++i) {
    const double a = 2.0 * kPi * i / 8.0;
    const Eigen::Vector2d start(18.0 * std::cos(a), 18.0 * std::sin(a));
    add(start, a + kPi, -start);
  }
  const bool done = dut_.run(240.0);
  report();
  EXPECT_TRUE(done);
  for (const SimRobot& r : dut_.robots()) EXPECT_EQ(r.robot_collisions, 0);
}

}  // namespace
}  // namespace fleet::agent
