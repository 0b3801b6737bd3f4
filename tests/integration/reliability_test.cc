// Faults and bad input with real processes: frozen, killed and duplicate
// agents, a killed world, garbage and foreign messages, two fleets at once.
#include <signal.h>

#include <atomic>
#include <chrono>
#include <thread>

#include <fleet/hello_t.hpp>
#include <fleet/robot_command_t.hpp>
#include <fleet/world_state_t.hpp>
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include "tests/integration/fleet_run.h"
#include "tools/log/log_reader.h"

namespace fleet::testing {
namespace {

TEST(Reliability, AFrozenAgentIsRetriedAndNoTickIsAppliedTwiceOrSkipped) {
  RunSpec spec{"l_shape", 1, {"--max-time", "20", "--deadline-ms", "3000", "--lost-timeout", "5"}};
  FleetRun reference("frozen_reference", spec);
  reference.start();
  ASSERT_EQ(reference.finish(), 0);

  FleetRun run("frozen", spec);
  run.start();
  ASSERT_TRUE(wait_for_text(run.dir() + "/logs/agent-0.log", "joined", 20.0));
  run.agent(0).signal_group(SIGSTOP);  // the world re-sends this tick's sensors while it is frozen
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  run.agent(0).signal_group(SIGCONT);
  ASSERT_EQ(run.finish(), 0);
  const auto robot = run.summary()["robots"][0];
  EXPECT_GT(run.summary()["resent_sensors"].get<int>(), 0) << "the freeze happened mid-run";
  EXPECT_EQ(robot["missed_deadlines"], 0) << robot.dump();
  EXPECT_EQ(robot["status"], reference.summary()["robots"][0]["status"]);
  // Retries change nothing: the same frames as the undisturbed run, one per tick.
  const auto a = world_frames_without_run_id(reference.log_path());
  const auto b = world_frames_without_run_id(run.log_path());
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "tick " << i;
  EXPECT_TRUE(run.leftovers().empty());
}

TEST(Reliability, AnAgentFrozenPastTheDeadlineCountsMissedDeadlinesThenCatchesUp) {
  RunSpec spec{"empty", 1, {"--deadline-ms", "50", "--lost-timeout", "5"}};
  FleetRun run("frozen_deadline", spec);
  run.start();
  ASSERT_TRUE(wait_for_text(run.dir() + "/logs/agent-0.log", "joined", 20.0));
  run.agent(0).signal_group(SIGSTOP);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  run.agent(0).signal_group(SIGCONT);
  ASSERT_EQ(run.finish(), 0);
  const auto summary = run.summary();
  EXPECT_EQ(summary["outcome"], "all_reached") << summary.dump(2);
  EXPECT_GT(summary["robots"][0]["missed_deadlines"].get<int>(), 0);
  EXPECT_NE(summary["robots"][0]["status"], "lost");
  EXPECT_TRUE(run.leftovers().empty());
}

TEST(Reliability, AKilledAgentIsLostAndTheOthersGoOn) {
  RunSpec spec{test_scenario("two_lanes")};
  spec.sim_args = {"--lost-timeout", "1", "--rejoin-timeout", "1"};
  FleetRun run("killed_agent", spec);
  run.start();
  ASSERT_TRUE(wait_for_text(run.dir() + "/logs/agent-1.log", "joined", 20.0));
  run.agent(1).signal_group(SIGKILL);
  run.finish();
  const auto summary = run.summary();
  EXPECT_EQ(summary["robots"][1]["status"], "lost") << summary.dump(2);
  EXPECT_EQ(summary["robots"][0]["status"], "reached") << summary.dump(2);
  EXPECT_TRUE(run.leftovers().empty());
}

TEST(Reliability, AnAgentWhoseRobotArrivedEarlyWaitsForTheRunsEnd) {
  RunSpec spec{test_scenario("early_finisher")};
  spec.sim_args = {"--mode", "realtime"};  // robot 1 needs ~12 s of wall clock after robot 0 arrived
  spec.agent_args = {"--silence-timeout", "3"};
  FleetRun run("early_finisher", spec);
  run.start();
  ASSERT_EQ(run.finish(), 0);
  EXPECT_EQ(run.summary()["outcome"], "all_reached") << run.summary().dump(2);
  EXPECT_EQ(run.agent_exit_codes(), (std::vector<int>{0, 0})) << "the world's heartbeat keeps agent 0 waiting";
  EXPECT_TRUE(run.leftovers().empty());
}

TEST(Reliability, ARestartedAgentRejoins) {
  RunSpec spec{"empty"};
  spec.sim_args = {"--lost-timeout", "1", "--rejoin-timeout", "20"};
  FleetRun run("rejoin", spec);
  run.start();
  ASSERT_TRUE(wait_for_text(run.dir() + "/logs/agent-0.log", "joined", 20.0));
  run.agent(0).signal_group(SIGKILL);
  ASSERT_TRUE(wait_for_text(run.dir() + "/logs/sim.log", "waiting", 20.0)) << "the world should notice";
  Child again(run.agent_command(0), run.dir() + "/logs/agent-0-again.log");
  EXPECT_EQ(run.finish(), 0);
  EXPECT_EQ(again.wait_for(10.0).value_or(-1), 0);
  const auto summary = run.summary();
  EXPECT_EQ(summary["outcome"], "all_reached") << summary.dump(2);
  EXPECT_EQ(summary["robots"][0]["status"], "reached");
  EXPECT_TRUE(run.leftovers().empty());
}

TEST(Reliability, AKilledWorldLetsAgentsAndLoggerExitByThemselves) {
  RunSpec spec{"empty"};
  FleetRun run("killed_world", spec);
  run.start();
  ASSERT_TRUE(wait_for_text(run.dir() + "/logs/agent-0.log", "joined", 20.0));
  for (pid_t pid : processes_mentioning(run.url())) {
    if (read_file("/proc/" + std::to_string(pid) + "/cmdline").find("fleet-sim") != std::string::npos) {
      kill(pid, SIGKILL);
    }
  }
  // Silence timeouts: 5 s for agents and for the logger.
  EXPECT_EQ(run.agent(0).wait_for(15.0).value_or(-1), 1) << "the agent says the world fell silent";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  while (!run.leftovers().empty() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_TRUE(run.leftovers().empty()) << "fleet-logger exits when the world is gone";
  EXPECT_FALSE(read_file(run.log_path()).empty()) << "the log is kept";
}

TEST(Reliability, AnAgentThatCannotOpenLcmSaysSoAndExits4NotSilent) {
  const std::string log = fresh_dir("agent_no_lcm") + "/agent.log";
  Child agent({agent_binary(), "--id", "0", "--lcm-url", "nosuchprovider://x"}, log);
  EXPECT_EQ(agent.wait_for(10.0).value_or(-1), 4) << read_file(log);
  EXPECT_NE(read_file(log).find("fleet-agent: cannot open LCM on 'nosuchprovider://x'"), std::string::npos)
      << read_file(log);
}

TEST(Reliability, ALoggerThatCannotWriteItsReadyFileSaysSoAndExits1) {
  const std::string dir = fresh_dir("logger_ready");
  Child logger({logger_binary(), "--lcm-url", unique_lcm_url(), "--ready-file", dir + "/no/such/dir/ready",
                dir + "/run.lcmlog"},
               dir + "/logger.log");
  EXPECT_EQ(logger.wait_for(10.0).value_or(-1), 1) << read_file(dir + "/logger.log");
  EXPECT_NE(read_file(dir + "/logger.log").find("cannot write the ready file"), std::string::npos)
      << read_file(dir + "/logger.log");
}

TEST(Reliability, ASecondAgentForTheSameRobotIsRefused) {
  RunSpec spec{"l_shape", 1, {"--max-time", "30"}};
  FleetRun run("duplicate", spec);
  run.start();
  ASSERT_TRUE(wait_for_text(run.dir() + "/logs/agent-0.log", "joined", 20.0));
  Child second(run.agent_command(0), run.dir() + "/logs/agent-0-second.log");
  EXPECT_EQ(second.wait_for(20.0).value_or(-1), 3);
  EXPECT_NE(read_file(run.dir() + "/logs/agent-0-second.log").find("already driven by pid"), std::string::npos)
      << read_file(run.dir() + "/logs/agent-0-second.log");
  EXPECT_EQ(run.finish(), 0);
  EXPECT_TRUE(run.leftovers().empty());
}

TEST(Reliability, NanCommandsAreRejectedAndCounted) {
  RunSpec spec{test_scenario("wall_ahead")};
  spec.agent_program = scripted_agent_binary();
  spec.agent_args = {"--force", "20", "--nan-every", "10"};
  spec.sim_args = {"--deadline-ms", "30", "--max-time", "2"};
  FleetRun run("nan_commands", spec);
  run.start();
  ASSERT_EQ(run.finish(), 0);
  const auto summary = run.summary();
  EXPECT_GE(summary["rejected_messages"]["non_finite"].get<int>(), 10) << summary.dump(2);
  EXPECT_GE(summary["robots"][0]["missed_deadlines"].get<int>(), 12) << "every 10th of 120 ticks at least";
  EXPECT_TRUE(run.leftovers().empty());
}

TEST(Reliability, GarbageAndForeignMessagesAreIgnoredAndCounted) {
  RunSpec spec{"empty"};
  FleetRun run("garbage", spec);
  lcm::LCM spammer(run.url());
  ASSERT_TRUE(spammer.good());
  std::atomic<bool> stop{false};
  std::thread noise([&] {
    const char junk[] = "\x01\x02garbage that is no LCM type";
    fleet::hello_t foreign{};  // a foreign type on a command channel
    foreign.run_id = run.run_id();
    fleet::robot_command_t other_run;
    other_run.run_id = "not-this-run";
    fleet::robot_command_t unknown_robot;
    unknown_robot.run_id = run.run_id();
    unknown_robot.robot_id = 7;
    fleet::robot_command_t stale;
    stale.run_id = run.run_id();
    stale.tick = -5;
    while (!stop) {
      spammer.publish("FLEET_COMMAND_0", junk, sizeof(junk));
      spammer.publish("FLEET_HELLO", junk, sizeof(junk));
      spammer.publish("FLEET_COMMAND_0", &foreign);
      spammer.publish("FLEET_COMMAND_0", &other_run);
      spammer.publish("FLEET_COMMAND_7", &unknown_robot);
      spammer.publish("FLEET_COMMAND_0", &stale);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });
  run.start();
  const int code = run.finish();
  stop = true;
  noise.join();
  ASSERT_EQ(code, 0);
  const auto summary = run.summary();
  EXPECT_EQ(summary["outcome"], "all_reached") << summary.dump(2);
  const auto& rejected = summary["rejected_messages"];
  EXPECT_GT(rejected["undecodable"].get<int>(), 0) << rejected.dump();
  EXPECT_GT(rejected["foreign_run"].get<int>(), 0) << rejected.dump();
  EXPECT_GT(rejected["unknown_robot"].get<int>(), 0) << rejected.dump();
  EXPECT_GT(rejected["stale_tick"].get<int>(), 0) << rejected.dump();
  EXPECT_TRUE(run.leftovers().empty());
}

TEST(Isolation, TwoFleetsAtOnceDoNotHearEachOther) {
  FleetRun a("fleet_a", {"swap_2", 2, {"--max-time", "30"}});
  FleetRun b("fleet_b", {"l_shape", 1, {"--max-time", "30"}});
  a.start();
  b.start();
  ASSERT_EQ(a.finish(), 0);
  ASSERT_EQ(b.finish(), 0);
  for (FleetRun* run : {&a, &b}) {
    const auto summary = run->summary();
    EXPECT_EQ(summary["rejected_messages"]["foreign_run"], 0) << summary.dump(2);
    for (const auto& frame : log::read_channel<fleet::world_state_t>(run->log_path(), "FLEET_WORLD")) {
      ASSERT_EQ(frame.run_id, run->run_id());
    }
    EXPECT_TRUE(run->leftovers().empty());
  }
}

TEST(Isolation, AStaleAgentOfAnotherRunOnTheSameUrlIsIgnored) {
  RunSpec spec{"empty"};
  // Realtime for 1.5 s: the world lives long enough to hear several of the stale agent's hellos
  // (one every 0.2 s); a lockstep run of this scene can end before the first.
  spec.sim_args = {"--mode", "realtime", "--max-time", "1.5"};
  FleetRun run("stale_agent", spec);
  std::vector<std::string> stale = run.agent_command(0);
  for (size_t i = 0; i + 1 < stale.size(); ++i) {
    if (stale[i] == "--run-id") stale[i + 1] = "previous-run";
  }
  stale.push_back("--wait-timeout");
  stale.push_back("3");
  Child old_agent(stale, run.dir() + "/logs/stale-agent.log");
  run.start();
  ASSERT_EQ(run.finish(), 0);
  const auto summary = run.summary();
  EXPECT_EQ(summary["outcome"], "timeout") << summary.dump(2);
  EXPECT_EQ(summary["robots"][0]["status"], "running") << "driven by its own agent only";
  EXPECT_GT(summary["robots"][0]["path_length_m"].get<double>(), 0.0);
  EXPECT_GT(summary["rejected_messages"]["foreign_run"].get<int>(), 0) << "its hellos were refused";
  EXPECT_EQ(old_agent.wait_for(15.0).value_or(-1), 1) << "it never joined and gave up by itself";
  EXPECT_TRUE(run.leftovers().empty());
}

}  // namespace
}  // namespace fleet::testing
