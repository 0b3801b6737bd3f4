// The optional neighbour sensor's keys: sensors.neighbours.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "sim/scenario/scenario_parser.h"

namespace fleet::sim {
namespace {

using ::testing::HasSubstr;

const std::string kRobots = "robots:\n  - {start_m: [0, 0], goal_m: [10, 0]}\n";

// Expects the one-line "bad.yaml:<line>: <field>: ..." error.
void expect_error(const std::string& yaml, int line, const std::string& field,
                  const std::string& text) {
  try {
    parse_scenario(yaml, "bad.yaml");
    ADD_FAILURE() << "no error; expected line " << line << " field " << field;
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_THAT(e.message(), HasSubstr(text));
    const std::string prefix = "bad.yaml:" + std::to_string(line) + ": " + field + ": ";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

TEST(ScenarioNeighbours, AbsentMeansNoNeighbourSensor) {
  const Scenario s = parse_scenario(kRobots, "a.yaml");
  EXPECT_FALSE(s.sensors.neighbours.enabled);
  const Scenario rays_only = parse_scenario(kRobots + "sensors:\n  noise_sigma_m: 0.1\n", "a.yaml");
  EXPECT_FALSE(rays_only.sensors.neighbours.enabled);
}

TEST(ScenarioNeighbours, AnEmptyMappingEnablesTheDefaults) {
  for (const char* value : {"{}", ""}) {
    const Scenario s =
        parse_scenario(kRobots + "sensors:\n  neighbours: " + value + "\n", "a.yaml");
    const NeighbourSensorSpec& n = s.sensors.neighbours;
    EXPECT_TRUE(n.enabled) << value;
    EXPECT_DOUBLE_EQ(n.radius_m, 15.0);
    EXPECT_DOUBLE_EQ(n.position_noise_sigma_m, 0.0);
    EXPECT_DOUBLE_EQ(n.velocity_noise_sigma_mps, 0.0);
    EXPECT_DOUBLE_EQ(n.dropout_prob, 0.0);
    EXPECT_FALSE(n.moving);  // robots only unless asked
  }
}

TEST(ScenarioNeighbours, ReadsEveryKey) {
  const Scenario s = parse_scenario(kRobots +
                                        "sensors:\n"
                                        "  neighbours:\n"
                                        "    radius_m: 8\n"
                                        "    position_noise_sigma_m: 0.1\n"
                                        "    velocity_noise_sigma_mps: 0.05\n"
                                        "    dropout_prob: 0.2\n"
                                        "    moving: true\n",
                                    "a.yaml");
  const NeighbourSensorSpec& n = s.sensors.neighbours;
  EXPECT_TRUE(n.enabled);
  EXPECT_DOUBLE_EQ(n.radius_m, 8.0);
  EXPECT_DOUBLE_EQ(n.position_noise_sigma_m, 0.1);
  EXPECT_DOUBLE_EQ(n.velocity_noise_sigma_mps, 0.05);
  EXPECT_DOUBLE_EQ(n.dropout_prob, 0.2);
  EXPECT_TRUE(n.moving);
  EXPECT_EQ(s.sensors.rays.size(), 7u);  // the rays keep their defaults
}

TEST(ScenarioNeighbours, BadValuesNameTheirLine) {
  const std::string head = kRobots + "sensors:\n  neighbours:\n";
  expect_error(head + "    radius_m: 0\n", 5, "sensors.neighbours.radius_m", "> 0");
  expect_error(head + "    radius_m: far\n", 5, "sensors.neighbours.radius_m", "number");
  expect_error(head + "    position_noise_sigma_m: -0.1\n", 5,
               "sensors.neighbours.position_noise_sigma_m", ">= 0");
  expect_error(head + "    velocity_noise_sigma_mps: -1\n", 5,
               "sensors.neighbours.velocity_noise_sigma_mps", ">= 0");
  expect_error(head + "    dropout_prob: 1.5\n", 5, "sensors.neighbours.dropout_prob", "[0, 1]");
  expect_error(head + "    moving: often\n", 5, "sensors.neighbours.moving", "true or false");
  expect_error(head + "    range_m: 5\n", 5, "sensors.neighbours.range_m",
               "unknown key 'range_m' (allowed: radius_m, position_noise_sigma_m");
  expect_error(kRobots + "sensors:\n  neighbours: 15\n", 4, "sensors.neighbours", "mapping");
}

}  // namespace
}  // namespace fleet::sim
