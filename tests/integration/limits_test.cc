// fleet-logger and fleet-sim at their limits, as real processes: the most
// lanes keep every descriptor LCM's select() sees under FD_SETSIZE, and a
// full disk ends the recording with the path and the cause in one line.
#include <signal.h>
#include <sys/select.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include "protocol/lanes.h"
#include "tests/integration/fleet_run.h"

namespace fleet::testing {
namespace {

struct Fds {
  int count{};
  int highest{-1};
};

Fds fds_of(pid_t pid) {
  Fds fds;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/fd", error)) {
    ++fds.count;
    fds.highest = std::max(fds.highest, std::stoi(entry.path().filename().string()));
  }
  return fds;
}

// Polls until `pid` holds at least `count` descriptors (its lanes are open).
Fds wait_for_fds(pid_t pid, int count, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  Fds fds = fds_of(pid);
  while (fds.count < count && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    fds = fds_of(pid);
  }
  return fds;
}

constexpr int kInstancesAtTheMostLanes = protocol::kMaxLanes + 2;  // control and world lanes too

TEST(Limits, ALoggerRecordingTheMostLanesKeepsEveryDescriptorUnderFdSetsize) {
  const std::string dir = fresh_dir("limits_logger_lanes");
  const std::string ready = dir + "/ready";
  Child logger({logger_binary(), "--lcm-url", unique_lcm_url(), "--lanes", std::to_string(protocol::kMaxLanes),
                "--ready-file", ready, dir + "/run.lcmlog"},
               dir + "/logger.log");
  ASSERT_TRUE(wait_for_file(ready, 30.0)) << read_file(dir + "/logger.log");
  const Fds fds = fds_of(logger.pid());
  EXPECT_GE(fds.count, protocol::kFdsPerDirectUdpm * kInstancesAtTheMostLanes);
  EXPECT_LE(fds.count, protocol::busiest_process_fds(protocol::kMaxLanes));
  EXPECT_LT(fds.highest, FD_SETSIZE);
  logger.signal_group(SIGINT);
  EXPECT_EQ(logger.wait_for(10.0).value_or(-1), 0) << read_file(dir + "/logger.log");
}

TEST(Limits, AWorldWithTheMostLanesKeepsEveryDescriptorUnderFdSetsize) {
  const std::string dir = fresh_dir("limits_world_lanes");
  // The world opens the lanes its robots use: two robots on every lane.
  Child sim({sim_binary(), "--scenario", scenario_file("thesis_arena_fleet"), "--agents",
             std::to_string(2 * protocol::kMaxLanes), "--lcm-url", unique_lcm_url(), "--lanes",
             std::to_string(protocol::kMaxLanes), "--hello-timeout", "30"},
            dir + "/sim.log");
  const Fds fds = wait_for_fds(sim.pid(), protocol::kFdsPerDirectUdpm * kInstancesAtTheMostLanes, 30.0);
  EXPECT_GE(fds.count, protocol::kFdsPerDirectUdpm * kInstancesAtTheMostLanes) << read_file(dir + "/sim.log");
  EXPECT_LE(fds.count, protocol::busiest_process_fds(protocol::kMaxLanes));
  EXPECT_LT(fds.highest, FD_SETSIZE);
  sim.terminate();
}

TEST(Limits, MoreLanesThanSelectCanWatchAreRefused) {
  const std::string dir = fresh_dir("limits_too_many_lanes");
  const std::string above = std::to_string(protocol::kMaxLanes + 1);
  Child logger({logger_binary(), "--lcm-url", unique_lcm_url(), "--lanes", above, dir + "/run.lcmlog"},
               dir + "/logger.log");
  EXPECT_EQ(logger.wait_for(10.0).value_or(-1), 2) << read_file(dir + "/logger.log");
  Child sim({sim_binary(), "--scenario", scenario_file("empty"), "--lanes", above}, dir + "/sim.log");
  EXPECT_EQ(sim.wait_for(10.0).value_or(-1), 2) << read_file(dir + "/sim.log");
  EXPECT_NE(read_file(dir + "/sim.log").find("--lanes"), std::string::npos) << read_file(dir + "/sim.log");
}

TEST(Limits, ALoggerOnAFullDiskNamesThePathAndTheCauseAndExits1) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
  const std::string dir = fresh_dir("limits_full_disk");
  const std::string url = unique_lcm_url();
  const std::string ready = dir + "/ready";
  Child logger({logger_binary(), "--lcm-url", url, "--ready-file", ready, "/dev/full"}, dir + "/logger.log");
  ASSERT_TRUE(wait_for_file(ready, 10.0)) << read_file(dir + "/logger.log");
  lcm::LCM sender(url);
  ASSERT_TRUE(sender.good());
  const std::string payload(1000, 'x');
  std::optional<int> code;
  for (int i = 0; i < 2000 && !code; ++i) {  // 4 KiB of buffer: the first flush fails
    sender.publish("FLEET_TEST", payload.data(), static_cast<unsigned>(payload.size()));
    code = logger.wait_for(0.005);
  }
  if (!code) code = logger.wait_for(5.0);
  EXPECT_EQ(code.value_or(-1), 1) << read_file(dir + "/logger.log");
  EXPECT_EQ(read_file(dir + "/logger.log"), "fleet-logger: /dev/full: No space left on device\n");
}

// A big fleet takes seconds to start: the first agents wait long for the last
// hello. Their silence counts from the run's start, so a first tick they are
// slow to answer is a missed deadline, not a lost agent.
TEST(Limits, AnAgentThatJoinedLongBeforeTheStartIsNotLostAtTheFirstTick) {
  RunSpec spec{test_scenario("two_lanes")};
  spec.skip_agents = {1};
  spec.sim_args = {"--lost-timeout", "2", "--deadline-ms", "50", "--max-time", "2"};
  FleetRun run("early_joiner", spec);
  run.start();
  ASSERT_TRUE(wait_for_text(run.dir() + "/logs/agent-0.log", "joined", 20.0));
  run.agent(0).signal_group(SIGSTOP);  // joined, then silent past the lost timeout
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  Child late(run.agent_command(1), run.dir() + "/logs/agent-1.log");
  ASSERT_TRUE(wait_for_text(run.dir() + "/logs/agent-1.log", "joined", 20.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // past the first deadlines
  run.agent(0).signal_group(SIGCONT);  // it answers late, within the lost timeout since the start
  ASSERT_EQ(run.finish(), 0);
  EXPECT_EQ(late.wait_for(10.0).value_or(-1), 0);
  const auto summary = run.summary();
  EXPECT_NE(summary["robots"][0]["status"], "lost") << summary.dump(2);
  EXPECT_GT(summary["robots"][0]["missed_deadlines"].get<int>(), 0) << "it was slow at the first ticks";
  EXPECT_TRUE(run.leftovers().empty());
}

}  // namespace
}  // namespace fleet::testing
