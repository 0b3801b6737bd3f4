// fleet-sim --inproc against agent processes: the same scenario, seed and run
// id give the same FLEET_WORLD frames, frame for frame, whether each robot's
// controller runs in a fleet-agent process or inside the world process.
#include <gtest/gtest.h>

#include <numeric>

#include "tests/integration/fleet_run.h"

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

}  // namespace
}  // namespace fleet::testing
