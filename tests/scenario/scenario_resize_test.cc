#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "sim/scenario/footprint.h"
#include "sim/scenario/layout_check.h"
#include "sim/scenario/scenario_parser.h"

namespace fleet::sim {
namespace {

using ::testing::HasSubstr;

const char* kThree =
    "name: three\n"
    "arena: {size_m: 60}\n"
    "boxes: [{center_m: [0, 0], half_extents_m: 3}]\n"
    "robots:\n"
    "  - {start_m: [-20, 0], goal_m: [20, 0], controller: thesis}\n"
    "  - {start_m: [0, 20], goal_m: [0, -20]}\n"
    "  - {start_m: [20, 20], goal_m: [-20, -20]}\n";

TEST(ScenarioResize, FewerUsesTheFirstN) {
  Scenario s = parse_scenario(kThree, "three.yaml");
  resize_fleet(s, 2);
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[0].start_m, Eigen::Vector2d(-20, 0));
  EXPECT_EQ(s.robots[0].controller, "thesis");
  EXPECT_EQ(s.robots[1].start_m, Eigen::Vector2d(0, 20));
}

TEST(ScenarioResize, SameCountChangesNothing) {
  Scenario s = parse_scenario(kThree, "three.yaml");
  resize_fleet(s, 3);
  EXPECT_EQ(s.robots.size(), 3u);
}

TEST(ScenarioResize, MorePlacesValidNonOverlappingRobotsWithAntipodalGoals) {
  Scenario s = parse_scenario(kThree, "three.yaml");
  resize_fleet(s, 20);
  ASSERT_EQ(s.robots.size(), 20u);
  EXPECT_EQ(s.robots[2].start_m, Eigen::Vector2d(20, 20));  // the file's robots stay first
  EXPECT_FALSE(find_layout_issue(s).has_value());           // inside, off the box, not overlapping
  for (size_t i = 3; i < s.robots.size(); ++i) {
    const RobotSpec& r = s.robots[i];
    EXPECT_NEAR((r.goal_m + r.start_m).norm(), 0.0, 1e-9) << "robot " << i;
    const Eigen::Vector2d to_goal = r.goal_m - r.start_m;
    EXPECT_NEAR(r.start_yaw_rad, std::atan2(to_goal.y(), to_goal.x()), 1e-9);
    EXPECT_TRUE(r.controller.empty());
    for (size_t j = 0; j < i; ++j) {
      EXPECT_GE((r.goal_m - s.robots[j].goal_m).norm(), 2.0 * std::sqrt(2.0) - 1e-9)
          << i << " vs " << j;
    }
  }
}

TEST(ScenarioResize, IsDeterministic) {
  Scenario a = parse_scenario(kThree, "three.yaml");
  Scenario b = parse_scenario(kThree, "three.yaml");
  resize_fleet(a, 12);
  resize_fleet(b, 12);
  for (size_t i = 0; i < a.robots.size(); ++i) EXPECT_EQ(a.robots[i].start_m, b.robots[i].start_m);
}

TEST(ScenarioResize, AvoidsBoxesAndMovingObstacleStarts) {
  Scenario s = parse_scenario(
      "arena: {size_m: 60}\n"
      "generators:\n"
      "  - {type: random_boxes, count: 150, region: {min_m: [-28, -28], max_m: [28, 28]},"
      " half_extent_m: [0.5, 1.5], keep_out_m: 2}\n"
      "moving:\n"
      "  - {pattern: crowd, count: 20, region: {min_m: [-28, -28], max_m: [28, 28]}, keep_out_m: "
      "2}\n"
      "robots: [{start_m: [0, 0], goal_m: [10, 10]}]\n",
      "busy.yaml");
  resize_fleet(s, 10);
  ASSERT_EQ(s.robots.size(), 10u);
  EXPECT_FALSE(find_layout_issue(s).has_value());
}

TEST(ScenarioResize, TooManyForTheArenaIsAnErrorAndLeavesTheScenarioAsItWas) {
  Scenario s = parse_scenario("arena: {size_m: 12}\nrobots: [{start_m: [0, 0], goal_m: [3, 0]}]\n",
                              "tiny.yaml");
  try {
    resize_fleet(s, 50);
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.field(), "--agents");
    EXPECT_THAT(e.what(), HasSubstr("could place only"));
    EXPECT_THAT(e.what(), HasSubstr("of 49 extra robots"));
  }
  EXPECT_EQ(s.robots.size(), 1u);
}

TEST(ScenarioResize, CountOutOfRange) {
  Scenario s = parse_scenario(kThree, "three.yaml");
  EXPECT_THROW(resize_fleet(s, 0), ScenarioError);
  EXPECT_THROW(resize_fleet(s, -3), ScenarioError);
  EXPECT_THROW(resize_fleet(s, kMaxRobots + 1), ScenarioError);
  EXPECT_EQ(s.robots.size(), 3u);
}

}  // namespace
}  // namespace fleet::sim
