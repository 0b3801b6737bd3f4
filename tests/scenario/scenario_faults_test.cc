// Fault specs (sim/scenario/fault_spec.h) and the scenario's `faults:` key:
// every form parses, every bad spec is one line naming the spec and the fault.
#include <gtest/gtest.h>

#include <string>

#include "sim/scenario/fault_spec.h"
#include "sim/scenario/scenario_error.h"
#include "sim/scenario/scenario_parser.h"

namespace fleet::sim {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_fault_spec(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(FaultSpec, ParsesEveryForm) {
  FaultSpec drop = parse_fault_spec("drop:FLEET_COMMAND_3:5%");
  EXPECT_EQ(drop.kind, FaultKind::kDrop);
  EXPECT_EQ(drop.channel_glob, "FLEET_COMMAND_3");
  EXPECT_DOUBLE_EQ(drop.probability, 0.05);
  FaultSpec delay = parse_fault_spec("delay:FLEET_SENSORS_*:2:10%");
  EXPECT_EQ(delay.kind, FaultKind::kDelay);
  EXPECT_EQ(delay.delay_ticks, 2);
  EXPECT_DOUBLE_EQ(delay.probability, 0.10);
  EXPECT_EQ(parse_fault_spec("duplicate:FLEET_SENSORS_?:100%").kind, FaultKind::kDuplicate);
  EXPECT_DOUBLE_EQ(parse_fault_spec("reorder:FLEET_COMMAND_1*:0.5%").probability, 0.005);
  FaultSpec freeze = parse_fault_spec("freeze:2:40-44");
  EXPECT_EQ(freeze.kind, FaultKind::kFreeze);
  EXPECT_EQ(freeze.robot_id, 2);
  EXPECT_EQ(freeze.from_tick, 40);
  EXPECT_EQ(freeze.to_tick, 44);
  FaultSpec kill = parse_fault_spec("kill:1:30");
  EXPECT_EQ(kill.kind, FaultKind::kKill);
  EXPECT_EQ(kill.to_tick, -1);
  EXPECT_EQ(parse_fault_spec("kill:1:30:restart=60").to_tick, 60);
}

TEST(FaultSpec, BadSpecsAreOneLineNamingTheSpec) {
  const struct {
    const char* spec;
    const char* says;
  } cases[] = {
      {"", "unknown kind ''"},
      {"lose:FLEET_COMMAND_1:5%", "unknown kind 'lose'"},
      {"drop:FLEET_COMMAND_1", "expected drop:CHANNEL:P%"},
      {"drop:FLEET_COMMAND_1:5", "a percentage like 5%"},
      {"drop:FLEET_COMMAND_1:abc%", "a percentage like 5%"},
      {"drop:FLEET_COMMAND_1:nan%", "a percentage like 5%"},
      {"drop:FLEET_COMMAND_1:0%", "in (0, 100]"},
      {"drop:FLEET_COMMAND_1:150%", "in (0, 100]"},
      {"drop:FLEET_COMMAND_1:-5%", "in (0, 100]"},
      {"drop::5%", "no channel given"},
      {"drop:fleet_command_1:5%", "upper-case letters"},
      {"drop:FLEET_WORLD:5%", "only FLEET_SENSORS_<id> and FLEET_COMMAND_<id>"},
      {"delay:FLEET_SENSORS_1:0:5%", "whole number of ticks >= 1"},
      {"delay:FLEET_SENSORS_1:x:5%", "whole number of ticks >= 1"},
      {"delay:FLEET_SENSORS_1:5%", "expected delay:CHANNEL:TICKS:P%"},
      {"freeze:1:40", "the ticks must be A-B"},
      {"freeze:1:44-40", "B must come after A"},
      {"freeze:1:-3-4", "the ticks must be A-B"},
      {"freeze:x:1-4", "the robot must be a robot id"},
      {"kill:1:-5", "A must be a tick number"},
      {"kill:1:1.5", "A must be a tick number"},
      {"kill:1:30:60", "expected restart=B"},
      {"kill:1:30:restart=20", "the restart tick must come after the kill tick"},
      {"kill:1:30:restart=x", "the restart tick must be a tick number"},
      {"kill:1", "expected kill:ROBOT:A"},
  };
  for (const auto& c : cases) {
    const std::string error = error_of(c.spec);
    EXPECT_EQ(error.rfind("fault '" + std::string(c.spec) + "': ", 0), 0u) << c.spec << " -> " << error;
    EXPECT_NE(error.find(c.says), std::string::npos) << c.spec << " -> " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << c.spec;
  }
}

TEST(FaultSpec, GlobsMatchWholeNames) {
  EXPECT_TRUE(glob_matches("FLEET_SENSORS_*", "FLEET_SENSORS_12"));
  EXPECT_TRUE(glob_matches("FLEET_SENSORS_?", "FLEET_SENSORS_3"));
  EXPECT_FALSE(glob_matches("FLEET_SENSORS_?", "FLEET_SENSORS_13"));
  EXPECT_FALSE(glob_matches("FLEET_SENSORS_1", "FLEET_SENSORS_12"));
  EXPECT_TRUE(glob_matches("*_1*", "FLEET_COMMAND_12"));
  EXPECT_FALSE(glob_matches("FLEET_COMMAND_*", "FLEET_SENSORS_1"));
}

TEST(FaultSpec, TheRunChecksRobotsChannelsAndOverlaps) {
  const auto error = [](std::vector<std::string> texts) -> std::string {
    std::vector<FaultSpec> specs;
    for (const auto& t : texts) specs.push_back(parse_fault_spec(t));
    try {
      check_faults_for_run(specs, 4);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error({"drop:FLEET_COMMAND_3:5%", "freeze:3:10-20", "kill:3:20:restart=40", "kill:3:40"}), "");
  EXPECT_EQ(error({"drop:FLEET_COMMAND_4:5%"}),
            "fault 'drop:FLEET_COMMAND_4:5%': no channel of this run matches FLEET_COMMAND_4 (robots 0..3)");
  EXPECT_EQ(error({"kill:4:10"}), "fault 'kill:4:10': no robot 4 in this run (robots 0..3)");
  EXPECT_EQ(error({"kill:1:10", "freeze:1:50-60"}), "fault 'freeze:1:50-60': overlaps 'kill:1:10' on robot 1");
  EXPECT_EQ(error({"freeze:1:10-20", "freeze:1:19-30"}), "fault 'freeze:1:19-30': overlaps 'freeze:1:10-20' on robot 1");
}

constexpr const char* kTwoRobots = R"(name: two
robots:
  - {start_m: [-5, 0], goal_m: [5, 0]}
  - {start_m: [-5, 3], goal_m: [5, 3]}
)";

TEST(ScenarioFaults, TheFaultsKeyTakesTheSameSpecs) {
  const Scenario s = parse_scenario(std::string(kTwoRobots) + "faults: [\"drop:FLEET_SENSORS_*:5%\", \"kill:1:30\"]\n",
                                    "two.yaml");
  ASSERT_EQ(s.faults.size(), 2u);
  EXPECT_EQ(s.faults[0].kind, FaultKind::kDrop);
  EXPECT_EQ(s.faults[1].robot_id, 1);
}

TEST(ScenarioFaults, ABadFaultIsFileLine) {
  const auto error = [](const std::string& tail) -> std::string {
    try {
      parse_scenario(std::string(kTwoRobots) + tail, "two.yaml");
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error("faults:\n  - drop:FLEET_SENSORS_0:5%\n  - drop:FLEET_SENSORS_0:500%\n"),
            "two.yaml:7: faults[1]: fault 'drop:FLEET_SENSORS_0:500%': the percentage must be in (0, 100], got '500%'");
  EXPECT_EQ(error("faults:\n  - kill:2:10\n"),
            "two.yaml:6: faults[0]: fault 'kill:2:10': no robot 2 in this run (robots 0..1)");
  EXPECT_NE(error("faults: drop\n").find("two.yaml:5: faults"), std::string::npos);
}

}  // namespace
}  // namespace fleet::sim
