// The documented Python agent (agent/examples/python_agent.py on the fleet_agent
// SDK, velocity commands) drives its robot to the goal in a real run, also
// beside a fleet-agent driving its robot with forces.
#include <filesystem>

#include <gtest/gtest.h>

#include "tests/integration/fleet_run.h"

namespace fleet::testing {
namespace {

class PythonAgent : public ::testing::TestWithParam<int> {};

TEST_P(PythonAgent, DrivesItsRobotToTheGoal) {
  const std::string python = std::string(FLEET_BINARY_DIR) + "/pyenv/bin/python";
  ASSERT_TRUE(std::filesystem::exists(python)) << python << " is missing: tools/fleet setup creates it";
  RunSpec spec{"empty"};
  spec.lanes = GetParam();
  spec.skip_agents = {0};  // the world waits for the external agent's hello
  FleetRun run("python_agent_lanes" + std::to_string(GetParam()), spec);
  run.start();
  Child agent({python, std::string(FLEET_SOURCE_DIR) + "/agent/examples/python_agent.py", "--id", "0",
               "--lcm-url", run.url()},
              run.dir() + "/logs/python-agent.log");
  EXPECT_EQ(run.finish(), 0);
  EXPECT_EQ(agent.wait_for(10.0).value_or(-1), 0) << read_file(run.dir() + "/logs/python-agent.log");
  const auto summary = run.summary();
  EXPECT_EQ(summary["outcome"], "all_reached") << summary.dump(2);
  EXPECT_TRUE(summary["robots"][0]["reached_goal"].get<bool>());
  EXPECT_TRUE(run.leftovers().empty());
}

INSTANTIATE_TEST_SUITE_P(OneUrlAndLanes, PythonAgent, ::testing::Values(0, 3));

TEST(PythonAgent, AVelocityRobotAndAForceRobotShareALockstepRun) {
  const std::string python = std::string(FLEET_BINARY_DIR) + "/pyenv/bin/python";
  ASSERT_TRUE(std::filesystem::exists(python)) << python << " is missing: tools/fleet setup creates it";
  RunSpec spec{test_scenario("two_lanes")};
  spec.skip_agents = {0};  // robot 0: the Python velocity agent; robot 1: fleet-agent, forces
  FleetRun run("python_velocity_and_force", spec);
  run.start();
  Child agent({python, std::string(FLEET_SOURCE_DIR) + "/agent/examples/python_agent.py", "--id", "0",
               "--lcm-url", run.url()},
              run.dir() + "/logs/python-agent.log");
  EXPECT_EQ(run.finish(), 0);
  EXPECT_EQ(agent.wait_for(10.0).value_or(-1), 0) << read_file(run.dir() + "/logs/python-agent.log");
  const auto summary = run.summary();
  EXPECT_EQ(summary["mode"], "lockstep") << summary.dump(2);
  EXPECT_EQ(summary["outcome"], "all_reached") << summary.dump(2);
  EXPECT_TRUE(summary["robots"][0]["reached_goal"].get<bool>());
  EXPECT_TRUE(summary["robots"][1]["reached_goal"].get<bool>());
  EXPECT_EQ(summary["rejected_messages"]["unknown_mode"], 0);
  EXPECT_EQ(summary["rejected_messages"]["non_finite"], 0);
  EXPECT_TRUE(run.leftovers().empty());
}

}  // namespace
}  // namespace fleet::testing
