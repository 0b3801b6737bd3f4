// The orca controller and the neighbour sensor through the real processes:
// fleet-sim sends the neighbours in robot_sensors_t, fleet-agent runs ORCA.
#include <algorithm>
#include <cmath>
#include <vector>

#include <fleet/body_t.hpp>
#include <fleet/robot_sensors_t.hpp>
#include <gtest/gtest.h>

#include "tests/integration/fleet_run.h"
#include "tools/log/log_reader.h"

namespace fleet::testing {
namespace {

struct Case {
  const char* scenario;  // tests/integration/scenarios/NAME.yaml
  int seed;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.scenario << " seed " << c.seed; }

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  return std::string(info.param.scenario) + "_seed" + std::to_string(info.param.seed);
}

RunSpec orca_spec(const std::string& scenario, int seed) {
  RunSpec spec{test_scenario(scenario), -1, {"--seed", std::to_string(seed)}};
  spec.agent_args = {"--controller", "orca"};
  return spec;
}

class OrcaFleet : public ::testing::TestWithParam<Case> {};

TEST_P(OrcaFleet, AllReachWithoutRobotCollisions) {
  const Case& c = GetParam();
  FleetRun run("orca_" + case_name({c, 0}), orca_spec(c.scenario, c.seed));
  run.start();
  EXPECT_EQ(run.finish(), 0);
  EXPECT_TRUE(run.leftovers().empty());
  const auto summary = run.summary();
  EXPECT_EQ(summary["outcome"], "all_reached") << summary.dump(2);
  for (const auto& robot : summary["robots"]) {
    EXPECT_EQ(robot["collisions"]["robot"], 0) << robot.dump();
    EXPECT_EQ(robot["collisions"]["static"], 0) << robot.dump();
  }
}

// circle_8 draws nothing from its seed: the exact sensor gives the same run
// for every seed; the noisy one makes the seeds differ.
std::vector<Case> orca_cases() {
  std::vector<Case> cases{{"swap_2_neighbours", 1}};
  for (int seed = 1; seed <= 5; ++seed) {
    cases.push_back({"circle_8_neighbours", seed});
    cases.push_back({"circle_8_noisy_neighbours", seed});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(NeighbourSensor, OrcaFleet, ::testing::ValuesIn(orca_cases()), case_name);

TEST(OrcaSingle, GetsRoundAWallWithTheRaysAlone) {
  // No neighbour sensor: the rays' caps stall it at the wall, the slide takes it round.
  RunSpec spec{test_scenario("wall_ahead"), 1, {"--max-time", "60"}};
  spec.agent_args = {"--controller", "orca"};
  FleetRun run("orca_wall_ahead", spec);
  run.start();
  EXPECT_EQ(run.finish(), 0);
  const auto summary = run.summary();
  EXPECT_EQ(summary["outcome"], "all_reached") << summary.dump(2);
  EXPECT_EQ(summary["robots"][0]["collisions"]["static"], 0) << summary.dump(2);
}

TEST(NeighbourSensor, TheSensorMessageCarriesTheRobotsInRange) {
  FleetRun run("neighbour_messages", orca_spec("swap_2_neighbours", 1));
  run.start();
  ASSERT_EQ(run.finish(), 0);
  const auto sensors = log::read_channel<fleet::robot_sensors_t>(run.log_path(), "FLEET_SENSORS_0");
  ASSERT_GT(sensors.size(), 100u);
  // 30 m apart at the start: out of the 15 m range.
  EXPECT_EQ(sensors.front().num_neighbours, 0);
  int heard = 0;
  for (const auto& msg : sensors) {
    ASSERT_EQ(msg.num_neighbours, static_cast<int32_t>(msg.neighbours.size()));
    if (msg.num_neighbours == 0) continue;
    ++heard;
    ASSERT_EQ(msg.num_neighbours, 1);
    const fleet::neighbour_t& n = msg.neighbours[0];
    EXPECT_EQ(n.robot_id, 1);
    EXPECT_LE(std::hypot(n.rel_x_m, n.rel_y_m), 15.0 + 1e-3);
    EXPECT_NEAR(n.radius_m, std::sqrt(2.0), 1e-5);
  }
  EXPECT_GT(heard, 60);  // at 60 Hz: a second or more within range
}

TEST(NeighbourSensor, WithoutTheKeyNoNeighboursAreSent) {
  RunSpec spec{"swap_2", 2, {"--max-time", "15"}};
  FleetRun run("no_neighbour_messages", spec);
  run.start();
  ASSERT_EQ(run.finish(), 0);
  const auto sensors = log::read_channel<fleet::robot_sensors_t>(run.log_path(), "FLEET_SENSORS_1");
  ASSERT_GT(sensors.size(), 100u);
  for (const auto& msg : sensors) ASSERT_EQ(msg.num_neighbours, 0);
}

TEST(NeighbourSensor, WithTrackMovingTheMessageCarriesTheMovingObstacles) {
  RunSpec spec = orca_spec("lane_crossers", 1);
  spec.sim_args.insert(spec.sim_args.end(), {"--track-moving", "--max-time", "5"});
  FleetRun run("tracked_messages", spec);
  run.start();
  ASSERT_EQ(run.finish(), 0);
  const auto sensors = log::read_channel<fleet::robot_sensors_t>(run.log_path(), "FLEET_SENSORS_0");
  ASSERT_GT(sensors.size(), 100u);
  size_t most = 0;
  for (const auto& msg : sensors) {
    ASSERT_EQ(msg.num_neighbours, static_cast<int32_t>(msg.neighbours.size()));
    most = std::max(most, msg.neighbours.size());
    double last_m = 0.0;
    for (const fleet::neighbour_t& n : msg.neighbours) {
      EXPECT_EQ(static_cast<int>(n.kind), static_cast<int>(fleet::body_t::KIND_MOVING));
      EXPECT_NEAR(n.radius_m, std::hypot(0.6, 0.6), 1e-5);
      const double m = std::hypot(n.rel_x_m, n.rel_y_m);
      EXPECT_LE(m, 15.0 + 1e-3);
      EXPECT_GE(m, last_m) << "nearest first";
      last_m = m;
    }
  }
  EXPECT_GE(most, 2u) << "the second crosser comes within range as the robot drives on";
  // At the start only obstacle 0 is within the default 15 m: it starts at
  // (-4, -8) going to (-4, 8) at 1 m/s; the robot at (-14, 0) faces +x.
  const auto& first = sensors.front();
  ASSERT_EQ(first.num_neighbours, 1);
  EXPECT_EQ(first.neighbours[0].robot_id, 0);
  EXPECT_NEAR(first.neighbours[0].rel_x_m, 10.0, 0.1);
  // A second later it walks at its 1 m/s (world +y is the robot's left).
  const auto& later = sensors.at(60);
  ASSERT_GE(later.num_neighbours, 1);
  EXPECT_EQ(later.neighbours[0].robot_id, 0);
  EXPECT_NEAR(later.neighbours[0].vy_mps, 1.0, 0.05);
}

TEST(NeighbourSensor, OrcaWithTheTrackerCrossesTheLanesUntouched) {
  // The scene is a real test: on its rays alone orca touches the crossers (2 contacts).
  RunSpec spec = orca_spec("lane_crossers", 1);
  spec.sim_args.push_back("--track-moving");
  FleetRun run("orca_tracked_crossers", spec);
  run.start();
  EXPECT_EQ(run.finish(), 0);
  const auto summary = run.summary();
  EXPECT_EQ(summary["outcome"], "all_reached") << summary.dump(2);
  EXPECT_EQ(summary["robots"][0]["collisions"]["moving"], 0) << summary.dump(2);
  EXPECT_EQ(summary["robots"][0]["collisions"]["static"], 0) << summary.dump(2);
}

TEST(NeighbourSensor, FleetUsesTheBeaconsInTheOpen) {
  // circle_8 with the sensor: the fleet controller's ORCA for robots in the open
  // (neighbour_orca) gets all eight through the centre without a robot contact,
  // each in 36 simulated seconds or less (63.5 s with the rays' keep-right alone).
  RunSpec spec{test_scenario("circle_8_neighbours"), -1, {"--seed", "1"}};
  FleetRun run("fleet_beacons_circle_8", spec);
  run.start();
  EXPECT_EQ(run.finish(), 0);
  const auto summary = run.summary();
  EXPECT_EQ(summary["outcome"], "all_reached") << summary.dump(2);
  for (const auto& robot : summary["robots"]) {
    EXPECT_EQ(robot["collisions"]["robot"], 0) << summary.dump(2);
    EXPECT_LE(robot["time_to_goal_s"].get<double>(), 36.0) << summary.dump(2);
  }
}

TEST(NeighbourSensor, NoisyNeighboursKeepLockstepRunsIdentical) {
  RunSpec spec = orca_spec("circle_8_noisy_neighbours", 3);
  spec.sim_args.insert(spec.sim_args.end(), {"--max-time", "15"});
  FleetRun first("orca_determinism_a", spec);
  first.start();
  ASSERT_EQ(first.finish(), 0);
  FleetRun second("orca_determinism_b", spec);
  second.start();
  ASSERT_EQ(second.finish(), 0);
  const auto a = world_frames_without_run_id(first.log_path());
  const auto b = world_frames_without_run_id(second.log_path());
  ASSERT_GT(a.size(), 100u);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "FLEET_WORLD differs at tick " << i;
}

}  // namespace
}  // namespace fleet::testing
