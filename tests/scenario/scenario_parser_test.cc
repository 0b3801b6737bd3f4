#include "sim/scenario/scenario_parser.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace fleet::sim {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = 3.14159265358979323846;

// Parses `yaml`, expecting a ScenarioError at `line` on `field` whose message
// contains `text`; what() must be the one-line "bad.yaml:<line>: <field>: ...".
void expect_error(const std::string& yaml, int line, const std::string& field,
                  const std::string& text) {
  try {
    parse_scenario(yaml, "bad.yaml");
    ADD_FAILURE() << "no error; expected line " << line << " field " << field;
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.source(), "bad.yaml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_THAT(e.message(), HasSubstr(text));
    const std::string prefix =
        "bad.yaml:" + std::to_string(line) + ": " + (field.empty() ? "" : field + ": ");
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

const char* kMinimal =
    "robots:\n"
    "  - {start_m: [0, 0], goal_m: [10, 0]}\n";

TEST(ScenarioParser, MinimalFileGetsTheDocumentedDefaults) {
  const Scenario s = parse_scenario(kMinimal, "dir/minimal.yaml");
  EXPECT_EQ(s.name, "minimal");  // from the file name
  EXPECT_EQ(s.seed, 1u);
  EXPECT_DOUBLE_EQ(s.arena.size_x_m, 60.0);
  EXPECT_TRUE(s.arena.walls);
  EXPECT_EQ(s.robot_body.half_extents_m, Eigen::Vector3d::Ones());
  EXPECT_DOUBLE_EQ(s.robot_body.mass_kg, 10.0);
  EXPECT_DOUBLE_EQ(s.goal_radius_m, 2.0);
  EXPECT_DOUBLE_EQ(s.stepping.dt_s, 1.0 / 60.0);
  EXPECT_DOUBLE_EQ(s.stepping.control_rate_hz, 60.0);
  EXPECT_DOUBLE_EQ(s.sensors.height_m, 0.5);
  ASSERT_EQ(s.sensors.rays.size(), 7u);
  EXPECT_EQ(s.sensors.rays[0].name, "front");
  EXPECT_DOUBLE_EQ(s.sensors.rays[0].max_range_m, 8.0);
  EXPECT_EQ(s.sensors.rays[1].name, "front_right_long");
  EXPECT_NEAR(s.sensors.rays[1].angle_rad, -kPi / 4, 1e-12);
  EXPECT_DOUBLE_EQ(s.sensors.rays[1].max_range_m, 12.0);
  EXPECT_DOUBLE_EQ(s.sensors.rays[2].max_range_m, 6.0);
  EXPECT_DOUBLE_EQ(s.sensors.rays[3].max_range_m, 12.0);
  EXPECT_DOUBLE_EQ(s.sensors.rays[4].max_range_m, 6.0);
  EXPECT_DOUBLE_EQ(s.sensors.rays[5].max_range_m, 8.0);
  EXPECT_EQ(s.sensors.rays[6].name, "left");
  ASSERT_EQ(s.robots.size(), 1u);
  EXPECT_DOUBLE_EQ(s.robots[0].start_yaw_rad, 0.0);  // faces the goal
  EXPECT_TRUE(s.boxes.empty());
  EXPECT_TRUE(s.moving.empty());
}

const char* kFull = R"(name: full_example
description: Every key once
seed: 42
arena:
  size_m: [80, 40]
  walls: true
  wall_height_m: 3
  wall_thickness_m: 0.5
boxes:
  - {center_m: [10, 5], half_extents_m: [1, 2, 0.5], yaw_deg: 90}
  - {center_m: [-10, 5, 3], half_extents_m: 1, yaw_rad: 0.25}
generators:
  - type: random_boxes
    count: 20
    region: {min_m: [-30, -15], max_m: [30, 15]}
    half_extent_m: [0.5, 1]
    cubes: false
    random_yaw: true
    keep_out_m: 3
    seed: 9
  - {type: wall_of_cubes, from_m: [-30, -18], to_m: [30, -18], count: 7, half_extent_m: 1}
moving:
  - {pattern: back_and_forth, waypoints_m: [[-20, 10], [20, 10]], speed_mps: 1.5, pass_through: true}
  - {pattern: loop, waypoints_m: [[0, 0], [5, 0], [5, 5]], half_extents_m: [0.5, 0.5, 1], pass_through: true}
  - {pattern: random_walk, region: {min_m: [-5, -5], max_m: [5, 5]}, start_m: [1, 1], seed: 3,
     pass_through: true}
  - {pattern: crowd, count: 5, region: {min_m: [20, -15], max_m: [35, 15]}, keep_out_m: 2}
robots:
  - start_m: [-35, 0]
    yaw_deg: 180
    goal_m: [35, 0]
    controller: thesis
    params: {v_max_mps: 4, k_n: 20}
  - {start_m: [-35, 8], goal_m: [35, -8]}
sensors:
  height_m: 0.4
  noise_sigma_m: 0.02
  dropout_prob: 0.1
  rays:
    - {name: front, angle_deg: 0, max_range_m: 9}
    - {name: left, angle_rad: 1.5, max_range_m: 4}
  max_ranges_m: {left: 5}
robot:
  half_extents_m: [0.5, 0.4, 0.3]
  mass_kg: 12
stepping:
  dt_s: 0.01
  control_rate_hz: 50
  max_time_s: 30
goal_radius_m: 1.5
)";

TEST(ScenarioParser, EveryKeyIsRead) {
  const Scenario s = parse_scenario(kFull, "full.yaml");
  EXPECT_EQ(s.name, "full_example");
  EXPECT_EQ(s.description, "Every key once");
  EXPECT_EQ(s.seed, 42u);
  EXPECT_DOUBLE_EQ(s.arena.size_x_m, 80.0);
  EXPECT_DOUBLE_EQ(s.arena.size_y_m, 40.0);
  EXPECT_DOUBLE_EQ(s.arena.wall_height_m, 3.0);
  EXPECT_DOUBLE_EQ(s.arena.wall_thickness_m, 0.5);
  ASSERT_EQ(s.boxes.size(), 2u + 20u + 7u);
  EXPECT_EQ(s.boxes[0].center_m, Eigen::Vector3d(10, 5, 0.5));  // rests on the floor
  EXPECT_EQ(s.boxes[0].half_extents_m, Eigen::Vector3d(1, 2, 0.5));
  EXPECT_NEAR(s.boxes[0].yaw_rad, kPi / 2, 1e-12);
  EXPECT_EQ(s.boxes[1].center_m, Eigen::Vector3d(-10, 5, 3));
  EXPECT_DOUBLE_EQ(s.boxes[1].yaw_rad, 0.25);
  EXPECT_NEAR(s.boxes.back().center_m.x(), 30.0, 1e-9);
  ASSERT_EQ(s.moving.size(), 3u + 5u);
  EXPECT_EQ(s.moving[0].pattern, MovingPattern::kBackAndForth);
  EXPECT_DOUBLE_EQ(s.moving[0].speed_mps, 1.5);
  EXPECT_TRUE(s.moving[0].pass_through);
  EXPECT_FALSE(s.moving[3].pass_through);  // the crowd keeps out of the random boxes
  EXPECT_EQ(s.moving[1].pattern, MovingPattern::kLoop);
  EXPECT_EQ(s.moving[1].waypoints_m.size(), 3u);
  EXPECT_EQ(s.moving[1].half_extents_m, Eigen::Vector3d(0.5, 0.5, 1));
  EXPECT_EQ(s.moving[2].pattern, MovingPattern::kRandomWalk);
  EXPECT_EQ(s.moving[2].waypoints_m.front(), Eigen::Vector2d(1, 1));
  EXPECT_EQ(s.moving[2].region_max_m, Eigen::Vector2d(5, 5));
  for (const MovingObstacleSpec& m : s.moving) EXPECT_NE(m.seed, 0u);
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_NEAR(s.robots[0].start_yaw_rad, kPi, 1e-12);
  EXPECT_EQ(s.robots[0].controller, "thesis");
  EXPECT_DOUBLE_EQ(s.robots[0].controller_params.at("v_max_mps"), 4.0);
  EXPECT_DOUBLE_EQ(s.robots[0].controller_params.at("k_n"), 20.0);
  EXPECT_NEAR(s.robots[1].start_yaw_rad, std::atan2(-16.0, 70.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.sensors.height_m, 0.4);
  EXPECT_DOUBLE_EQ(s.sensors.noise_sigma_m, 0.02);
  EXPECT_DOUBLE_EQ(s.sensors.dropout_prob, 0.1);
  ASSERT_EQ(s.sensors.rays.size(), 2u);
  EXPECT_DOUBLE_EQ(s.sensors.rays[0].max_range_m, 9.0);
  EXPECT_DOUBLE_EQ(s.sensors.rays[1].angle_rad, 1.5);
  EXPECT_DOUBLE_EQ(s.sensors.rays[1].max_range_m, 5.0);  // max_ranges_m override
  EXPECT_EQ(s.robot_body.half_extents_m, Eigen::Vector3d(0.5, 0.4, 0.3));
  EXPECT_DOUBLE_EQ(s.robot_body.mass_kg, 12.0);
  EXPECT_DOUBLE_EQ(s.stepping.dt_s, 0.01);
  EXPECT_DOUBLE_EQ(s.stepping.control_rate_hz, 50.0);
  EXPECT_DOUBLE_EQ(s.stepping.max_time_s, 30.0);
  EXPECT_DOUBLE_EQ(s.goal_radius_m, 1.5);
}

TEST(ScenarioParser, SameSeedSameScenarioOverrideChangesOnlyTheRandomParts) {
  const Scenario a = parse_scenario(kFull, "full.yaml");
  const Scenario b = parse_scenario(kFull, "full.yaml");
  const Scenario c = parse_scenario(kFull, "full.yaml", 7);
  const Scenario d = parse_scenario(kFull, "full.yaml", 42);
  ASSERT_EQ(a.boxes.size(), c.boxes.size());
  EXPECT_EQ(c.seed, 7u);
  EXPECT_EQ(a.boxes[5].center_m, b.boxes[5].center_m);
  EXPECT_EQ(a.boxes[5].center_m,
            d.boxes[5].center_m);  // overriding with the file's seed: no change
  EXPECT_NE(a.boxes[5].center_m, c.boxes[5].center_m);
  EXPECT_EQ(a.boxes[0].center_m, c.boxes[0].center_m);          // explicit box
  EXPECT_EQ(a.boxes.back().center_m, c.boxes.back().center_m);  // wall of cubes
  EXPECT_EQ(a.moving[2].seed, b.moving[2].seed);
  EXPECT_NE(a.moving[2].seed, c.moving[2].seed);                // random walk re-seeded
  EXPECT_NE(a.moving[4].waypoints_m, c.moving[4].waypoints_m);  // crowd re-drawn
}

TEST(ScenarioParser, StartJitterMovesEachStartBySeedWithinItsBound) {
  const std::string yaml =
      "arena: {size_m: 60}\n"
      "start_jitter_m: 1.5\n"
      "robots:\n"
      "  - {start_m: [-10, 0], goal_m: [10, 0]}\n"
      "  - {start_m: [-10, 10], goal_m: [10, 10], yaw_deg: 90}\n";
  const Scenario a = parse_scenario(yaml, "j.yaml");
  const Scenario b = parse_scenario(yaml, "j.yaml");
  const Scenario c = parse_scenario(yaml, "j.yaml", 2);
  EXPECT_DOUBLE_EQ(a.start_jitter_m, 1.5);
  EXPECT_EQ(a.robots[0].start_m, b.robots[0].start_m);  // the same seed, the same starts
  EXPECT_NE(a.robots[0].start_m, c.robots[0].start_m);  // another seed, other starts
  EXPECT_NE(a.robots[0].start_m - Eigen::Vector2d(-10, 0), a.robots[1].start_m - Eigen::Vector2d(-10, 10));
  for (const Scenario* s : {&a, &c}) {
    EXPECT_LE((s->robots[0].start_m - Eigen::Vector2d(-10, 0)).cwiseAbs().maxCoeff(), 1.5);
    EXPECT_LE((s->robots[1].start_m - Eigen::Vector2d(-10, 10)).cwiseAbs().maxCoeff(), 1.5);
    EXPECT_EQ(s->robots[0].goal_m, Eigen::Vector2d(10, 0));  // goals stay
    // Facing the goal from where it starts now, unless a yaw is given.
    const Eigen::Vector2d to_goal = s->robots[0].goal_m - s->robots[0].start_m;
    EXPECT_NEAR(s->robots[0].start_yaw_rad, std::atan2(to_goal.y(), to_goal.x()), 1e-12);
    EXPECT_NEAR(s->robots[1].start_yaw_rad, kPi / 2, 1e-12);
  }
  const Scenario still = parse_scenario(kMinimal, "m.yaml", 5);
  EXPECT_EQ(still.robots[0].start_m, Eigen::Vector2d(0, 0));  // no jitter: starts as written
  expect_error("start_jitter_m: -1\nrobots: [{start_m: [0, 0], goal_m: [5, 0]}]\n", 1, "start_jitter_m",
               "must be >= 0");
  expect_error("start_jitter_m: 500\nrobots: [{start_m: [0, 0], goal_m: [5, 0]}]\n", 1, "start_jitter_m",
               "capped at 100 m");
}

TEST(ScenarioParser, CrowdKeepsOutOfRobotStartsAndGoals) {
  const Scenario s = parse_scenario(
      "robots:\n"
      "  - {start_m: [-5, 0], goal_m: [5, 0]}\n"
      "moving:\n"
      "  - {pattern: crowd, count: 30, region: {min_m: [-20, -20], max_m: [20, 20]}, keep_out_m: "
      "4}\n",
      "crowd.yaml");
  ASSERT_EQ(s.moving.size(), 30u);
  for (const MovingObstacleSpec& m : s.moving) {
    EXPECT_GE((m.waypoints_m[0] - Eigen::Vector2d(-5, 0)).norm(), 4.0);
    EXPECT_GE((m.waypoints_m[0] - Eigen::Vector2d(5, 0)).norm(), 4.0);
  }
}

TEST(ScenarioParser, GoalTouchingABoxFaceIsReachable) {
  // The thesis L shape: the goal lies on a cube's face.
  EXPECT_NO_THROW(
      parse_scenario("boxes: [{center_m: [0, 3, 0], half_extents_m: 3}]\n"
                     "robots: [{start_m: [0, -20], goal_m: [0, 0]}]\n",
                     "touch.yaml"));
}

TEST(ScenarioParser, UnknownKeyNamesTheAllowedOnes) {
  expect_error("robots: [{start_m: [0, 0], goal_m: [1, 0]}]\nrobtos: 3\n", 2, "robtos",
               "unknown key 'robtos' (allowed: name, description, seed, arena");
  expect_error("arena:\n  size_m: 30\n  wall: true\nrobots: [{start_m: [0, 0], goal_m: [5, 0]}]\n",
               3, "arena.wall", "allowed: size_m, walls, wall_height_m, wall_thickness_m");
  expect_error("robots:\n  - start_m: [0, 0]\n    goal_m: [5, 0]\n    speed: 3\n", 4,
               "robots[0].speed", "unknown key 'speed'");
}

TEST(ScenarioParser, DuplicateKey) {
  expect_error("seed: 1\nrobots: [{start_m: [0, 0], goal_m: [5, 0]}]\nseed: 2\n", 3, "seed",
               "duplicate key (first given at line 1)");
}

TEST(ScenarioParser, WrongTypes) {
  expect_error("seed: many\nrobots: [{start_m: [0, 0], goal_m: [5, 0]}]\n", 1, "seed",
               "expected a seed");
  expect_error("robots:\n  - start_m: [0, zero]\n    goal_m: [5, 0]\n", 2, "robots[0].start_m[1]",
               "expected a number, got 'zero'");
  expect_error("robots:\n  - start_m: 3\n    goal_m: [5, 0]\n", 2, "robots[0].start_m",
               "expected [x, y]");
  expect_error("robots: {start_m: [0, 0]}\n", 1, "robots", "expected a list");
  expect_error("goal_radius_m: '2'\nrobots: [{start_m: [0, 0], goal_m: [5, 0]}]\n", 1,
               "goal_radius_m", "quoted string");
  expect_error("arena: {walls: maybe}\nrobots: [{start_m: [0, 0], goal_m: [5, 0]}]\n", 1,
               "arena.walls", "expected true or false");
  expect_error("arena: [1, 2]\nrobots: [{start_m: [0, 0], goal_m: [5, 0]}]\n", 1, "arena",
               "expected a mapping");
}

TEST(ScenarioParser, NegativeOrZeroSizes) {
  expect_error(
      "boxes:\n  - {center_m: [5, 5], half_extents_m: [1, -2, 1]}\n"
      "robots: [{start_m: [0, 0], goal_m: [-5, 0]}]\n",
      2, "boxes[0].half_extents_m[1]", "must be > 0, got -2");
  expect_error("arena: {size_m: [0, 10]}\nrobots: [{start_m: [0, 0], goal_m: [1, 0]}]\n", 1,
               "arena.size_m", "must be > 0");
  expect_error("robot: {mass_kg: 0}\nrobots: [{start_m: [0, 0], goal_m: [5, 0]}]\n", 1,
               "robot.mass_kg", "must be > 0, got 0");
}

TEST(ScenarioParser, NanAndInfinity) {
  expect_error("robots:\n  - {start_m: [0, 0], goal_m: [.nan, 0]}\n", 2, "robots[0].goal_m[0]",
               "must be a finite number, got .nan");
  expect_error("stepping: {max_time_s: .inf}\nrobots: [{start_m: [0, 0], goal_m: [5, 0]}]\n", 1,
               "stepping.max_time_s", "finite");
  expect_error("goal_radius_m: nan\nrobots: [{start_m: [0, 0], goal_m: [5, 0]}]\n", 1,
               "goal_radius_m", "finite");
  expect_error("goal_radius_m: 1e999\nrobots: [{start_m: [0, 0], goal_m: [5, 0]}]\n", 1,
               "goal_radius_m", "finite");
}

TEST(ScenarioParser, GoalInsideAnObstacle) {
  expect_error(
      "boxes:\n  - {center_m: [3, 4], half_extents_m: 2}\n"
      "robots:\n  - start_m: [-10, 0]\n    goal_m: [3, 4]\n",
      5, "robots[0].goal_m", "goal (3, 4) lies inside static box 0 (centre (3, 4)");
  // Just outside but closer than the robot half-width minus the goal radius.
  expect_error(
      "goal_radius_m: 0.2\nboxes:\n  - {center_m: [3, 4], half_extents_m: 2}\n"
      "robots:\n  - start_m: [-10, 0]\n    goal_m: [5.5, 4]\n",
      6, "robots[0].goal_m", "cannot come within goal_radius_m 0.2 m");
  // A generated box: the message says which generator made it.
  expect_error(
      "generators:\n  - {type: wall_of_cubes, from_m: [0, -10], to_m: [0, 10], count: 11,"
      " half_extent_m: 1}\nrobots:\n  - start_m: [-10, 0]\n    goal_m: [0, 4]\n",
      5, "robots[0].goal_m", "from generators[0] at line 2");
}

TEST(ScenarioParser, GoalOutsideTheArena) {
  expect_error("arena: {size_m: 20}\nrobots:\n  - {start_m: [0, 0], goal_m: [15, 0]}\n", 3,
               "robots[0].goal_m", "goal (15, 0) lies outside the arena");
}

TEST(ScenarioParser, OverlappedRobots) {
  expect_error(
      "robots:\n  - {start_m: [0, 0], goal_m: [10, 0]}\n  - {start_m: [1, 1], goal_m: [10, 10]}\n",
      3, "robots[1].start_m", "robot 1 at (1, 1) overlaps robot 0 at (0, 0)");
}

TEST(ScenarioParser, RobotOverlappingABoxOrOutsideTheArena) {
  expect_error(
      "boxes: [{center_m: [1.5, 0], half_extents_m: 1}]\n"
      "robots:\n  - {start_m: [0, 0], goal_m: [-10, 0]}\n",
      3, "robots[0].start_m", "overlaps static box 0");
  expect_error("arena: {size_m: 20}\nrobots:\n  - {start_m: [9.5, 0], goal_m: [0, 0]}\n", 3,
               "robots[0].start_m", "is outside the arena");
  // A box high above the robot is no obstacle to its start.
  EXPECT_NO_THROW(
      parse_scenario("boxes: [{center_m: [0, 0, 10], half_extents_m: 1}]\n"
                     "robots: [{start_m: [0, 0], goal_m: [10, 0]}]\n",
                     "high.yaml"));
}

TEST(ScenarioParser, RobotOnAMovingObstacleStart) {
  expect_error(
      "moving:\n  - {pattern: back_and_forth, waypoints_m: [[0, 0], [10, 0]]}\n"
      "robots:\n  - {start_m: [0.5, 0], goal_m: [-10, 0]}\n",
      4, "robots[0].start_m",
      "overlaps moving obstacle 0 at its start (0, 0) (from moving[0], line 2)");
}

TEST(ScenarioParser, EmptyFile) {
  expect_error("", 1, "", "the scenario is empty");
  expect_error("# only a comment\n\n", 1, "", "the scenario is empty");
  expect_error("- 1\n- 2\n", 1, "", "the top level must be a mapping");
}

TEST(ScenarioParser, MissingRobots) {
  expect_error("name: x\n", 1, "", "missing required key 'robots'");
  expect_error("name: x\nrobots: []\n", 2, "robots", "needs at least one robot");
}

TEST(ScenarioParser, HugeCounts) {
  expect_error(
      "generators:\n  - type: random_boxes\n    count: 200000\n"
      "    region: {min_m: [-1, -1], max_m: [1, 1]}\n    half_extent_m: 0.1\n"
      "robots: [{start_m: [20, 20], goal_m: [22, 22]}]\n",
      3, "generators[0].count", "200000 exceeds the cap of 100000 boxes");
  expect_error(
      "moving:\n  - {pattern: crowd, count: 99999999999999999999, region: {min_m: [0, 0], max_m: "
      "[9, 9]}}\n"
      "robots: [{start_m: [20, 20], goal_m: [22, 22]}]\n",
      2, "moving[0].count", "exceeds the cap of 10000 moving obstacles");
  // Several generators together over the cap.
  expect_error(
      "generators:\n"
      "  - {type: wall_of_cubes, from_m: [-20, -20], to_m: [-20, 20], count: 60000, half_extent_m: "
      "0.1}\n"
      "  - {type: wall_of_cubes, from_m: [20, -20], to_m: [20, 20], count: 60000, half_extent_m: "
      "0.1}\n"
      "robots: [{start_m: [0, 0], goal_m: [5, 5]}]\n",
      3, "generators[1].count", "would bring the static boxes to 120000, over the cap of 100000");
}

TEST(ScenarioParser, BadPatternAndGeneratorNames) {
  expect_error(
      "moving:\n  - {pattern: zigzag, waypoints_m: [[0, 0], [1, 0]]}\n"
      "robots: [{start_m: [20, 20], goal_m: [22, 22]}]\n",
      2, "moving[0].pattern",
      "unknown value 'zigzag' (allowed: back_and_forth, loop, random_walk, crowd)");
  expect_error(
      "generators:\n  - {type: pyramid}\nrobots: [{start_m: [20, 20], goal_m: [22, 22]}]\n", 2,
      "generators[0].type", "allowed: random_boxes, wall_of_cubes, quadrant_cubes");
  expect_error("generators:\n  - {count: 3}\nrobots: [{start_m: [20, 20], goal_m: [22, 22]}]\n", 2,
               "generators[0]", "missing required key 'type'");
}

TEST(ScenarioParser, KeysOfAnotherGeneratorTypeAreRejected) {
  expect_error(
      "generators:\n  - type: wall_of_cubes\n    from_m: [0, 0]\n    to_m: [5, 0]\n    count: 3\n"
      "    half_extent_m: 1\n    keep_out_m: 2\nrobots: [{start_m: [20, 20], goal_m: [22, 22]}]\n",
      7, "generators[0].keep_out_m",
      "allowed: type, from_m, to_m, count, half_extent_m, center_z_m");
}

TEST(ScenarioParser, GeneratorThatCannotPlaceItsBoxes) {
  expect_error(
      "generators:\n  - type: random_boxes\n    count: 10\n"
      "    region: {min_m: [-1, -1], max_m: [1, 1]}\n    half_extent_m: 0.5\n    keep_out_m: 50\n"
      "robots: [{start_m: [0, 0], goal_m: [3, 3]}]\n",
      2, "generators[0]", "placed only 0 of 10");
}

TEST(ScenarioParser, RandomBoxesByCover) {
  const Scenario s = parse_scenario(
      "generators:\n"
      "  - {type: random_boxes, cover: 0.1, region: {min_m: [-20, -20], max_m: [20, 20]},"
      " half_extent_m: 1, keep_out_m: 3}\n"
      "robots: [{start_m: [-17, -17], goal_m: [17, 17]}]\n",
      "cover.yaml");
  EXPECT_EQ(s.boxes.size(), 40u);
  expect_error(
      "generators:\n  - type: random_boxes\n    count: 3\n    cover: 0.1\n"
      "    region: {min_m: [-2, -2], max_m: [2, 2]}\n    half_extent_m: 1\n"
      "robots: [{start_m: [20, 20], goal_m: [22, 22]}]\n",
      4, "generators[0].cover", "give 'count' or 'cover', not both");
  expect_error(
      "generators:\n  - type: random_boxes\n    cover: 1.5\n"
      "    region: {min_m: [-2, -2], max_m: [2, 2]}\n    half_extent_m: 1\n"
      "robots: [{start_m: [20, 20], goal_m: [22, 22]}]\n",
      3, "generators[0].cover", "must be in (0, 1]");
  expect_error(
      "generators:\n  - type: random_boxes\n"
      "    region: {min_m: [-2, -2], max_m: [2, 2]}\n    half_extent_m: 1\n"
      "robots: [{start_m: [20, 20], goal_m: [22, 22]}]\n",
      2, "generators[0]", "missing required key 'count'");
}

TEST(ScenarioParser, RoomsGenerator) {
  const char* office =
      "arena: {size_m: [40, 30]}\n"
      "generators:\n"
      "  - {type: rooms, rooms: [2, 1]}\n"
      "robots: [{start_m: [-12, 0], goal_m: [12, 0]}]\n";
  const Scenario s = parse_scenario(office, "office.yaml");
  ASSERT_EQ(s.boxes.size(), 2u);  // the wall x = 0 across the free floor, split by its door
  for (const BoxSpec& b : s.boxes) {
    EXPECT_DOUBLE_EQ(b.center_m.x(), 0.0);
    EXPECT_DOUBLE_EQ(b.half_extents_m.x(), 0.25);
  }
  const Scenario other = parse_scenario(office, "office.yaml", 2);
  EXPECT_NE(other.boxes[0].center_m, s.boxes[0].center_m);  // --seed moves the door
  expect_error(
      "generators:\n  - {type: rooms, rooms: [2]}\nrobots: [{start_m: [-12, 0], goal_m: [12, 0]}]\n",
      2, "generators[0].rooms", "expected [rooms along x, rooms along y]");
  expect_error(
      "generators:\n  - {type: rooms, rooms: [2, 0]}\nrobots: [{start_m: [-12, 0], goal_m: [12, 0]}]\n",
      2, "generators[0].rooms[1]", "");
  expect_error(
      "generators:\n  - {type: rooms, rooms: [2, 20]}\nrobots: [{start_m: [-12, 0], goal_m: [12, 0]}]\n",
      2, "generators[0]", "too short for a door");
  expect_error(
      "generators:\n  - {type: rooms, rooms: [2, 1], door_clearance_m: 40}\n"
      "robots: [{start_m: [-12, 0], goal_m: [12, 0]}]\n",
      2, "generators[0]", "no door position clear of the robots' start-goal lines");
}

TEST(ScenarioParser, MovingObstacleMistakes) {
  expect_error(
      "moving:\n  - {pattern: loop, waypoints_m: [[0, 0]]}\nrobots: [{start_m: [20, 20], goal_m: "
      "[22, 22]}]\n",
      2, "moving[0].waypoints_m", "needs at least two points");
  expect_error(
      "moving:\n  - {pattern: back_and_forth, waypoints_m: [[0, 0], [0, 0]]}\n"
      "robots: [{start_m: [20, 20], goal_m: [22, 22]}]\n",
      2, "moving[0].waypoints_m[1]", "repeats the previous point");
  expect_error(
      "moving:\n  - {pattern: back_and_forth, waypoints_m: [[0, 0], [100, 0]]}\n"
      "robots: [{start_m: [20, 20], goal_m: [22, 22]}]\n",
      2, "moving[0].waypoints_m[1]", "lies outside the arena");
  expect_error(
      "moving:\n  - {pattern: random_walk, region: {min_m: [5, 0], max_m: [0, 5]}}\n"
      "robots: [{start_m: [20, 20], goal_m: [22, 22]}]\n",
      2, "moving[0].region", "needs min_m < max_m");
  expect_error(
      "moving:\n  - {pattern: random_walk, speed_mps: -1, region: {min_m: [0, 0], max_m: [5, 5]}}\n"
      "robots: [{start_m: [20, 20], goal_m: [22, 22]}]\n",
      2, "moving[0].speed_mps", "must be > 0");
}

TEST(ScenarioParser, SensorMistakes) {
  expect_error(
      "sensors:\n  rays:\n    - {name: front, angle_deg: 0, max_range_m: 5}\n"
      "    - {name: front, angle_deg: 10, max_range_m: 5}\n"
      "robots: [{start_m: [0, 0], goal_m: [5, 0]}]\n",
      4, "sensors.rays[1].name", "duplicate ray name 'front'");
  expect_error("sensors: {max_ranges_m: {frnt: 5}}\nrobots: [{start_m: [0, 0], goal_m: [5, 0]}]\n",
               1, "sensors.max_ranges_m.frnt", "allowed: front, front_right_long");
  expect_error("sensors: {dropout_prob: 1.5}\nrobots: [{start_m: [0, 0], goal_m: [5, 0]}]\n", 1,
               "sensors.dropout_prob", "must be in [0, 1]");
  expect_error(
      "sensors:\n  rays:\n    - {name: a, angle_deg: 0, angle_rad: 0, max_range_m: 5}\n"
      "robots: [{start_m: [0, 0], goal_m: [5, 0]}]\n",
      3, "sensors.rays[0].angle_rad", "give angle_deg or angle_rad, not both");
}

TEST(ScenarioParser, SteppingMistakes) {
  expect_error(
      "stepping: {dt_s: 0.1, control_rate_hz: 60}\nrobots: [{start_m: [0, 0], goal_m: [5, 0]}]\n",
      1, "stepping.control_rate_hz", "must not exceed the physics rate 1/dt_s = 10 Hz");
}

TEST(ScenarioParser, YamlSyntaxErrorHasALine) {
  expect_error("name: x\nrobots: [{start_m: [0, 0], goal_m: [5, 0]\n", 3, "", "YAML");
}

TEST(ScenarioParser, MoreThanOneDocument) {
  expect_error("robots: [{start_m: [0, 0], goal_m: [5, 0]}]\n---\nname: x\n", 3, "",
               "2 YAML documents");
}

TEST(ScenarioParser, ControllerParamsMustBeNumbers) {
  expect_error("robots:\n  - start_m: [0, 0]\n    goal_m: [5, 0]\n    params:\n      k: fast\n", 5,
               "robots[0].params.k", "expected a number");
}

TEST(ScenarioParser, HugeSequencesAreCappedBeforeTheyAreRead) {
  std::string yaml = "robots:\n";
  for (int i = 0; i < kMaxRobots + 1; ++i) yaml += "  - {start_m: [0, 0], goal_m: [5, 0]}\n";
  expect_error(yaml, 1, "robots", "10001 robots exceed the cap of 10000");
}

}  // namespace
}  // namespace fleet::sim

namespace fleet::sim {
namespace {

TEST(ScenarioParser, IntegersMustBeWhole) {
  expect_error(
      "generators:\n  - {type: wall_of_cubes, from_m: [0, 0], to_m: [5, 0], count: 2.5,"
      " half_extent_m: 1}\nrobots: [{start_m: [20, 20], goal_m: [22, 22]}]\n",
      2, "generators[0].count", "expected an integer, got '2.5'");
}

TEST(ScenarioParser, DegreesOrRadiansNotBoth) {
  expect_error("robots:\n  - {start_m: [0, 0], goal_m: [5, 0], yaw_deg: 90, yaw_rad: 1}\n", 2,
               "robots[0].yaw_rad", "give yaw_deg or yaw_rad, not both");
}

TEST(ScenarioParser, GeneratedBoxesNeverTouchARobotByDefault) {
  // A field of boxes round the robots (a few expected within reach of
  // their starts and goals) yet passable; the default keep-out (the robot's
  // radius) clears them.
  const Scenario s = parse_scenario(
      "arena: {size_m: 40}\n"
      "generators:\n"
      "  - {type: random_boxes, count: 80, region: {min_m: [-18, -18], max_m: [18, 18]},"
      " half_extent_m: [0.2, 0.6]}\n"
      "robots:\n"
      "  - {start_m: [-10, -10], goal_m: [10, 10]}\n"
      "  - {start_m: [10, -10], goal_m: [-10, 10]}\n",
      "dense.yaml");
  EXPECT_EQ(s.boxes.size(), 80u);
}

}  // namespace
}  // namespace fleet::sim
