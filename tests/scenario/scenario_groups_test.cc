// The `group` key of a pedestrian: members side by side sharing the first
// member's path, and every bad value a one-line file:line: field: error.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "sim/scenario/moving_overrides.h"
#include "sim/scenario/pedestrian_groups.h"
#include "sim/scenario/scenario_parser.h"

namespace fleet::sim {
namespace {

using ::testing::HasSubstr;

void expect_error(const std::string& yaml, int line, const std::string& field, const std::string& text) {
  try {
    parse_scenario(yaml, "bad.yaml");
    ADD_FAILURE() << "no error; expected line " << line << " field " << field;
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_THAT(e.message(), HasSubstr(text));
    const std::string prefix = "bad.yaml:" + std::to_string(line) + ": " + field + ": ";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

std::string with_moving(const std::string& moving) {
  return "arena: {size_m: 40}\n"
         "robots:\n"
         "  - {start_m: [-15, -15], goal_m: [15, -15]}\n"
         "moving:\n" +
         moving;
}

TEST(PedestrianGroups, ThreeWalkAbreastOfTheFirstOnTheSamePath) {
  const Scenario s = parse_scenario(
      with_moving("  - {pattern: crowd, count: 2, region: {min_m: [-10, 5], max_m: [10, 10]}}\n"
                  "  - {pattern: back_and_forth, waypoints_m: [[-10, 0], [10, 0]], motion: social_force,\n"
                  "     half_extents_m: [0.25, 0.25, 0.9], group: {size: 3, spacing_m: 0.8}}\n"),
      "groups.yaml");
  ASSERT_EQ(s.moving.size(), 5u);
  EXPECT_EQ(s.moving[0].group_leader, -1);
  for (size_t k = 2; k < 5; ++k) {
    EXPECT_EQ(s.moving[k].group_leader, 2);
    EXPECT_EQ(s.moving[k].group_size, 3);
    EXPECT_TRUE(s.moving[k].social_force);
  }
  // 0, +0.8 (left of +x: +y), -0.8; every waypoint shifted.
  EXPECT_EQ(s.moving[2].waypoints_m[0], Eigen::Vector2d(-10.0, 0.0));
  EXPECT_NEAR(s.moving[3].waypoints_m[0].y(), 0.8, 1e-12);
  EXPECT_NEAR(s.moving[3].waypoints_m[1].y(), 0.8, 1e-12);
  EXPECT_NEAR(s.moving[4].waypoints_m[0].y(), -0.8, 1e-12);
  EXPECT_NEAR(s.moving[4].waypoints_m[1].x(), 10.0, 1e-12);
  EXPECT_NE(s.moving[2].seed, s.moving[3].seed);
}

TEST(PedestrianGroups, ARandomWalkGroupStartsAroundItsStart) {
  const Scenario s = parse_scenario(
      with_moving("  - {pattern: random_walk, region: {min_m: [-10, -10], max_m: [10, 10]}, start_m: [0, 0],\n"
                  "     motion: social_force, half_extents_m: 0.25, group: {size: 2}}\n"),
      "groups.yaml");
  ASSERT_EQ(s.moving.size(), 2u);
  EXPECT_EQ(s.moving[1].waypoints_m.front(), Eigen::Vector2d(0.0, 0.8));  // default spacing 0.8 m
  EXPECT_EQ(s.moving[1].region_min_m, s.moving[0].region_min_m);
}

TEST(PedestrianGroups, OffsetsAlternateSides) {
  MovingObstacleSpec entry;
  entry.waypoints_m = {{0.0, 0.0}, {0.0, 5.0}};  // walking +y: left is -x
  const std::vector<Eigen::Vector2d> d = group_offsets_m(entry, {5, 1.0});
  ASSERT_EQ(d.size(), 5u);
  EXPECT_NEAR(d[0].norm(), 0.0, 1e-12);
  EXPECT_NEAR(d[1].x(), -1.0, 1e-12);
  EXPECT_NEAR(d[2].x(), 1.0, 1e-12);
  EXPECT_NEAR(d[3].x(), -2.0, 1e-12);
  EXPECT_NEAR(d[4].x(), 2.0, 1e-12);
}

TEST(PedestrianGroups, AsPathObstaclesTheMembersWalkParallelPaths) {
  Scenario s = parse_scenario(
      with_moving("  - {pattern: loop, waypoints_m: [[-10, 0], [10, 0], [10, 8]], motion: social_force,\n"
                  "     half_extents_m: 0.25, group: {size: 2, spacing_m: 1}}\n"),
      "groups.yaml");
  set_moving_kind(s, MovingKind::kStaticAware);
  ASSERT_EQ(s.moving.size(), 2u);
  EXPECT_FALSE(s.moving[1].social_force);
  EXPECT_EQ(s.moving[1].waypoints_m[2], Eigen::Vector2d(10.0, 9.0));
}

TEST(PedestrianGroups, BadGroupsAreOneLineErrors) {
  expect_error(with_moving("  - {pattern: back_and_forth, waypoints_m: [[-10, 0], [10, 0]],\n"
                           "     group: {size: 3}}\n"),
               6, "moving[0].group", "only pedestrians walk in groups");
  expect_error(with_moving("  - {pattern: back_and_forth, waypoints_m: [[-10, 0], [10, 0]], motion: social_force,\n"
                           "     group: {size: 1}}\n"),
               6, "moving[0].group.size", "must be >= 2");
  expect_error(with_moving("  - {pattern: back_and_forth, waypoints_m: [[-10, 0], [10, 0]], motion: social_force,\n"
                           "     group: {size: 21}}\n"),
               6, "moving[0].group.size", "exceeds the cap of 20");
  expect_error(with_moving("  - {pattern: back_and_forth, waypoints_m: [[-10, 0], [10, 0]], motion: social_force,\n"
                           "     group: {spacing_m: 1}}\n"),
               6, "moving[0].group", "size");
  expect_error(with_moving("  - {pattern: back_and_forth, waypoints_m: [[-10, 0], [10, 0]], motion: social_force,\n"
                           "     half_extents_m: 0.25, group: {size: 2,\n"
                           "     spacing_m: 0.4}}\n"),
               7, "moving[0].group.spacing_m", "must exceed a member's diameter (0.5 m)");
  expect_error(with_moving("  - {pattern: back_and_forth, waypoints_m: [[-10, 0], [10, 0]], motion: social_force,\n"
                           "     group: {size: 2, spacing_m: 1, shape: line}}\n"),
               6, "moving[0].group.shape", "");
  // A member's shifted path leaves the arena (half 20 m).
  expect_error("arena: {size_m: 40, walls: false}\n"
               "robots: [{start_m: [-15, -15], goal_m: [15, -15]}]\n"
               "moving:\n"
               "  - {pattern: back_and_forth, waypoints_m: [[-10, 19.5], [10, 19.5]],\n"
               "     motion: social_force, half_extents_m: 0.25, group: {size: 2, spacing_m: 1}}\n",
               5, "moving[0].group", "point (-10, 20.5) lies outside the arena");
  // A random-walk member's start leaves the region.
  expect_error(with_moving("  - {pattern: random_walk, region: {min_m: [-5, -5], max_m: [5, 5]}, start_m: [0, 5],\n"
                           "     motion: social_force, half_extents_m: 0.25, group: {size: 2}}\n"),
               6, "moving[0].group", "member 1's start (0, 5.8) lies outside the region");
  // A member starts inside a static box.
  expect_error("arena: {size_m: 40}\n"
               "boxes: [{center_m: [-10, 1], half_extents_m: 0.3}]\n"
               "robots: [{start_m: [-15, -15], goal_m: [15, -15]}]\n"
               "moving:\n"
               "  - {pattern: back_and_forth, waypoints_m: [[-10, 0], [10, 0]], motion: social_force,\n"
               "     half_extents_m: 0.25, group: {size: 2, spacing_m: 1}}\n",
               6, "moving[0].group", "overlaps the static box");
}

TEST(PedestrianOptions, RobotSidestepDefaultsToFiveAndIsChecked) {
  EXPECT_DOUBLE_EQ(parse_scenario(with_moving("  []\n"), "p.yaml").pedestrians.robot_sidestep, 5.0);
  const Scenario plain = parse_scenario(with_moving("  []\npedestrians: {robot_sidestep: 0}\n"), "p.yaml");
  EXPECT_DOUBLE_EQ(plain.pedestrians.robot_sidestep, 0.0);
  expect_error(with_moving("  []\npedestrians: {robot_sidestep: -1}\n"), 6, "pedestrians.robot_sidestep", ">= 0");
  expect_error(with_moving("  []\npedestrians: {robot_sidestep: 101}\n"), 6, "pedestrians.robot_sidestep",
               "at most 100");
}

}  // namespace
}  // namespace fleet::sim
