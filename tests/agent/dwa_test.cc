// The dynamic window approach: the window from the force limits, the
// admissible arcs, the choice, and closed-loop runs on the real world (world_harness.h).
#include <gtest/gtest.h>

#include <cstdio>

#include "agent/controller/control_math.h"
#include "agent/controller/dwa_controller.h"
#include "tests/agent/world_harness.h"
#include "tests/agent/synthetic.h"

namespace fleet::agent {
namespace {

using testing::WorldHarness;
using testing::SimBox;

// A wall across the path, x_m ahead of the centre, 10 m wide.
std::vector<Eigen::Vector2d> wall_ahead(double x_m) {
  std::vector<Eigen::Vector2d> points;
  for (double y = -5.0; y <= 5.0; y += 0.25) points.emplace_back(x_m, y);
  return points;
}

TEST(AgentDwaTest, TheWindowIsWhatTheForceLimitsReachInOnePeriod) {
  ControllerParams p;
  p.dwa_window_s = 0.01;
  // 400 N / 10 kg = 40 m/s^2; 40 N x 1 m / 6.67 kg m^2 = 6 rad/s^2.
  const DwaWindow w = dwa_window(p, 1.0, 0.2);
  EXPECT_NEAR(w.v_min_mps, 0.6, 1e-9);
  EXPECT_NEAR(w.v_max_mps, 1.4, 1e-9);
  const double dw = p.max_turn_force_n * p.lever_arm_m / p.yaw_inertia_kgm2 * 0.01;
  EXPECT_NEAR(w.w_min_radps, 0.2 - dw, 1e-9);
  EXPECT_NEAR(w.w_max_radps, 0.2 + dw, 1e-9);
  // Heavier robot, narrower window.
  p.mass_kg = 20.0;
  EXPECT_NEAR(dwa_window(p, 1.0, 0.0).v_max_mps, 1.2, 1e-9);
  // The velocity space bounds it: no reversing, v_max_mps, dwa_max_yaw_rate_radps.
  p.mass_kg = 10.0;
  const DwaWindow rest = dwa_window(p, 0.0, 0.99);
  EXPECT_DOUBLE_EQ(rest.v_min_mps, 0.0);
  EXPECT_DOUBLE_EQ(rest.w_max_radps, p.dwa_max_yaw_rate_radps);
  EXPECT_DOUBLE_EQ(dwa_window(p, 1.95, 0.0).v_max_mps, p.v_max_mps);
}

TEST(AgentDwaTest, AnArcThatCannotStopBeforeTheHitIsNotAdmissible) {
  ControllerParams p;
  p.dwa_safety_margin_m = 0.2;
  const Eigen::Vector2d goal(20.0, 0.0);
  // Front face at 1 m, margin 0.2 m: the wall at 2.0 m leaves 0.8 m; stopping
  // from 2 m/s at 2 m/s^2 takes 1 m, from 0.5 m/s 0.06 m.
  const auto points = wall_ahead(2.0);
  const DwaArc fast = evaluate_arc(p, 2.0, 0.0, points, goal);
  EXPECT_TRUE(fast.collides);
  EXPECT_NEAR(fast.dist_m, 0.8, 0.11);
  EXPECT_FALSE(fast.admissible);
  const DwaArc slow = evaluate_arc(p, 0.5, 0.0, points, goal);
  EXPECT_TRUE(slow.collides);
  EXPECT_TRUE(slow.admissible);
  EXPECT_LT(slow.clearance, 1.0);
  // Without the wall the fast arc is free.
  const DwaArc free = evaluate_arc(p, 2.0, 0.0, {}, goal);
  EXPECT_FALSE(free.collides);
  EXPECT_TRUE(free.admissible);
  EXPECT_DOUBLE_EQ(free.clearance, 1.0);
  EXPECT_DOUBLE_EQ(free.heading, 1.0);
}

TEST(AgentDwaTest, AnObstacleDeadAheadLowersTheChosenSpeed) {
  const ControllerParams p;
  const DwaWindow window{0.0, 2.0, -1.0, 1.0};
  const Eigen::Vector2d goal(20.0, 0.0);
  const DwaArc open = choose_arc(p, window, {}, goal, 20.0);
  ASSERT_TRUE(open.admissible);
  EXPECT_DOUBLE_EQ(open.v_mps, 2.0);
  EXPECT_DOUBLE_EQ(open.w_radps, 0.0);
  const DwaArc blocked = choose_arc(p, window, wall_ahead(1.8), goal, 20.0);
  ASSERT_TRUE(blocked.admissible);
  EXPECT_LT(blocked.v_mps, open.v_mps);
  EXPECT_LE(blocked.v_mps * blocked.v_mps, 2.0 * p.brake_decel_mps2 * blocked.dist_m + 1e-9);
}

TEST(AgentDwaTest, TheControllerBrakesForAWallSeenByTheFrontRay) {
  ControllerParams p;
  DwaController open(p);
  DwaController blocked(p);
  Observation o = testing::clear_observation();
  o.forward_speed_mps = 2.0;
  const Command free = open.step(o);
  testing::hit(o, kFront, 2.0);
  const Command braking = blocked.step(o);
  EXPECT_LT(blocked.last_arc().v_mps, open.last_arc().v_mps);
  EXPECT_LT(braking.forward_force_n, free.forward_force_n);
}

TEST(AgentDwaTest, RejectsAFractionalSampleCount) {
  ControllerParams p;
  p.dwa_v_samples = 2.5;
  EXPECT_NE(testing::error_of([&] { make_controller("dwa", p); }).find("dwa_v_samples"),
            std::string::npos);
}

class AgentDwaNavigationTest : public ::testing::Test {
 protected:
  bool run(Eigen::Vector2d start, double yaw, Eigen::Vector2d goal, double max_s) {
    dut_.add_robot(start, yaw, goal, make_controller("dwa", params_));
    const bool done = dut_.run(max_s);
    const auto& r = dut_.robots()[0];
    const auto* dwa = dynamic_cast<const DwaController*>(r.controller.get());
    std::printf("dwa at %.2f %.2f reached %d t %.1f static %d clearance %.2f escapes %d\n",
                r.position_m.x(), r.position_m.y(), r.reached, r.time_to_goal_s,
                r.static_collisions, r.min_clearance_m, dwa ? dwa->escapes() : -1);
    return done;
  }
  ControllerParams params_;
  WorldHarness dut_;
};

TEST_F(AgentDwaNavigationTest, ReachesAGoalBehindItWithNoObstacles) {
  EXPECT_TRUE(run({0.0, 0.0}, 0.0, {-20.0, 6.0}, 60.0));
}

TEST_F(AgentDwaNavigationTest, GoesAroundABox) {
  dut_.add_box(SimBox{{10.0, 0.3}, {2.0, 2.0}, 0.0});
  EXPECT_TRUE(run({0.0, 0.0}, 0.0, {20.0, 0.0}, 60.0));
  EXPECT_EQ(dut_.robots()[0].static_collisions, 0);
}

TEST_F(AgentDwaNavigationTest, EscapesTheAppendixUShape) {
  const Eigen::Vector2d goal(0.0, 20.0);
  dut_.add_box(SimBox{goal - Eigen::Vector2d(0.0, 10.0), {3.0, 3.0}, 0.0});
  dut_.add_box(SimBox{goal - Eigen::Vector2d(-6.0, 15.0), {3.0, 3.0}, 0.0});
  dut_.add_box(SimBox{goal - Eigen::Vector2d(6.0, 15.0), {3.0, 3.0}, 0.0});
  EXPECT_TRUE(run({0.0, -10.0}, kHalfPi, goal, 180.0));
  EXPECT_EQ(dut_.robots()[0].static_collisions, 0);
}

}  // namespace
}  // namespace fleet::agent
