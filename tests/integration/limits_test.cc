// fleet-logger and fleet-sim at their limits, as real processes: the most
// lanes hold the descriptors counted for them (and, with LCM's provider, keep
// every one LCM's select() sees under FD_SETSIZE), a too low open-file limit
// and a full disk end the process with the cause in one line.
#include <signal.h>
#include <sys/resource.h>
#include <sys/select.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include "protocol/bus.h"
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

// LCM's own provider for every process started while it lives (protocol/bus.h).
struct LcmProvider {
  LcmProvider() { setenv("FLEET_LCM_PROVIDER", "lcm", 1); }
  ~LcmProvider() { unsetenv("FLEET_LCM_PROVIDER"); }
};

bool hard_limit_allows(int fds) {
  rlimit limit{};
  return getrlimit(RLIMIT_NOFILE, &limit) == 0 &&
         (limit.rlim_max == RLIM_INFINITY || limit.rlim_max >= static_cast<rlim_t>(fds));
}

// fleet-logger recording `lanes` lanes: every URL open, no more than counted.
void expect_logger_holds_its_lanes(int lanes, const std::string& name) {
  const std::string dir = fresh_dir(name);
  const std::string ready = dir + "/ready";
  Child logger({logger_binary(), "--lcm-url", unique_lcm_url(), "--lanes", std::to_string(lanes), "--ready-file",
                ready, dir + "/run.lcmlog"},
               dir + "/logger.log");
  ASSERT_TRUE(wait_for_file(ready, 30.0)) << read_file(dir + "/logger.log");
  const Fds fds = fds_of(logger.pid());
  EXPECT_GE(fds.count, protocol::fds_per_url() * (lanes + 2));
  EXPECT_LE(fds.count, protocol::busiest_process_fds(lanes));
  if (protocol::lcm_provider_forced()) {
    EXPECT_LT(fds.highest, FD_SETSIZE) << "LCM's select() would abort";
  }
  logger.signal_group(SIGINT);
  EXPECT_EQ(logger.wait_for(10.0).value_or(-1), 0) << read_file(dir + "/logger.log");
}

// fleet-sim with a robot on every one of `lanes` lanes: every lane open.
void expect_world_holds_its_lanes(int lanes, const std::string& name) {
  const std::string dir = fresh_dir(name);
  Child sim({sim_binary(), "--scenario", scenario_file("thesis_arena_fleet"), "--agents", std::to_string(lanes),
             "--lcm-url", unique_lcm_url(), "--lanes", std::to_string(lanes), "--hello-timeout", "30"},
            dir + "/sim.log");
  const Fds fds = wait_for_fds(sim.pid(), protocol::fds_per_url() * (lanes + 2), 30.0);
  EXPECT_GE(fds.count, protocol::fds_per_url() * (lanes + 2)) << read_file(dir + "/sim.log");
  EXPECT_LE(fds.count, protocol::busiest_process_fds(lanes));
  if (protocol::lcm_provider_forced()) {
    EXPECT_LT(fds.highest, FD_SETSIZE) << "LCM's select() would abort";
  }
  sim.terminate();
}

TEST(Limits, ALoggerRecordingTheMostLanesHoldsTwoDescriptorsALane) {
  if (protocol::lcm_provider_forced()) GTEST_SKIP() << "FLEET_LCM_PROVIDER=lcm: no udpm socket to count";
  if (!hard_limit_allows(protocol::busiest_process_fds(protocol::kMaxLanes))) GTEST_SKIP() << "hard RLIMIT_NOFILE";
  expect_logger_holds_its_lanes(protocol::kMaxLanes, "limits_logger_lanes");
}

TEST(Limits, AWorldWithTheMostLanesHoldsTwoDescriptorsALane) {
  if (protocol::lcm_provider_forced()) GTEST_SKIP() << "FLEET_LCM_PROVIDER=lcm: no udpm socket to count";
  if (!hard_limit_allows(protocol::busiest_process_fds(protocol::kMaxLanes))) GTEST_SKIP() << "hard RLIMIT_NOFILE";
  expect_world_holds_its_lanes(protocol::kMaxLanes, "limits_world_lanes");
}

TEST(Limits, WithLcmsProviderTheMostLanesKeepEveryDescriptorUnderFdSetsize) {
  const LcmProvider lcm_provider;
  ASSERT_EQ(protocol::max_lanes(), protocol::kMaxLanesLcmProvider);
  expect_logger_holds_its_lanes(protocol::kMaxLanesLcmProvider, "limits_logger_lanes_lcm");
  expect_world_holds_its_lanes(protocol::kMaxLanesLcmProvider, "limits_world_lanes_lcm");
}

// Exit 2 naming --lanes, from the logger and the world.
void expect_lanes_refused(int lanes, const std::string& dir) {
  const std::string above = std::to_string(lanes);
  Child logger({logger_binary(), "--lcm-url", unique_lcm_url(), "--lanes", above, dir + "/run.lcmlog"},
               dir + "/logger.log");
  EXPECT_EQ(logger.wait_for(10.0).value_or(-1), 2) << read_file(dir + "/logger.log");
  Child sim({sim_binary(), "--scenario", scenario_file("empty"), "--lanes", above}, dir + "/sim.log");
  EXPECT_EQ(sim.wait_for(10.0).value_or(-1), 2) << read_file(dir + "/sim.log");
  EXPECT_NE(read_file(dir + "/sim.log").find("--lanes"), std::string::npos) << read_file(dir + "/sim.log");
}

TEST(Limits, MoreLanesThanTheCapAreRefused) {
  expect_lanes_refused(protocol::kMaxLanes + 1, fresh_dir("limits_too_many_lanes"));
  const LcmProvider lcm_provider;
  expect_lanes_refused(protocol::kMaxLanesLcmProvider + 1, fresh_dir("limits_too_many_lanes_lcm"));
}

TEST(Limits, AnOpenFileLimitBelowTheLanesIsOneLineAndExit2) {
  const std::string dir = fresh_dir("limits_nofile");
  // A shell lowers the limit for the child only: 200 descriptors cannot hold 128 lanes.
  Child logger({"/bin/sh", "-c", "ulimit -n 200 && exec \"$0\" \"$@\"", logger_binary(), "--lcm-url",
                unique_lcm_url(), "--lanes", "128", dir + "/run.lcmlog"},
               dir + "/logger.log");
  EXPECT_EQ(logger.wait_for(10.0).value_or(-1), 2) << read_file(dir + "/logger.log");
  const std::string said = read_file(dir + "/logger.log");
  EXPECT_NE(said.find("RLIMIT_NOFILE is 200"), std::string::npos) << said;
  EXPECT_NE(said.find("ulimit -n"), std::string::npos) << said;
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
