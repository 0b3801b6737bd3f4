// fleet-sim --inproc against agent processes: the same scenario, seed and run
// id give the same FLEET_WORLD frames, frame for frame, whether each robot's
// controller runs in a fleet-agent process or inside the world process.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <numeric>

#include <fleet/commands_batch_t.hpp>

#include "tests/integration/fleet_run.h"
#include "tools/log/log_reader.h"

namespace fleet::testing {
namespace {

std::vector<int> all_ids(int n) {
  std::vector<int> ids(static_cast<size_t>(n));
  std::iota(ids.begin(), ids.end(), 0);
  return ids;
}

void expect_same_frames(const std::string& controller) {
  const std::vector<std::string> common = {"--deadline-ms", "1500"};  // see foundation_test
  RunSpec agents{test_scenario("inproc_mix"), -1, common, {"--controller", controller}};
  FleetRun with_agents("inproc_agents_" + controller, agents);
  with_agents.start();
  ASSERT_EQ(with_agents.finish(), 0);

  RunSpec inproc{test_scenario("inproc_mix"), -1, common};
  inproc.sim_args.insert(inproc.sim_args.end(), {"--inproc", "--agent-controller", controller});
  inproc.skip_agents = all_ids(6);
  FleetRun in_world("inproc_world_" + controller, inproc);
  in_world.start();
  ASSERT_EQ(in_world.finish(), 0);

  const auto a = world_frames_without_run_id(with_agents.log_path());
  const auto b = world_frames_without_run_id(in_world.log_path());
  ASSERT_GT(a.size(), 500u);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "FLEET_WORLD differs at tick " << i;
  EXPECT_TRUE(with_agents.leftovers().empty());
  EXPECT_TRUE(in_world.leftovers().empty());
}

TEST(Inproc, FleetControllerFramesEqualAgentProcesses) { expect_same_frames("fleet"); }

TEST(Inproc, OrcaWithNeighbourSensorFramesEqualAgentProcesses) { expect_same_frames("orca"); }

TEST(Inproc, BadParameterIsOneLineAndExit2) {
  RunSpec spec{"empty", 1, {"--inproc", "--param", "no_such_param=1", "--max-time", "2"}};
  spec.skip_agents = {0};
  FleetRun run("inproc_bad_param", spec);
  run.start();
  EXPECT_EQ(run.finish(), 2);
  EXPECT_TRUE(run.leftovers().empty());
}

// fleet-agent --ids A-B: one process drives several robots with one batched
// sensor message and one batched command per tick; the frames are the same.
TEST(Batched, TwoProcessesOfFourRobotsGiveTheFramesOfEightProcesses) {
  const std::vector<std::string> common = {"--deadline-ms", "1500", "--max-time", "20"};
  RunSpec separate{test_scenario("inproc_mix"), 6, common};
  FleetRun one_each("batched_separate", separate);
  one_each.start();
  ASSERT_EQ(one_each.finish(), 0);

  RunSpec batched{test_scenario("inproc_mix"), 6, common};
  batched.lanes = 3;  // a batch's messages go on its first robot's lane
  batched.skip_agents = all_ids(6);
  FleetRun run("batched_two", batched);
  run.start();
  std::vector<std::unique_ptr<Child>> agents;
  for (const auto& [first, last] : {std::pair<int, int>{0, 3}, std::pair<int, int>{4, 5}}) {
    std::vector<std::string> argv = run.agent_command(first);
    const auto id = std::find(argv.begin(), argv.end(), "--id");
    ASSERT_NE(id, argv.end());
    *id = "--ids";
    *(id + 1) = std::to_string(first) + "-" + std::to_string(last);
    agents.push_back(std::make_unique<Child>(argv, run.dir() + "/logs/agent-" + std::to_string(first) + ".log"));
  }
  ASSERT_EQ(run.finish(), 0);
  for (auto& agent : agents) EXPECT_EQ(agent->wait_for(10.0).value_or(-1), 0);

  const auto a = world_frames_without_run_id(one_each.log_path());
  const auto b = world_frames_without_run_id(run.log_path());
  ASSERT_GT(a.size(), 500u);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "FLEET_WORLD differs at tick " << i;
  const auto batches = log::read_channel<fleet::commands_batch_t>(run.log_path(), "FLEET_COMMAND_BATCH_0");
  EXPECT_GE(batches.size(), a.size() / 2) << "robots 0-3 answered in batches";
  EXPECT_TRUE(run.leftovers().empty());
}

TEST(Batched, ABadIdRangeIsOneLineAndExit2) {
  Child agent({agent_binary(), "--ids", "7-3", "--lcm-url", "udpm://239.255.76.67:19999?ttl=0"},
              fresh_dir("batched_bad") + "/agent.log");
  EXPECT_EQ(agent.wait_for(10.0).value_or(-1), 2);
}

}  // namespace
}  // namespace fleet::testing
