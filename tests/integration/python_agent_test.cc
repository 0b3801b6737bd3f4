// The documented Python agent (agent/examples/python_agent.py, PyPI lcm and
// the generated Python types) drives its robot to the goal in a real run.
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

}  // namespace
}  // namespace fleet::testing
