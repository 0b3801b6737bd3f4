// The fleet controller's additions, from synthetic readings.
#include "agent/controller/fleet_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <memory>

#include "agent/controller/control_math.h"
#include "agent/controller/rule_table.h"
#include "tests/agent/synthetic.h"

namespace fleet::agent {
namespace {

using testing::clear_observation;
using testing::hit;

class AgentFleetControllerTest : public ::testing::Test {
 protected:
  ControllerParams params_{testing::reactive_fleet_params()};
  FleetController dut_{params_};
  std::unique_ptr<Controller> thesis_{make_controller("thesis", params_)};
};

TEST_F(AgentFleetControllerTest, KeepsRightForARobotAheadTheThesisDoesNotSeeYet) {
  Observation o = clear_observation();
  o.forward_speed_mps = 2.0;
  hit(o, kFront, 6.0, HitKind::kRobot);  // beyond 1 + 2d = 3.32, inside 2R = 7.98
  EXPECT_EQ(thesis_->step(o).behavior, Behavior::kGoalSeeking);
  const Command c = dut_.step(o);
  EXPECT_EQ(c.behavior, Behavior::kForwardMove);
  EXPECT_LT(c.turn_force_n, 0.0) << "turn right";
  EXPECT_LT(c.forward_force_n, 0.0) << "slow down from 2 m/s";
}

TEST_F(AgentFleetControllerTest, KeepRightHoldsForAWhileAfterTheRobotLeftTheView) {
  Observation seen = clear_observation();
  hit(seen, kFront, 6.0, HitKind::kRobot);
  dut_.step(seen);
  const Command c = dut_.step(clear_observation());
  EXPECT_EQ(c.behavior, Behavior::kForwardMove);
  EXPECT_LT(c.turn_force_n, 0.0);
  for (int i = 0; i < 200; ++i) dut_.step(clear_observation());
  EXPECT_EQ(dut_.step(clear_observation()).behavior, Behavior::kGoalSeeking);
}

TEST_F(AgentFleetControllerTest, KeepRightCanBeSwitchedOff) {
  params_.keep_right = false;
  FleetController plain(params_);
  Observation o = clear_observation();
  hit(o, kFront, 6.0, HitKind::kRobot);
  EXPECT_EQ(plain.step(o).behavior, Behavior::kGoalSeeking);
}

TEST_F(AgentFleetControllerTest, CloseRobotAheadBacksOffToTheRight) {
  Observation o = clear_observation();
  hit(o, kFront, 2.0, HitKind::kRobot);  // inside the thesis' 1 + d = 2.16 too
  const Command thesis = thesis_->step(o);
  const Command c = dut_.step(o);
  EXPECT_EQ(c.behavior, Behavior::kBackwardMove);
  EXPECT_GT(thesis.turn_force_n, 0.0);
  EXPECT_LT(c.turn_force_n, 0.0);
  EXPECT_LT(c.forward_force_n, 0.0);
  EXPECT_GE(c.forward_force_n, thesis.forward_force_n) << "backs off no faster than back_off_mps";
}

// Two robots side by side, each on the other's side ray, with goals off to
// one side: Follow-Wall drove both straight on together (circle_32: 160 s away
// from both goals). After side_pass_after_s the one that can turn away does.
// Steps `o` for after_s, expecting `held` on every tick but the last, then
// five ticks more; returns the last command.
Command hold_then_step(FleetController& dut, const Observation& o, double after_s, double dt_s, Behavior held) {
  const int ticks = static_cast<int>(after_s / dt_s);
  for (int i = 0; i < ticks - 1; ++i) EXPECT_EQ(dut.step(o).behavior, held) << i;
  Command c;
  for (int i = 0; i < 5; ++i) c = dut.step(o);
  return c;
}

Observation beside_robot(int side_ray, double goal_y_m) {
  Observation o = clear_observation();
  o.forward_speed_mps = 0.6;
  o.goal_x_m = -10.0;
  o.goal_y_m = goal_y_m;  // behind, to the left (> 0) or the right (< 0)
  hit(o, side_ray, 3.0, HitKind::kRobot);
  return o;
}

TEST_F(AgentFleetControllerTest, ARobotOnlyBesideIsFollowedAsAWallForAWhileThenPassedTurningAway) {
  const Observation o = beside_robot(kRight, 20.0);  // robot right, goal left
  const Command c = hold_then_step(dut_, o, params_.side_pass_after_s, params_.control_dt_s, Behavior::kFollowWall);
  EXPECT_EQ(c.behavior, Behavior::kForwardMove);
  EXPECT_GT(c.turn_force_n, 0.0) << "turns left, away from the robot, towards the goal";
}

TEST_F(AgentFleetControllerTest, PassingARobotBesideNeverTurnsTowardsIt) {
  const Observation o = beside_robot(kLeft, 20.0);  // robot left, goal left
  Command c;
  for (int i = 0; i < 400; ++i) c = dut_.step(o);
  EXPECT_EQ(c.behavior, Behavior::kForwardMove);
  EXPECT_LE(c.turn_force_n, 1e-9) << "no turn into the robot on the left";
  EXPECT_GT(c.forward_force_n, 0.0) << "draws ahead of it";
  const double ahead_n = c.forward_force_n;
  FleetController yielder(params_);
  const Observation r = beside_robot(kRight, -20.0);  // robot right, goal right
  for (int i = 0; i < 400; ++i) c = yielder.step(r);
  EXPECT_GE(c.turn_force_n, -1e-9) << "no turn into the robot on the right";
  EXPECT_LT(c.forward_force_n, ahead_n) << "slows to let it draw ahead";
}

TEST_F(AgentFleetControllerTest, SidePassOffFollowsTheRobotBesideAsAWall) {
  params_.side_pass = false;
  FleetController plain(params_);
  const Observation o = beside_robot(kRight, 20.0);
  Command c;
  for (int i = 0; i < 400; ++i) c = plain.step(o);
  EXPECT_EQ(c.behavior, Behavior::kFollowWall);
}

// A robot parked off the front-right corner, on the way to the goal: Backward
// Move backs out of its doubled threshold, goal seeking turns back into it, for
// as long as it stays (doorway_8: 30 s and more). After diagonal_pass_after_s
// the robot turns away from it instead, and then drives on past it.
Observation robot_on(std::initializer_list<int> rays, double range_m) {
  Observation o = clear_observation();  // goal straight ahead
  for (int ray : rays) hit(o, ray, range_m, HitKind::kRobot);
  return o;
}

TEST_F(AgentFleetControllerTest, ARobotHeldOffOneFrontCornerIsPassedTurningAwayFromIt) {
  const Observation o = robot_on({kFrontRightShort, kFrontRightLong}, 2.0);
  Command c = hold_then_step(dut_, o, params_.diagonal_pass_after_s, params_.control_dt_s, Behavior::kBackwardMove);
  EXPECT_EQ(c.behavior, Behavior::kForwardMove);
  EXPECT_GT(c.turn_force_n, 0.0) << "turns left, away from the robot on the right";
  EXPECT_GE(c.forward_force_n, 0.0) << "on the spot, not backing into what is behind";
  // Turned far enough: the robot is on the long diagonal only, the goal to the right.
  Observation past = robot_on({kFrontRightLong}, 3.5);
  past.goal_y_m = -5.0;
  c = dut_.step(past);
  EXPECT_EQ(c.behavior, Behavior::kForwardMove);
  EXPECT_GE(c.turn_force_n, -1e-9) << "no turn back into it";
  EXPECT_GT(c.forward_force_n, 0.0) << "drives on past it";
}

TEST_F(AgentFleetControllerTest, ADiagonalPassNeedsTheRobotAloneOnItsSide) {
  Observation knot = robot_on({kFrontLeftShort, kFrontLeftLong}, 2.0);
  hit(knot, kFrontRightLong, 4.0, HitKind::kRobot);  // another robot on the other side
  params_.diagonal_pass = false;
  FleetController plain(params_);
  const Observation alone = robot_on({kFrontLeftShort, kFrontLeftLong}, 2.0);
  for (int i = 0; i < 400; ++i) {
    ASSERT_NE(dut_.step(knot).behavior, Behavior::kForwardMove) << "in a knot turning away turns into the next one";
    ASSERT_EQ(plain.step(alone).behavior, Behavior::kBackwardMove) << "diagonal_pass=0: Table 3.1";
  }
}

TEST_F(AgentFleetControllerTest, StaticFrontHitTurnsTowardsTheGoalSide) {
  Observation o = clear_observation();
  o.goal_x_m = 20.0;
  o.goal_y_m = -3.0;  // slightly right
  hit(o, kFront, 1.8);
  EXPECT_GT(thesis_->step(o).turn_force_n, 0.0) << "the thesis always turns left";
  EXPECT_LT(dut_.step(o).turn_force_n, 0.0);
}

TEST_F(AgentFleetControllerTest, SlowsDownNearAMovingObstacleWithoutTheMovingLayer) {
  params_.moving_avoid = false;
  FleetController plain(params_);
  Observation o = clear_observation();
  o.forward_speed_mps = 1.0;
  hit(o, kRight, 5.0, HitKind::kMoving);  // inside the doubled side threshold
  const Command c = plain.step(o);
  EXPECT_EQ(c.behavior, Behavior::kFollowWall);
  EXPECT_LE(c.forward_force_n, 10.0 * 5.0 * 1.2 * 0.5 + 1e-9);
}

TEST_F(AgentFleetControllerTest, SteersWhileDrivingInsideTheCone) {
  Observation o = clear_observation();
  o.goal_y_m = 20.0 * std::tan(10.0 * kPi / 180.0);
  const Command c = dut_.step(o);
  EXPECT_EQ(c.behavior, Behavior::kGoalSeeking);
  EXPECT_GT(c.turn_force_n, 0.0);
  EXPECT_GT(c.forward_force_n, 0.0);
  EXPECT_NEAR(thesis_->step(o).forward_force_n, 0.0, 1e-9) << "the thesis turns on the spot";
}

TEST_F(AgentFleetControllerTest, SlowsDownBeforeTheGoal) {
  Observation far = clear_observation();
  far.forward_speed_mps = 2.0;
  Observation near = far;
  near.goal_x_m = 0.8;  // 0.3 m of braking room: sqrt(2 * 2 * 0.3) = 1.1 m/s
  EXPECT_NEAR(dut_.step(far).forward_force_n, 20.0, 1e-9);
  EXPECT_LT(dut_.step(near).forward_force_n, 0.0);
}

TEST_F(AgentFleetControllerTest, StartsFollowingTheWallWhenStuckAndRemembersTheSide) {
  // A wall ahead and left, no progress: after stuck_time_s the fleet follows it.
  Observation o = clear_observation();
  hit(o, kFront, 3.0);
  hit(o, kFrontLeftLong, 3.0);
  hit(o, kLeft, 3.0);
  const int ticks = static_cast<int>(params_.stuck_time_s / params_.control_dt_s) + 2;
  for (int i = 0; i < ticks; ++i) dut_.step(o);
  EXPECT_EQ(dut_.mode(), FleetMode::kFollow);
  EXPECT_EQ(dut_.follow_side(), 1) << "open to the right: turn right, wall on the left";
  EXPECT_EQ(dut_.step(o).behavior, Behavior::kFollowWall);
}

TEST_F(AgentFleetControllerTest, LeavesTheWallOnlyWhenCloserWithTheGoalWayClear) {
  Observation o = clear_observation();
  hit(o, kFront, 3.0);
  hit(o, kFrontLeftLong, 3.0);
  hit(o, kLeft, 3.0);
  const int ticks = static_cast<int>(params_.stuck_time_s / params_.control_dt_s) + 2;
  for (int i = 0; i < ticks; ++i) dut_.step(o);
  ASSERT_EQ(dut_.mode(), FleetMode::kFollow);

  Observation clear_but_far = clear_observation();
  clear_but_far.x_m = -5.0;  // farther from the goal than at entry
  dut_.step(clear_but_far);
  EXPECT_EQ(dut_.mode(), FleetMode::kFollow);

  Observation closer_blocked = clear_observation();
  closer_blocked.x_m = 5.0;
  hit(closer_blocked, kFront, 1.8);
  dut_.step(closer_blocked);
  EXPECT_EQ(dut_.mode(), FleetMode::kFollow);

  Observation closer_clear = clear_observation();
  closer_clear.x_m = 5.0;
  dut_.step(closer_clear);
  EXPECT_EQ(dut_.mode(), FleetMode::kSeek);
}

TEST_F(AgentFleetControllerTest, ReportsTheActiveRays) {
  Observation o = clear_observation();
  hit(o, kLeft, 3.0);
  hit(o, kFrontRightLong, 3.0);
  EXPECT_EQ(dut_.step(o).active_rays_mask, bit(kLeft) | bit(kFrontRightLong));
}

}  // namespace
}  // namespace fleet::agent

namespace fleet::agent {
namespace {

// A robot the neighbour sensor reports 6 m ahead, coming head-on at 1.5 m/s.
Observation beacon_head_on() {
  Observation o = testing::clear_observation();
  o.forward_speed_mps = 1.5;
  o.neighbours.push_back({1, 6.0, 0.0, -1.5, 0.0, std::sqrt(2.0), protocol::BodyKind::kRobot});
  return o;
}

TEST(AgentFleetNeighbourOrcaTest, InTheOpenABeaconRobotIsAvoidedByOrcaVeeringRight) {
  FleetController fleet(testing::reactive_fleet_params());
  const Command c = fleet.step(beacon_head_on());
  EXPECT_EQ(c.behavior, Behavior::kForwardMove);
  EXPECT_LT(c.turn_force_n, 0.0) << "ORCA's head-on choice is to the right";
  ControllerParams off = testing::reactive_fleet_params();
  off.neighbour_orca = false;
  FleetController rays_only(off);
  EXPECT_EQ(rays_only.step(beacon_head_on()).behavior, Behavior::kGoalSeeking)
      << "without it the rays see nothing yet";
}

TEST(AgentFleetNeighbourOrcaTest, AmongWallsOrMovingObstaclesTheRulesKeepTheRobot) {
  ControllerParams off = testing::reactive_fleet_params();
  off.neighbour_orca = false;
  for (const HitKind kind : {HitKind::kStatic, HitKind::kMoving}) {
    Observation o = beacon_head_on();
    testing::hit(o, kLeft, 3.0, kind);  // a wall (within 6 m) or a moving obstacle beside
    FleetController fleet(testing::reactive_fleet_params());
    FleetController rays_only(off);
    const Command a = fleet.step(o);
    const Command b = rays_only.step(o);
    EXPECT_EQ(a.behavior, b.behavior);
    EXPECT_DOUBLE_EQ(a.forward_force_n, b.forward_force_n);
    EXPECT_DOUBLE_EQ(a.turn_force_n, b.turn_force_n);
  }
}

}  // namespace
}  // namespace fleet::agent
