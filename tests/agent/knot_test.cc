// The fleet controller's knot breaker (knot_break): robots that hold each
// other up on their ways draw, each from its own stream, to stand (yield) or to
// go on with robots at the thesis' single thresholds; robots that hold one up
// stall after stall filed on the map for a while (parked_guess); and two
// robots that cross in a door, passing each other's front corner (diagonal_pass).
#include <cmath>

#include <gtest/gtest.h>

#include "agent/controller/control_math.h"
#include "agent/controller/fleet_controller.h"
#include "tests/agent/synthetic.h"
#include "tests/agent/world_harness.h"

namespace fleet::agent {
namespace {

using testing::clear_observation;
using testing::hit;

TEST(AgentKnotTest, TheDrawsAreTheSameForTheSameStreamAndDifferAcrossStreams) {
  double sum = 0.0;
  int above_half = 0;
  int differ = 0;
  constexpr int kDraws = 2000;
  for (int n = 0; n < kDraws; ++n) {
    const double u = knot_draw(7.0, n);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ASSERT_EQ(u, knot_draw(7.0, n)) << "lockstep runs must replay the same draws";
    sum += u;
    above_half += u >= 0.5 ? 1 : 0;
    differ += u != knot_draw(8.0, n) ? 1 : 0;
  }
  EXPECT_NEAR(sum / kDraws, 0.5, 0.03);
  EXPECT_NEAR(static_cast<double>(above_half) / kDraws, 0.5, 0.04) << "go and yield equally likely";
  EXPECT_EQ(differ, kDraws) << "two robots' streams";
}

// The first seed from `from` whose first draw is a go (true) or a yield.
double seed_drawing(bool go, double from = 0.0) {
  double seed = from;
  while ((knot_draw(seed, 0) >= 0.5) != go) seed += 1.0;
  return seed;
}

// A robot on its way, held up by a robot 3 m ahead on the front ray: inside
// the doubled front threshold (3.32 m), outside the single one (2.16 m).
Observation held_by_robot() {
  Observation o = clear_observation();
  o.goal_x_m = 30.0;
  hit(o, kFront, 3.0, HitKind::kRobot);
  return o;
}

// Steps `dut` until its first stall among robots draws a role, then one tick
// more (the first the role acts on); returns that tick's command.
Command step_past_the_stall(FleetController& dut, const ControllerParams& params, const Observation& o) {
  const int stall_ticks = static_cast<int>(std::ceil(params.plan_stuck_s / params.control_dt_s));
  int ticks = 0;
  while (dut.knot_role() == KnotRole::kNone && ticks < 2 * stall_ticks) {
    dut.step(o);
    ++ticks;
  }
  EXPECT_GE(ticks, stall_ticks) << "no draw before plan_stuck_s without progress";
  EXPECT_LE(ticks, stall_ticks + 2);
  return dut.step(o);
}

TEST(AgentKnotTest, HeldUpByARobotARobotThatDrawsYieldStandsStill) {
  ControllerParams params;
  params.knot_seed = seed_drawing(false);
  FleetController dut{params};
  const Observation o = held_by_robot();
  EXPECT_EQ(dut.step(o).behavior, Behavior::kBackwardMove) << "Table 3.1 at the doubled threshold";
  const Command c = step_past_the_stall(dut, params, o);
  EXPECT_EQ(dut.knot_role(), KnotRole::kYield);
  EXPECT_EQ(c.behavior, Behavior::kStop);
  EXPECT_DOUBLE_EQ(c.forward_force_n, 0.0) << "standing, it brakes nothing and pushes nothing";
  EXPECT_DOUBLE_EQ(c.turn_force_n, 0.0);
  // It stands at most 1.5 knot_yield_s, then drives by the rules again.
  const int hold = static_cast<int>(std::ceil(1.5 * params.knot_yield_s / params.control_dt_s));
  for (int i = 0; i < hold && dut.knot_role() == KnotRole::kYield; ++i) dut.step(o);
  EXPECT_EQ(dut.knot_role(), KnotRole::kNone);
  EXPECT_EQ(dut.step(o).behavior, Behavior::kBackwardMove);
}

TEST(AgentKnotTest, HeldUpByARobotARobotThatDrawsGoDrivesOnAtTheSingleThreshold) {
  ControllerParams params;
  params.knot_seed = seed_drawing(true);
  FleetController dut{params};
  const Observation o = held_by_robot();
  const Command c = step_past_the_stall(dut, params, o);
  EXPECT_EQ(dut.knot_role(), KnotRole::kGo);
  EXPECT_NE(c.behavior, Behavior::kBackwardMove) << "3 m is outside the single front threshold";
  EXPECT_GE(c.forward_force_n, 0.0) << "no more backing off: it turns to pass (keep right) and drives on";
  // Closer than the single threshold it backs off, straight: a turn would swing
  // a corner into the robot it goes past.
  Observation close = o;
  hit(close, kFront, 2.0, HitKind::kRobot);
  const Command back = dut.step(close);
  EXPECT_EQ(back.behavior, Behavior::kBackwardMove);
  EXPECT_LT(back.forward_force_n, 0.0);
  EXPECT_DOUBLE_EQ(back.turn_force_n, 0.0) << "no yaw rate, no turn";
}

TEST(AgentKnotTest, WithoutTheKnotBreakerTheRobotKeepsBackingOff) {
  ControllerParams params;
  params.knot_break = false;
  FleetController dut{params};
  const Observation o = held_by_robot();
  const int ticks = static_cast<int>(std::ceil(3.0 * params.plan_stuck_s / params.control_dt_s));
  for (int i = 0; i < ticks; ++i) {
    ASSERT_EQ(dut.step(o).behavior, Behavior::kBackwardMove) << i;
    ASSERT_EQ(dut.knot_role(), KnotRole::kNone);
  }
}

TEST(AgentKnotTest, HeldUpByAStaticObstacleThereIsNoDraw) {
  ControllerParams params;
  FleetController dut{params};
  Observation o = clear_observation();  // nothing on the rays: a corner between them
  o.goal_x_m = 30.0;
  const int ticks = static_cast<int>(std::ceil(2.5 * params.plan_stuck_s / params.control_dt_s));
  for (int i = 0; i < ticks; ++i) {
    dut.step(o);
    ASSERT_EQ(dut.knot_role(), KnotRole::kNone) << i;
  }
}

// A robot held up by a robot 3 m ahead, stall after stall (the knot breaker
// off, so it never stands and the stalls come every plan_stuck_s).
FleetController held_for(ControllerParams params, const Observation& o, double seconds) {
  params.knot_break = false;
  FleetController dut{params};
  const int ticks = static_cast<int>(std::ceil(seconds / params.control_dt_s));
  for (int i = 0; i < ticks; ++i) dut.step(o);
  return dut;
}

bool occupied_at(const FleetController& dut, double x_m, double y_m) {
  const Eigen::Vector2i cell = dut.map()->cell_of({x_m, y_m});
  return dut.map()->occupied(cell.x(), cell.y());
}

TEST(AgentParkedGuessTest, HeldUpByARobotStallAfterStallItFilesTheRobotAsAGuessForAWhile) {
  ControllerParams params;
  const Observation o = held_by_robot();  // its face 3 m ahead, its body to 4 m
  // Three stalls file nothing; the fourth files the robot.
  const FleetController three = held_for(params, o, 3.5 * params.plan_stuck_s);
  EXPECT_EQ(three.map()->occupied_cells(), 0);
  const FleetController four = held_for(params, o, 4.5 * params.plan_stuck_s);
  EXPECT_GT(four.map()->guessed_cells(), 0);
  EXPECT_TRUE(occupied_at(four, 3.0, 0.0));
  EXPECT_TRUE(occupied_at(four, 3.6, 0.0));
  // parked_forget_s after the last filing, the guesses are gone (the next
  // stall files them again, so look just before it).
  params.parked_forget_s = 2.0;
  const FleetController forgot = held_for(params, o, 4.5 * params.plan_stuck_s + params.parked_forget_s);
  EXPECT_FALSE(occupied_at(forgot, 3.0, 0.0));
  params.parked_guess = false;
  EXPECT_EQ(held_for(params, o, 4.5 * params.plan_stuck_s).map()->occupied_cells(), 0);
}

TEST(AgentParkedGuessTest, NearWallsTheRobotIsNotFiled) {
  ControllerParams params;
  Observation o = held_by_robot();
  // Walls either side of the robot ahead, at (2.12, +-2.12): within plan_soft_m
  // (2.6 m) of its near face, not of its far side.
  hit(o, kFrontLeftShort, 3.0, HitKind::kStatic);
  hit(o, kFrontRightShort, 3.0, HitKind::kStatic);
  const FleetController dut = held_for(params, o, 4.5 * params.plan_stuck_s);
  EXPECT_FALSE(occupied_at(dut, 3.0, 0.0)) << "a door's robots would close the door";
  EXPECT_GT(dut.map()->guessed_cells(), 0) << "its far side, away from the walls, is filed";
}

// Two robots in a 6 m door: a wall across x = 0, open for |y| < 3. (The knot
// breaker's own door is an integration test: tests/integration/controller_test.cc.)
class AgentDoorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sim_.add_box(testing::SimBox{{0.0, 9.0}, {0.25, 6.0}, 0.0});   // y from 3 to 15
    sim_.add_box(testing::SimBox{{0.0, -9.0}, {0.25, 6.0}, 0.0});  // y from -15 to -3
    // The 30 x 30 m arena's walls: no way round the wall.
    sim_.add_box(testing::SimBox{{0.0, 15.5}, {16.0, 0.5}, 0.0});
    sim_.add_box(testing::SimBox{{0.0, -15.5}, {16.0, 0.5}, 0.0});
    sim_.add_box(testing::SimBox{{15.5, 0.0}, {0.5, 16.0}, 0.0});
    sim_.add_box(testing::SimBox{{-15.5, 0.0}, {0.5, 16.0}, 0.0});
  }
  // Robot 0 from `start` to `goal`, robot 1 the same turned by 180 degrees;
  // without the knot breaker, so what passes is the rules alone.
  void add_pair(Eigen::Vector2d start, Eigen::Vector2d goal) {
    for (int id = 0; id < 2; ++id) {
      ControllerParams params;
      params.knot_break = false;
      const double s = id == 0 ? 1.0 : -1.0;
      const Eigen::Vector2d to_goal = s * (goal - start);  // each starts facing its goal
      sim_.add_robot(s * start, std::atan2(to_goal.y(), to_goal.x()), s * goal, make_controller("fleet", params));
    }
  }
  void expect_no_contact() {
    for (const testing::SimRobot& robot : sim_.robots()) {
      EXPECT_EQ(robot.robot_collisions, 0);
      EXPECT_EQ(robot.static_collisions, 0);
    }
  }
  testing::WorldHarness sim_;
};

// Each coming from the side the other leaves by, keeping right: their ways
// cross in the door, and each ends beside the other's front corner. Goal
// seeking turned back into the robot the short diagonal had just turned it
// away from, tick after tick: both stood there 120 s (diagonal_pass in a lane).
TEST_F(AgentDoorTest, CrossingInTheDoorBothPassWithoutTurningBackIntoEachOther) {
  add_pair({-8.0, 4.0}, {8.0, 4.0});
  EXPECT_TRUE(sim_.run(60.0)) << "both through within 60 s";
  expect_no_contact();
}

}  // namespace
}  // namespace fleet::agent
