// The fleet controller's moving-obstacle layer and hull guard: the range-rate
// tracker, the decisions from synthetic readings, closed loop on the real world (world_harness.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "agent/controller/control_math.h"
#include "agent/controller/fleet_controller.h"
#include "agent/controller/hull_guard.h"
#include "agent/controller/range_rate.h"
#include "tests/agent/world_harness.h"
#include "tests/agent/synthetic.h"

namespace fleet::agent {
namespace {

using testing::clear_observation;
using testing::hit;

constexpr double kDt = 1.0 / 60.0;

TEST(AgentRangeRateTest, SeparatesTheObstaclesOwnMotionFromTheRobots) {
  RangeRateTracker dut(kDt, 0.3, 6.0);
  Observation o = clear_observation();
  o.forward_speed_mps = 1.0;  // driving at a still wall: closing 1 m/s, approach 0
  for (int i = 0; i < 10; ++i) dut.update(hit(o, kFront, 5.0 - i * kDt, HitKind::kStatic));
  EXPECT_TRUE(dut.motion()[kFront].valid);
  EXPECT_NEAR(dut.motion()[kFront].closing_mps, 1.0, 1e-6);
  EXPECT_NEAR(dut.motion()[kFront].approach_mps, 0.0, 1e-6);
  // Standing still, something on the right side closes at 0.8 m/s by itself.
  Observation still = clear_observation();
  for (int i = 0; i < 10; ++i) {
    dut.update(hit(still, kRight, 6.0 - 0.8 * i * kDt, HitKind::kMoving));
  }
  EXPECT_NEAR(dut.motion()[kRight].approach_mps, 0.8, 1e-6);
}

TEST(AgentRangeRateTest, AJumpOrANewKindIsNotMotion) {
  RangeRateTracker dut(kDt, 0.3, 6.0);
  Observation o = clear_observation();
  for (int i = 0; i < 5; ++i) dut.update(hit(o, kFront, 5.0, HitKind::kMoving));
  EXPECT_TRUE(dut.motion()[kFront].valid);
  dut.update(hit(o, kFront, 3.0, HitKind::kMoving));  // 120 m/s: another object
  EXPECT_FALSE(dut.motion()[kFront].valid);
  dut.update(hit(o, kFront, 3.0, HitKind::kStatic));
  EXPECT_FALSE(dut.motion()[kFront].valid);
  EXPECT_THROW(RangeRateTracker(0.0, 0.3, 6.0), std::invalid_argument);
  Observation bad;
  EXPECT_THROW(dut.update(bad), std::invalid_argument);
}

class AgentMovingLayerTest : public ::testing::Test {
 protected:
  // Feeds `ticks` readings of one moving hit whose range changes at rate_mps.
  Command feed(int sensor, double start_m, double rate_mps, int ticks, double speed_mps = 0.0) {
    Command c;
    for (int i = 0; i < ticks; ++i) {
      Observation o = clear_observation();
      o.forward_speed_mps = speed_mps;
      hit(o, sensor, start_m + rate_mps * i * kDt, HitKind::kMoving);
      c = dut_.step(o);
    }
    return c;
  }
  ControllerParams params_{testing::reactive_fleet_params()};
  FleetController dut_{params_};
};

TEST_F(AgentMovingLayerTest, WaitsForOneCrossingThePathAhead) {
  // A crossing obstacle keeps its range on the front ray.
  const Command c = feed(kFront, 3.0, 0.0, 10, 1.0);
  EXPECT_EQ(dut_.moving_action(), MovingAction::kWait);
  EXPECT_EQ(c.behavior, Behavior::kStop);
  EXPECT_LT(c.forward_force_n, 0.0) << "brakes from 1 m/s";
}

TEST_F(AgentMovingLayerTest, YieldsToOneComingTowardsThePathAndBacksOffWhenNear) {
  feed(kFrontRightLong, 5.0, -1.0, 10);
  EXPECT_EQ(dut_.moving_action(), MovingAction::kWait) << "reaches the hull in ~3.6 s";
  const Command c = feed(kFrontRightShort, 2.4, -1.0, 10);  // clearance ~0.85 m
  EXPECT_EQ(dut_.moving_action(), MovingAction::kBackOff);
  EXPECT_LT(c.forward_force_n, 0.0);
}

TEST_F(AgentMovingLayerTest, IgnoresOneMovingAwayOnADiagonal) {
  const Command c = feed(kFrontLeftLong, 5.0, 1.0, 10);
  EXPECT_EQ(dut_.moving_action(), MovingAction::kNone);
  EXPECT_EQ(c.behavior, Behavior::kGoalSeeking);
  EXPECT_GT(c.forward_force_n, 0.0);
}

TEST_F(AgentMovingLayerTest, LeavesTheLaneOfOneApproachingASideAndKeepsGoing) {
  const Command c = feed(kRight, 3.0, -1.0, 10);  // reaches the hull in ~2 s
  EXPECT_EQ(dut_.moving_action(), MovingAction::kClearLane);
  EXPECT_GT(c.forward_force_n, 0.0);
  // The side ray loses it as the robot drives on: still clearing the lane.
  dut_.step(clear_observation());
  EXPECT_EQ(dut_.moving_action(), MovingAction::kClearLane);
  for (int i = 0; i < 120; ++i) dut_.step(clear_observation());
  EXPECT_EQ(dut_.moving_action(), MovingAction::kNone);
}

TEST_F(AgentMovingLayerTest, BacksOffWhenTheSideThreatMeetsTrafficAhead) {
  for (int i = 0; i < 10; ++i) {
    Observation o = clear_observation();
    hit(o, kRight, 3.0 - i * kDt, HitKind::kMoving);
    hit(o, kFront, 2.5, HitKind::kMoving);
    dut_.step(o);
  }
  EXPECT_EQ(dut_.moving_action(), MovingAction::kBackOff);
}

TEST_F(AgentMovingLayerTest, StopsWaitingForSomethingThatStaysInTheWay) {
  const int ticks = static_cast<int>(params_.moving_wait_max_s / kDt) + 5;
  const Command c = feed(kFront, 3.0, 0.0, ticks);
  EXPECT_EQ(dut_.moving_action(), MovingAction::kNone);
  EXPECT_NE(c.behavior, Behavior::kStop) << "treated as an obstacle (Table 3.1)";
}

TEST(AgentTrackedMovingTest, WithTrackMovingItWaitsForABodyTheTrackerSeesComing) {
  // Driving at 1.5 m/s; a body 4 m to the left of the way 6 m ahead, coming at 1 m/s:
  // no ray sees it yet. With the tracker's tracks the speed profile brakes for it.
  ControllerParams params = testing::reactive_fleet_params();
  params.track_moving = true;
  FleetController tracked(params);
  FleetController rays_only(testing::reactive_fleet_params());
  Observation o = clear_observation();
  o.forward_speed_mps = 1.5;
  Neighbour body;
  body.robot_id = 0;
  body.kind = protocol::BodyKind::kMoving;
  body.rel_x_m = 6.0;
  body.rel_y_m = 4.0;
  body.vy_mps = -1.0;
  body.radius_m = 0.85;
  o.neighbours.push_back(body);
  const Command braked = tracked.step(o);
  const Command driven = rays_only.step(o);
  EXPECT_GT(driven.forward_force_n, 0.0) << "the rays see nothing: it drives on";
  EXPECT_LT(braked.forward_force_n, driven.forward_force_n);
  EXPECT_EQ(tracked.moving_action(), MovingAction::kWait) << "slowing for traffic is not being stuck";
  // A robot reported by the beacon is no tracked body: the speed profile leaves it alone.
  body.kind = protocol::BodyKind::kRobot;
  o.neighbours = {body};
  FleetController robot_beacon(params);
  params.track_moving = false;
  FleetController untracked(params);
  EXPECT_DOUBLE_EQ(robot_beacon.step(o).forward_force_n, untracked.step(o).forward_force_n);
}

TEST_F(AgentMovingLayerTest, CanBeSwitchedOff) {
  params_.moving_avoid = false;
  FleetController plain(params_);
  Observation o = clear_observation();
  hit(o, kFrontRightLong, 6.0, HitKind::kMoving);
  plain.step(o);
  EXPECT_EQ(plain.moving_action(), MovingAction::kNone);
}

TEST(AgentHullGuardTest, BlocksAPushIntoAPointJustAheadOnly) {
  const std::vector<Eigen::Vector2d> ahead{{1.1, -0.9}};
  EXPECT_TRUE(forward_blocked(ahead, 1.0, 0.2));
  EXPECT_FALSE(forward_blocked({{1.1, 1.3}}, 1.0, 0.2)) << "beside the front face";
  EXPECT_FALSE(forward_blocked({{2.0, 0.0}}, 1.0, 0.2));
}

TEST(AgentHullGuardTest, BlocksTheTurnThatSweepsACornerIntoAPoint) {
  // A cube's corner just ahead of the front-right corner (thesis_arena seed 2):
  // turning left swings the front face into it, turning right does not.
  const std::vector<Eigen::Vector2d> corner{{1.1, -0.77}};
  EXPECT_TRUE(turn_blocked(corner, 1.0, 0.2, +1, 0.3));
  EXPECT_FALSE(turn_blocked(corner, 1.0, 0.2, -1, 0.3));
  EXPECT_FALSE(turn_blocked({{3.0, 0.0}}, 1.0, 0.2, +1, 0.3)) << "out of reach";
}

TEST(AgentHullGuardTest, ABlockedTurnDrivesToWhereItIsFree) {
  // A cube face 0.2 m off the right side (clutter_15 seed 13): a right turn
  // swings the front half of that side into what lies beside it there, and
  // the rear half away from it.
  const std::vector<Eigen::Vector2d> front_half{{0.6, -1.2}, {0.3, -1.2}};
  ASSERT_TRUE(turn_blocked(front_half, 1.0, 0.2, -1, 0.3));
  EXPECT_GT(turn_escape_m(front_half, 1.0, 0.2, -1, 0.3, 2.0), 0.0) << "drive on until it is beside the rear half";
  // A corner off the front face's left half: a right turn swings the front-left
  // corner forward into it; backing off frees the turn.
  const std::vector<Eigen::Vector2d> ahead{{1.15, 0.6}};
  ASSERT_TRUE(turn_blocked(ahead, 1.0, 0.2, -1, 0.3));
  EXPECT_LT(turn_escape_m(ahead, 1.0, 0.2, -1, 0.3, 2.0), 0.0);
  // Walls ahead and behind as well: neither way is open.
  std::vector<Eigen::Vector2d> boxed = front_half;
  boxed.push_back({1.1, 0.0});
  boxed.push_back({-1.1, 0.0});
  EXPECT_EQ(turn_escape_m(boxed, 1.0, 0.2, -1, 0.3, 2.0), 0.0);
}

TEST(AgentHullGuardTest, WithGuardEscapeABlockedTurnOnTheSpotDrivesOnInsteadOfBackingOff) {
  ControllerParams params = testing::reactive_fleet_params();
  const std::vector<Eigen::Vector2d> beside_front_half{{0.6, -1.2}, {0.3, -1.2}};
  Command turn_right;
  turn_right.turn_force_n = -40.0;
  turn_right.linear_damping = params.damping_goal;
  Command escaped = turn_right;
  apply_hull_guard(params, beside_front_half, 0.0, 0.0, escaped);
  EXPECT_EQ(escaped.turn_force_n, 0.0);
  EXPECT_GT(escaped.forward_force_n, 0.0);
  params.guard_escape = false;
  Command backed = turn_right;
  apply_hull_guard(params, beside_front_half, 0.0, 0.0, backed);
  EXPECT_LT(backed.forward_force_n, 0.0) << "guard_escape=0: back off, as before";
}

TEST(AgentHullGuardTest, ATurnVeryCloseVetoesDrivesOnToWhereItIsFree) {
  // A cube face 0.2 m off the left side, the goal behind on the left: the turn
  // on the spot towards it swings the hull into the face, and Very-Close
  // vetoes it (thesis_arena seed 6 stood so for 490 s). With guard_escape the
  // robot drives on along the face until the turn is free.
  const auto command_beside_face = [](bool guard_escape) {
    ControllerParams params;  // on a way: the face is off the way, and only Very-Close minds it
    params.guard_margin_m = 0.05;  // the hull guard lets the turn pass: Very-Close stops it
    params.guard_escape = guard_escape;
    FleetController dut(params);
    Observation o = clear_observation();
    hit(o, kLeft, 1.2, HitKind::kStatic);
    o.goal_x_m = -20.0;
    o.goal_y_m = 8.0;
    return dut.step(o);
  };
  const Command escaped = command_beside_face(true);
  EXPECT_EQ(escaped.turn_force_n, 0.0);
  EXPECT_GT(escaped.forward_force_n, 0.0);
  const Command stood = command_beside_face(false);
  EXPECT_EQ(stood.behavior, Behavior::kVeryClose);
  EXPECT_EQ(stood.turn_force_n, 0.0);
  EXPECT_LE(stood.forward_force_n, 1e-9) << "guard_escape=0: nothing moves it";
}

TEST(AgentHullGuardTest, MemoryForgetsOldHitsAndMovesWithTheRobot) {
  HitMemory dut(3);
  Observation o = clear_observation();
  dut.update(hit(o, kFront, 2.0));
  Observation moved = clear_observation();
  moved.x_m = 0.5;
  moved.yaw_rad = kPi / 2;
  const std::vector<Eigen::Vector2d> local = dut.local_points(moved);
  ASSERT_EQ(local.size(), 1u);
  EXPECT_NEAR(local[0].x(), 0.0, 1e-9);
  EXPECT_NEAR(local[0].y(), -1.5, 1e-9) << "the point is now on the right";
  for (int i = 0; i < 3; ++i) dut.update(clear_observation());
  EXPECT_EQ(dut.size(), 0u);
  EXPECT_THROW(HitMemory(0), std::invalid_argument);
}

TEST(AgentHullGuardTest, FleetControllerWillNotTurnIntoACornerItSawAMomentAgo) {
  ControllerParams params = testing::reactive_fleet_params();
  FleetController dut(params);
  // The corner at (1.1, -0.77) was on the front-right short ray a tick ago.
  Observation before = clear_observation();
  hit(before, kFrontRightShort, std::hypot(1.1, 0.77), HitKind::kStatic);
  before.yaw_rad = std::atan2(-0.77, 1.1) + kQuarterPi;  // so that ray pointed at it
  dut.step(before);
  // Now nothing on the rays, and the goal far to the left: the goal-seeking turn is vetoed.
  Observation now = clear_observation();
  now.goal_x_m = 0.0;
  now.goal_y_m = 20.0;
  const Command c = dut.step(now);
  EXPECT_LE(c.turn_force_n, 1e-9);
}

// Closed loop: a box shuttles across the robot's path at 1 m/s, timed so that
// without the moving layer they meet.
class AgentMovingNavigationTest : public ::testing::TestWithParam<bool> {};

TEST_P(AgentMovingNavigationTest, CrossesALaneOfTraffic) {
  ControllerParams params = testing::reactive_fleet_params();
  params.moving_avoid = GetParam();
  testing::WorldHarness sim;
  testing::SimMovingBox lane;
  lane.box = testing::SimBox{{10.0, -5.0}, {0.6, 0.6}, 0.0};
  lane.from_m = {10.0, -9.0};
  lane.to_m = {10.0, 9.0};
  lane.speed_mps = 1.0;
  sim.add_moving(lane);
  sim.add_robot({0.0, 0.0}, 0.0, {20.0, 0.0}, make_controller("fleet", params));
  const bool done = sim.run(90.0);
  const testing::SimRobot& r = sim.robots()[0];
  std::printf("moving_avoid %d reached %d t %.1f moving collisions %d\n", GetParam(), r.reached,
              r.time_to_goal_s, r.moving_collisions);
  if (GetParam()) {
    EXPECT_TRUE(done);
    EXPECT_EQ(r.moving_collisions, 0);
  } else {
    EXPECT_GT(r.moving_collisions, 0) << "the timing is a real threat without the layer";
  }
}

INSTANTIATE_TEST_SUITE_P(AgentMovingLayerOnOff, AgentMovingNavigationTest, ::testing::Bool());

}  // namespace
}  // namespace fleet::agent
