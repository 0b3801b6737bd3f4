// Bug2: the m-line, hit and leave points and the unreachable verdict from
// constructed observations, and closed-loop runs on the real world (world_harness.h).
#include <gtest/gtest.h>

#include <cstdio>

#include "agent/controller/bug2_controller.h"
#include "agent/controller/control_math.h"
#include "tests/agent/world_harness.h"
#include "tests/agent/synthetic.h"

namespace fleet::agent {
namespace {

using testing::clear_observation;
using testing::hit;
using testing::WorldHarness;
using testing::SimBox;

// One-tick memory: each constructed observation stands alone.
ControllerParams unit_params() {
  ControllerParams p;
  p.bug2_memory_s = p.control_dt_s;
  return p;
}

Observation at(double x, double y, double yaw) {
  Observation o = clear_observation();  // goal (20, 0)
  o.x_m = x;
  o.y_m = y;
  o.yaw_rad = yaw;
  return o;
}

// Starts at the origin (m-line along x to (20, 0)) and hits a wall 0.6 m
// ahead of the front face at x = 5.
Bug2Controller hit_at_five(const ControllerParams& p) {
  Bug2Controller bug(p);
  bug.step(at(0.0, 0.0, 0.0));
  Observation o = at(5.0, 0.0, 0.0);
  hit(o, kFront, 1.6);
  bug.step(o);
  return bug;
}

TEST(AgentBug2Test, TheMLineStartsAtTheFirstPoseAndAWallAheadIsAHitPoint) {
  Bug2Controller bug(unit_params());
  Command c = bug.step(at(0.0, 0.0, 0.0));
  EXPECT_EQ(bug.mode(), Bug2Mode::kToGoal);
  EXPECT_EQ(c.behavior, Behavior::kGoalSeeking);
  EXPECT_GT(c.forward_force_n, 0.0);
  EXPECT_DOUBLE_EQ(bug.mline_start().x(), 0.0);
  // Far hits do not stop motion to the goal.
  Observation far = at(1.0, 0.0, 0.0);
  hit(far, kFront, 6.0);
  bug.step(far);
  EXPECT_EQ(bug.mode(), Bug2Mode::kToGoal);

  bug = hit_at_five(unit_params());
  EXPECT_EQ(bug.mode(), Bug2Mode::kFollow);
  EXPECT_DOUBLE_EQ(bug.hit_point().x(), 5.0);
  EXPECT_DOUBLE_EQ(bug.hit_distance_m(), 15.0);
  EXPECT_EQ(bug.follow_episodes(), 1);
}

TEST(AgentBug2Test, LeavesOnTheMLineCloserThanTheHitPointWithTheWayFree) {
  Bug2Controller bug = hit_at_five(unit_params());
  // Round the obstacle, back on the m-line at x = 12, the wall now behind on
  // the right side and nothing towards the goal.
  Observation o = at(12.0, 0.1, -kHalfPi);
  hit(o, kRight, 1.8);
  const Command c = bug.step(o);
  EXPECT_EQ(bug.mode(), Bug2Mode::kToGoal);
  EXPECT_EQ(c.behavior, Behavior::kGoalSeeking);
}

TEST(AgentBug2Test, KeepsFollowingOffTheMLine) {
  Bug2Controller bug = hit_at_five(unit_params());
  Observation o = at(12.0, 2.0, -kHalfPi);  // closer, way free, but 2 m off the line
  const Command c = bug.step(o);
  EXPECT_EQ(bug.mode(), Bug2Mode::kFollow);
  EXPECT_EQ(c.behavior, Behavior::kFollowWall);
}

TEST(AgentBug2Test, KeepsFollowingOnTheMLineWhenNotCloserThanTheHitPoint) {
  Bug2Controller bug = hit_at_five(unit_params());
  // On the m-line behind the hit point: farther from the goal.
  bug.step(at(5.0, 4.0, kPi));  // away from the hit region first
  bug.step(at(1.0, 0.1, 0.0));
  EXPECT_EQ(bug.mode(), Bug2Mode::kFollow);
  // On the line just past the hit point, inside the leave margin.
  bug.step(at(5.3, 0.0, 0.0));
  EXPECT_NE(bug.mode(), Bug2Mode::kToGoal);
}

TEST(AgentBug2Test, KeepsFollowingWhenTheWayToTheGoalIsBlocked) {
  Bug2Controller bug = hit_at_five(unit_params());
  Observation o = at(12.0, 0.0, 0.0);  // closer, on the line, facing the goal
  hit(o, kFront, 2.0);                 // but the obstacle goes on ahead
  bug.step(o);
  EXPECT_EQ(bug.mode(), Bug2Mode::kFollow);
}

TEST(AgentBug2Test, BackAtTheHitPointWithoutLeavingTheGoalIsUnreachable) {
  Bug2Controller bug = hit_at_five(unit_params());
  Observation away = at(5.0, 6.0, kPi);  // round the far side of an enclosure
  hit(away, kRight, 1.8);
  bug.step(away);
  EXPECT_EQ(bug.mode(), Bug2Mode::kFollow);
  Observation back = at(5.2, -0.4, kHalfPi);
  hit(back, kRight, 1.8);
  const Command c = bug.step(back);
  EXPECT_EQ(bug.mode(), Bug2Mode::kUnreachable);
  EXPECT_EQ(c.behavior, Behavior::kStop);
}

TEST(AgentBug2Test, FollowsWithTheBoundaryOnTheChosenSide) {
  // Hit with a wall ahead: the default turns left (boundary on the right).
  Bug2Controller left = hit_at_five(unit_params());
  Observation o = at(5.0, 0.0, 0.0);
  hit(o, kFront, 1.6);
  EXPECT_GT(left.step(o).turn_force_n, 0.0);
  ControllerParams p = unit_params();
  p.bug2_wall_on_left = true;
  Bug2Controller right = hit_at_five(p);
  EXPECT_LT(right.step(o).turn_force_n, 0.0);
}

TEST(AgentBug2Test, DistanceToTheMLineSegment) {
  const Eigen::Vector2d a(0.0, 0.0), b(10.0, 0.0);
  EXPECT_DOUBLE_EQ(distance_to_segment_m({5.0, 2.0}, a, b), 2.0);
  EXPECT_DOUBLE_EQ(distance_to_segment_m({13.0, 4.0}, a, b), 5.0);  // beyond the goal
  EXPECT_DOUBLE_EQ(distance_to_segment_m({-3.0, 0.0}, a, b), 3.0);  // behind the start
}

class AgentBug2NavigationTest : public ::testing::Test {
 protected:
  bool run(Eigen::Vector2d start, double yaw, Eigen::Vector2d goal, double max_s) {
    dut_.add_robot(start, yaw, goal, make_controller("bug2", params_));
    const bool done = dut_.run(max_s);
    const auto& r = dut_.robots()[0];
    std::printf("bug2 at %.2f %.2f reached %d t %.1f static %d clearance %.2f\n",
                r.position_m.x(), r.position_m.y(), r.reached, r.time_to_goal_s,
                r.static_collisions, r.min_clearance_m);
    return done;
  }
  ControllerParams params_;
  WorldHarness dut_;
};

TEST_F(AgentBug2NavigationTest, GoesAroundABox) {
  dut_.add_box(SimBox{{10.0, 0.3}, {2.0, 2.0}, 0.0});
  EXPECT_TRUE(run({0.0, 0.0}, 0.0, {20.0, 0.0}, 90.0));
  EXPECT_EQ(dut_.robots()[0].static_collisions, 0);
}

TEST_F(AgentBug2NavigationTest, EscapesTheAppendixUShape) {
  const Eigen::Vector2d goal(0.0, 20.0);
  dut_.add_box(SimBox{goal - Eigen::Vector2d(0.0, 10.0), {3.0, 3.0}, 0.0});
  dut_.add_box(SimBox{goal - Eigen::Vector2d(-6.0, 15.0), {3.0, 3.0}, 0.0});
  dut_.add_box(SimBox{goal - Eigen::Vector2d(6.0, 15.0), {3.0, 3.0}, 0.0});
  EXPECT_TRUE(run({0.0, -10.0}, kHalfPi, goal, 180.0));
  EXPECT_EQ(dut_.robots()[0].static_collisions, 0);
}

TEST_F(AgentBug2NavigationTest, EscapesADeepUOfThinWalls) {
  dut_.add_box(SimBox{{0.0, 12.0}, {6.0, 0.5}, 0.0});
  dut_.add_box(SimBox{{-6.0, 7.0}, {0.5, 5.0}, 0.0});
  dut_.add_box(SimBox{{6.0, 7.0}, {0.5, 5.0}, 0.0});
  EXPECT_TRUE(run({0.0, -6.0}, kHalfPi, {0.0, 20.0}, 240.0));
  EXPECT_EQ(dut_.robots()[0].static_collisions, 0);
}

TEST_F(AgentBug2NavigationTest, StopsWhenTheGoalIsEnclosed) {
  // A closed room of thin walls round the goal.
  const Eigen::Vector2d goal(20.0, 0.0);
  dut_.add_box(SimBox{{20.0, 5.0}, {5.5, 0.5}, 0.0});
  dut_.add_box(SimBox{{20.0, -5.0}, {5.5, 0.5}, 0.0});
  dut_.add_box(SimBox{{15.0, 0.0}, {0.5, 5.5}, 0.0});
  dut_.add_box(SimBox{{25.0, 0.0}, {0.5, 5.5}, 0.0});
  dut_.add_robot({0.0, 0.0}, 0.0, goal, make_controller("bug2", params_));
  dut_.run(240.0);
  const auto* bug = dynamic_cast<const Bug2Controller*>(dut_.robots()[0].controller.get());
  ASSERT_NE(bug, nullptr);
  EXPECT_FALSE(dut_.robots()[0].reached);
  EXPECT_EQ(bug->mode(), Bug2Mode::kUnreachable);
  EXPECT_EQ(dut_.robots()[0].static_collisions, 0);
}

}  // namespace
}  // namespace fleet::agent
