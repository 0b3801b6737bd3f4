// The fleet controller's map and ways: what a static hit marks, the clearance
// zones, shortest ways round walls and through gaps, the way's aim point, the
// stall rule, and the whole controller leaving traps and rooms on its way.
#include <cmath>

#include <gtest/gtest.h>

#include "agent/controller/control_math.h"
#include "agent/controller/fleet_controller.h"
#include "agent/controller/grid_path.h"
#include "agent/controller/obstacle_map.h"
#include "tests/agent/world_harness.h"
#include "tests/agent/synthetic.h"

namespace fleet::agent {
namespace {

using testing::clear_observation;
using testing::hit;

ObstacleMapSpec spec() {
  ObstacleMapSpec s;
  s.cell_m = 0.25;
  s.hard_radius_m = 1.0;
  s.close_radius_m = 1.3;
  s.soft_radius_m = 2.5;
  s.margin_m = 10.0;
  return s;
}

// A wall of hit points along x = wall_x from y_from to y_to.
void wall(ObstacleMap& map, double wall_x, double y_from, double y_to) {
  for (double y = y_from; y <= y_to + 1e-9; y += 0.1) map.mark_occupied({wall_x, y});
}

double length_of(const std::vector<Eigen::Vector2d>& path) {
  double total = 0.0;
  for (size_t i = 1; i < path.size(); ++i) total += (path[i] - path[i - 1]).norm();
  return total;
}

TEST(AgentObstacleMapTest, AHitBlocksItsClearanceAndMarksItsZones) {
  ObstacleMap map({0.0, 0.0}, {10.0, 0.0}, spec());
  EXPECT_TRUE(map.mark_occupied({5.0, 0.0}));
  EXPECT_FALSE(map.mark_occupied({5.05, 0.05})) << "the same cell";
  EXPECT_EQ(map.occupied_cells(), 1);
  const auto at = [&map](double x, double y) { return map.cell_of({x, y}); };
  const Eigen::Vector2i hit_cell = at(5.0, 0.0);
  const Eigen::Vector2i near_cell = at(5.0, 0.75);
  const Eigen::Vector2i close_cell = at(5.0, 1.25);
  const Eigen::Vector2i soft_cell = at(5.0, 2.0);
  const Eigen::Vector2i free_cell = at(5.0, 3.0);
  EXPECT_TRUE(map.occupied(hit_cell.x(), hit_cell.y()));
  EXPECT_TRUE(map.blocked(near_cell.x(), near_cell.y()));
  EXPECT_FALSE(map.blocked(close_cell.x(), close_cell.y()));
  EXPECT_TRUE(map.close_to_obstacle(close_cell.x(), close_cell.y()));
  EXPECT_TRUE(map.near_obstacle(soft_cell.x(), soft_cell.y()));
  EXPECT_FALSE(map.near_obstacle(free_cell.x(), free_cell.y()));
  EXPECT_TRUE(map.blocked(-1, 0)) << "outside the map";
  std::vector<Eigen::Vector2d> near;
  map.hits_near({5.0, 1.0}, 1.5, near);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_DOUBLE_EQ(near[0].x(), 5.0) << "the hit point itself, not the cell centre";
}

TEST(AgentObstacleMapTest, StaticHitsOfTheRaysLandWhereTheRaysEnd) {
  ObstacleMap map({0.0, 0.0}, {20.0, 0.0}, spec());
  Observation o = clear_observation();
  o.x_m = 2.0;
  o.y_m = 1.0;
  o.yaw_rad = kHalfPi;  // facing +y: the front ray points along world +y
  hit(o, kFront, 3.0, HitKind::kStatic);
  hit(o, kLeft, 2.0, HitKind::kRobot);  // robots are not filed
  EXPECT_TRUE(map.add_static_hits(o));
  EXPECT_EQ(map.occupied_cells(), 1);
  const Eigen::Vector2i cell = map.cell_of({2.0, 4.0});
  EXPECT_TRUE(map.occupied(cell.x(), cell.y()));
  // The same ray a little further along a face on the next tick: the face between is filed too.
  o.x_m = 2.5;
  map.add_static_hits(o);
  EXPECT_EQ(map.occupied_cells(), 3) << "two hits 0.5 m apart and the cell between them";
  // A jump (another object) is not bridged.
  o.x_m = 5.0;
  map.add_static_hits(o);
  EXPECT_EQ(map.occupied_cells(), 4);
}

TEST(AgentGridPathTest, OpenFloorGivesTheStraightWay) {
  ObstacleMap map({0.0, 0.0}, {20.0, 0.0}, spec());
  PathQuery q;
  q.start_m = {0.0, 0.0};
  q.goal_m = {20.0, 0.0};
  const auto path = plan_path(map, q);
  ASSERT_FALSE(path.empty());
  EXPECT_NEAR(length_of(path), 20.0 - q.goal_slack_m, 0.5);
  EXPECT_LT((path.back() - q.goal_m).norm(), q.goal_slack_m + 1e-9);
}

TEST(AgentGridPathTest, AWallIsPassedThroughItsGapAndAClosedOneHasNoWay) {
  ObstacleMap open(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(20.0, 0.0), spec());
  wall(open, 10.0, -10.0, 4.0);  // a 3 m gap above y = 7 (the map reaches y = 10)
  wall(open, 10.0, 7.0, 10.0);
  PathQuery q;
  q.start_m = {0.0, 0.0};
  q.goal_m = {20.0, 0.0};
  const auto path = plan_path(open, q);
  ASSERT_FALSE(path.empty());
  bool through_gap = false;
  for (const auto& p : path) through_gap = through_gap || (std::abs(p.x() - 10.0) < 0.2 && p.y() > 4.9 && p.y() < 6.1);
  EXPECT_TRUE(through_gap) << "the way goes through the gap, 1 m clear of both ends";
  ObstacleMap narrow(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(20.0, 0.0), spec());
  wall(narrow, 10.0, -10.0, 4.0);  // a 1.8 m gap: narrower than the robot
  wall(narrow, 10.0, 5.8, 10.0);
  EXPECT_TRUE(plan_path(narrow, q).empty());
}

TEST(AgentGridPathTest, AStartTouchingAWallLeavesToTheNearestFreeCell) {
  ObstacleMap map({0.0, 0.0}, {10.0, 0.0}, spec());
  wall(map, -0.5, -5.0, 5.0);  // 0.5 m behind the start: the start cell is blocked
  PathQuery q;
  q.start_m = {0.0, 0.0};
  q.goal_m = {10.0, 0.0};
  const auto path = plan_path(map, q);
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), q.start_m);
  const Eigen::Vector2i second = map.cell_of(path[1]);
  EXPECT_FALSE(map.blocked(second.x(), second.y()));
}

TEST(AgentGridPathTest, TheAimPointIsLookaheadAlongTheWay) {
  const std::vector<Eigen::Vector2d> path{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {3, 3}};
  size_t index = 0;
  const Eigen::Vector2d aim = carrot_on_path(path, {1.1, 0.2}, 2.5, &index);
  EXPECT_EQ(index, 1u);
  EXPECT_NEAR(aim.x(), 3.0, 1e-9);
  EXPECT_NEAR(aim.y(), 0.5, 1e-9);
  EXPECT_EQ(carrot_on_path(path, {3.0, 2.9}, 5.0, &index), path.back());
}

TEST(AgentWayTest, FollowsAWayFromTheFirstStepAndReportsIt) {
  FleetController dut{ControllerParams{}};
  Observation o = clear_observation();
  o.goal_x_m = 30.0;
  dut.step(o);
  EXPECT_TRUE(dut.on_way());
  ASSERT_FALSE(dut.way().empty());
  EXPECT_NEAR(dut.way().back().x(), 30.0, 2.0);
}

TEST(AgentWayTest, HeldUpWithNothingInSightItMarksWhatIsAheadBlocked) {
  ControllerParams params;
  FleetController dut{params};
  Observation o = clear_observation();  // the robot stands still, no ray sees anything
  o.goal_x_m = 30.0;
  const int ticks = static_cast<int>(std::ceil(2.5 * params.plan_stuck_s / params.control_dt_s));
  for (int i = 0; i < ticks; ++i) dut.step(o);
  ASSERT_NE(dut.map(), nullptr);
  EXPECT_GT(dut.map()->occupied_cells(), 0) << "a corner between the rays is assumed just ahead";
  // Just ahead of the front face: half-extent plus half a cell.
  const Eigen::Vector2i ahead = dut.map()->cell_of({params.robot_half_extent_m + 0.5 * params.plan_cell_m, 0.0});
  EXPECT_TRUE(dut.map()->occupied(ahead.x(), ahead.y()));
}

TEST(AgentWayTest, HeldUpWhileTheRaysKeepFilingNewHitsItStillStalls) {
  // Wedged in place, the rays keep finding new cells of what is round the
  // robot, so the map changes and the way is planned anew every plan_replan_s.
  // A new way must not restart the stall clock, or the robot never stalls.
  ControllerParams params;
  FleetController dut{params};
  Observation o = clear_observation();
  o.goal_x_m = 30.0;
  const int ticks = static_cast<int>(std::ceil(2.5 * params.plan_stuck_s / params.control_dt_s));
  const int ticks_per_cell = static_cast<int>(std::ceil(params.plan_replan_s / params.control_dt_s));
  for (int i = 0; i < ticks; ++i) {
    // A new cell every plan_replan_s, on the side rays, off the way: it blocks
    // nothing, but the map changes and the way is planned anew.
    const int k = (i / ticks_per_cell) % 30;
    const double range_m = 2.5 + params.plan_cell_m * (k % 15);
    hit(o, k < 15 ? kLeft : kRight, std::min(range_m, o.rays[kLeft].max_range_m), HitKind::kStatic);
    dut.step(o);
  }
  ASSERT_NE(dut.map(), nullptr);
  EXPECT_GT(dut.map()->guessed_cells(), 0) << "no stall in " << ticks << " ticks without progress";
  const Eigen::Vector2i ahead = dut.map()->cell_of({params.robot_half_extent_m + 0.5 * params.plan_cell_m, 0.0});
  EXPECT_TRUE(dut.map()->occupied(ahead.x(), ahead.y()));
}

TEST(AgentObstacleMapTest, GuessedCellsAreFreedAgainButWhatARaySawStays) {
  ObstacleMap map({0.0, 0.0}, {10.0, 0.0}, spec());
  EXPECT_TRUE(map.mark_guessed({5.0, 0.0}));
  EXPECT_TRUE(map.mark_guessed({5.0, 2.0}));
  EXPECT_FALSE(map.mark_occupied({5.0, 2.0})) << "a ray's hit in a guessed cell: not new, but seen now";
  EXPECT_EQ(map.guessed_cells(), 2);
  const Eigen::Vector2i guessed = map.cell_of({5.0, 0.0});
  const Eigen::Vector2i seen = map.cell_of({5.0, 2.0});
  const Eigen::Vector2i beside = map.cell_of({5.0, -0.5});  // within the hard radius of the guess only
  EXPECT_TRUE(map.blocked(beside.x(), beside.y()));
  EXPECT_EQ(map.clear_guesses(), 1);
  EXPECT_EQ(map.guessed_cells(), 0);
  EXPECT_FALSE(map.occupied(guessed.x(), guessed.y()));
  EXPECT_FALSE(map.blocked(beside.x(), beside.y())) << "its zones are freed with it";
  EXPECT_FALSE(map.near_obstacle(beside.x(), beside.y() - 8)) << "nothing else counts there";
  EXPECT_TRUE(map.occupied(seen.x(), seen.y()));
  EXPECT_EQ(map.occupied_cells(), 1);
}

TEST(AgentObstacleMapTest, AGuessMadeTwiceIsStillAGuess) {
  // Two stalls in one place guess the same cells: they stay guesses, freed
  // with the rest (once, the second guess counted as a sighting and closed the
  // gap for good: clutter_10 seed 18).
  ObstacleMap map({0.0, 0.0}, {10.0, 0.0}, spec());
  EXPECT_TRUE(map.mark_guessed({5.0, 0.0}));
  EXPECT_FALSE(map.mark_guessed({5.0, 0.0})) << "not new";
  EXPECT_EQ(map.clear_guesses(), 1);
  EXPECT_EQ(map.occupied_cells(), 0);
  map.mark_occupied({5.0, 2.0});
  EXPECT_FALSE(map.mark_guessed({5.0, 2.0})) << "seen already";
  EXPECT_EQ(map.clear_guesses(), 0);
  EXPECT_EQ(map.occupied_cells(), 1);
}

TEST(AgentGridPathTest, TheAimPointInSightDoesNotCutTheBendsCorner) {
  // A way round the corner of a wall ending at (5, 3): east along y = 1.2 to
  // x = 6.5, then north. The look-ahead's point lies up the north leg; the
  // line to it passes nearer the corner than the way does.
  ObstacleMap map({0.0, 0.0}, {10.0, 10.0}, spec());
  for (double x = 0.0; x <= 5.0 + 1e-9; x += 0.1) map.mark_occupied({x, 3.0});
  std::vector<Eigen::Vector2d> path;
  for (double x = 3.0; x <= 6.5 + 1e-9; x += 0.25) path.push_back({x, 1.2});
  for (double y = 1.45; y <= 8.0 + 1e-9; y += 0.25) path.push_back({6.5, y});
  size_t index = 0;
  const Eigen::Vector2d robot{4.5, 1.2};
  const Eigen::Vector2d far = carrot_on_path(path, robot, 4.0, &index);
  ASSERT_GT(far.y(), 3.0);
  const Eigen::Vector2d near = carrot_in_sight(map, path, robot, far, 4.0, index);
  EXPECT_LT((near - robot).norm(), (far - robot).norm());
  EXPECT_GE((near - robot).norm(), 1.5) << "no nearer than half the look-ahead";
  // In the open the two agree.
  ObstacleMap open({0.0, 0.0}, {10.0, 10.0}, spec());
  EXPECT_EQ(carrot_in_sight(open, path, robot, far, 4.0, index), far);
}

TEST(AgentGridPathTest, AWayClosedOnlyByGuessesIsFoundAgain) {
  // A corridor whose only gap a stall guessed blocked: the controller's
  // replan forgets the guesses when they leave no way (FleetController::replan).
  ObstacleMap map({0.0, 0.0}, {10.0, 0.0}, spec());
  wall(map, 5.0, -10.0, -1.6);
  wall(map, 5.0, 1.6, 10.0);
  for (double y = -1.5; y <= 1.5; y += 0.25) map.mark_guessed({5.0, y});
  PathQuery query;
  query.start_m = {0.0, 0.0};
  query.goal_m = {10.0, 0.0};
  EXPECT_TRUE(plan_path(map, query).empty());
  map.clear_guesses();
  EXPECT_FALSE(plan_path(map, query).empty()) << "through the gap again";
}

TEST(AgentWayTest, HeldUpByARobotItMarksNothing) {
  ControllerParams params;
  FleetController dut{params};
  Observation o = clear_observation();
  o.goal_x_m = 30.0;
  hit(o, kFront, 3.0, HitKind::kRobot);  // a robot in the way: it will move
  const int ticks = static_cast<int>(std::ceil(2.5 * params.plan_stuck_s / params.control_dt_s));
  for (int i = 0; i < ticks; ++i) dut.step(o);
  EXPECT_EQ(dut.map()->occupied_cells(), 0);
}

class AgentWayNavigationTest : public ::testing::Test {
 protected:
  size_t add(Eigen::Vector2d start, double yaw, Eigen::Vector2d goal) {
    return sim_.add_robot(start, yaw, goal, make_controller("fleet", params_));
  }
  ControllerParams params_;
  testing::WorldHarness sim_;
};

TEST_F(AgentWayNavigationTest, LeavesADeepUTrapOnItsWayWithoutWallFollowing) {
  sim_.add_box(testing::SimBox{{0.0, 12.0}, {6.0, 0.5}, 0.0});
  sim_.add_box(testing::SimBox{{-6.0, 7.0}, {0.5, 5.0}, 0.0});
  sim_.add_box(testing::SimBox{{6.0, 7.0}, {0.5, 5.0}, 0.0});
  add({0.0, -6.0}, kPi / 2, {0.0, 20.0});
  bool followed = false;
  while (sim_.time_s() < 120.0 && !sim_.robots()[0].reached) {
    sim_.step();
    const auto* fleet = dynamic_cast<const FleetController*>(sim_.robots()[0].controller.get());
    followed = followed || fleet->mode() == FleetMode::kFollow;
  }
  EXPECT_TRUE(sim_.robots()[0].reached);
  EXPECT_FALSE(followed) << "the way leads round the cup";
  EXPECT_EQ(sim_.robots()[0].static_collisions, 0);
}

TEST_F(AgentWayNavigationTest, FindsTheDoorOfARoomOffTheStraightLine) {
  // A wall across x = 0 with a 4 m door at y in [8, 12]; start and goal at y = 0.
  sim_.add_box(testing::SimBox{{0.0, -6.0}, {0.25, 14.0}, 0.0});  // y from -20 to 8
  sim_.add_box(testing::SimBox{{0.0, 16.0}, {0.25, 4.0}, 0.0});   // y from 12 to 20
  add({-10.0, 0.0}, 0.0, {10.0, 0.0});
  EXPECT_TRUE(sim_.run(120.0));
  EXPECT_EQ(sim_.robots()[0].static_collisions, 0);
}

}  // namespace
}  // namespace fleet::agent
