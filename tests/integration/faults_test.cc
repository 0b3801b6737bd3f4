// Fault injection (fleet-sim --fault) with real processes: message faults
// leave the frames of a clean run, and the same seed gives the same faults; a
// killed agent's robot is lost at tick A + 7 (the 8th missed deadline of
// 250 ms: the 2 s lost timeout); a restarted agent rejoins at its tick; a
// freeze from tick A to B misses the deadlines of ticks A..B-1, the same in two runs.
#include <fleet/fleet_event_t.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tests/integration/fleet_run.h"
#include "tools/log/log_reader.h"

namespace fleet::testing {
namespace {

std::vector<fleet::fleet_event_t> events_of(const FleetRun& run, int8_t kind) {
  std::vector<fleet::fleet_event_t> out;
  for (const auto& e : log::read_channel<fleet::fleet_event_t>(run.log_path(), "FLEET_EVENTS")) {
    if (e.kind == kind) out.push_back(e);
  }
  return out;
}

// The FAULT events, sorted: within a tick, the agents' commands (and so the
// events about them) arrive in any order.
std::vector<std::string> fault_lines(const FleetRun& run) {
  std::vector<std::string> out;
  for (const auto& e : events_of(run, fleet::fleet_event_t::FAULT)) {
    out.push_back(std::to_string(e.tick) + " " + std::to_string(e.robot_id) + " " + e.text);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Faults, TheSameFaultsTwiceGiveTheSameFaultsAndTheFramesOfACleanRun) {
  RunSpec clean_spec{test_scenario("two_lanes")};
  // A long deadline: on a loaded machine a 250 ms stall would brake a robot in one run only.
  clean_spec.sim_args = {"--max-time", "6", "--deadline-ms", "3000", "--lost-timeout", "10"};
  RunSpec spec = clean_spec;
  for (const char* f : {"drop:FLEET_SENSORS_*:10%", "delay:FLEET_SENSORS_1:2:10%", "duplicate:FLEET_SENSORS_0:10%",
                        "reorder:FLEET_SENSORS_*:10%", "drop:FLEET_COMMAND_0:10%", "delay:FLEET_COMMAND_*:3:10%",
                        "duplicate:FLEET_COMMAND_1:10%", "reorder:FLEET_COMMAND_*:10%"}) {
    spec.sim_args.insert(spec.sim_args.end(), {"--fault", f});
  }
  FleetRun clean("faults_clean", clean_spec);
  clean.start();
  ASSERT_EQ(clean.finish(), 0);
  FleetRun a("faults_a", spec);
  a.start();
  ASSERT_EQ(a.finish(), 0);
  FleetRun b("faults_b", spec);
  b.start();
  ASSERT_EQ(b.finish(), 0);

  const auto faults = a.summary()["faults"];
  for (const char* kind : {"drop", "delay", "duplicate", "reorder"}) {
    EXPECT_GT(faults[kind].get<int>(), 5) << kind << " " << faults.dump();
  }
  EXPECT_EQ(faults, b.summary()["faults"]);
  EXPECT_EQ(clean.summary()["faults"]["drop"], 0);
  const auto lines = fault_lines(a);
  EXPECT_EQ(static_cast<int>(lines.size()), faults["drop"].get<int>() + faults["delay"].get<int>() +
                                                faults["duplicate"].get<int>() + faults["reorder"].get<int>());
  EXPECT_EQ(lines, fault_lines(b));
  for (const FleetRun* run : {&a, &b}) {
    EXPECT_EQ(run->summary()["robots"][0]["missed_deadlines"], 0);
    EXPECT_EQ(run->summary()["robots"][1]["missed_deadlines"], 0);
  }
  const auto frames = world_frames_without_run_id(clean.log_path());
  ASSERT_EQ(frames.size(), 360u);
  for (const FleetRun* run : {&a, &b}) {
    const auto other = world_frames_without_run_id(run->log_path());
    ASSERT_EQ(frames.size(), other.size());
    for (size_t i = 0; i < frames.size(); ++i) ASSERT_EQ(frames[i], other[i]) << run->dir() << " tick " << i;
  }
  EXPECT_TRUE(a.leftovers().empty());
  EXPECT_TRUE(b.leftovers().empty());
}

TEST(Faults, AKillAtTickAMakesTheRobotLostAtAPlus7) {
  RunSpec spec{test_scenario("two_lanes")};
  spec.sim_args = {"--max-time", "4", "--fault", "kill:1:40"};
  FleetRun run("faults_kill", spec);
  run.start();
  ASSERT_EQ(run.finish(), 0);
  const auto kills = events_of(run, fleet::fleet_event_t::FAULT);
  ASSERT_EQ(kills.size(), 1u);
  EXPECT_EQ(kills[0].tick, 40);
  EXPECT_EQ(int{kills[0].other_kind}, int{fleet::fleet_event_t::FAULT_KILL});
  const auto lost = events_of(run, fleet::fleet_event_t::AGENT_LOST);
  ASSERT_EQ(lost.size(), 1u);
  EXPECT_EQ(lost[0].robot_id, 1);
  EXPECT_EQ(lost[0].tick, 47) << "lost at its 8th missed deadline: ceil(2 s / 250 ms)";
  const auto summary = run.summary();
  EXPECT_EQ(summary["faults"]["kill"], 1);
  EXPECT_EQ(summary["robots"][1]["status"], "lost");
  EXPECT_GE(summary["robots"][1]["missed_deadlines"], 8);
  EXPECT_EQ(summary["robots"][0]["missed_deadlines"], 0);
  EXPECT_TRUE(run.leftovers().empty());
}

TEST(Faults, ARestartedAgentRejoinsAtItsTick) {
  RunSpec spec{test_scenario("two_lanes")};
  spec.sim_args = {"--max-time", "5", "--fault", "kill:1:40:restart=60"};
  FleetRun run("faults_restart", spec);
  run.start();
  // The launcher's part: the world asks for the restart and holds tick 60 for the hello.
  ASSERT_TRUE(wait_for_text(run.dir() + "/logs/sim.log", "fault restart robot=1 tick=60", 60.0));
  Child again(run.agent_command(1), run.dir() + "/logs/agent-1-again.log");
  ASSERT_EQ(run.finish(), 0);
  EXPECT_EQ(again.wait_for(10.0).value_or(-1), 0);
  const auto joined = events_of(run, fleet::fleet_event_t::AGENT_JOINED);
  ASSERT_EQ(joined.size(), 3u);
  EXPECT_EQ(joined[2].robot_id, 1);
  EXPECT_EQ(joined[2].tick, 60);
  EXPECT_NE(joined[2].text.find("rejoined"), std::string::npos) << joined[2].text;
  const auto summary = run.summary();
  EXPECT_EQ(summary["faults"]["kill"], 1);
  EXPECT_EQ(summary["faults"]["restart"], 1);
  EXPECT_EQ(summary["robots"][1]["status"], "running") << summary.dump(2);
  EXPECT_GE(summary["robots"][1]["missed_deadlines"], 8);
  EXPECT_TRUE(run.leftovers().empty());
}

TEST(Faults, AFreezeFromAToBMissesExactlyThoseTicksAndTwoRunsGiveTheSameFrames) {
  RunSpec spec{test_scenario("two_lanes")};
  // A long deadline: a load stall must not add a missed deadline to one run only.
  spec.sim_args = {"--max-time", "3", "--deadline-ms", "1000", "--lost-timeout", "10", "--fault", "freeze:0:30-34"};
  FleetRun a("faults_freeze_a", spec);
  a.start();
  ASSERT_EQ(a.finish(), 0);
  FleetRun b("faults_freeze_b", spec);
  b.start();
  ASSERT_EQ(b.finish(), 0);
  for (const FleetRun* run : {&a, &b}) {
    std::vector<int64_t> missed;
    for (const auto& e : events_of(*run, fleet::fleet_event_t::MISSED_DEADLINE)) {
      if (e.robot_id == 0) missed.push_back(e.tick);
    }
    EXPECT_EQ(missed, (std::vector<int64_t>{30, 31, 32, 33})) << run->dir();
    EXPECT_EQ(run->summary()["faults"]["freeze"], 1);
    EXPECT_EQ(run->summary()["robots"][0]["status"], "running");
    EXPECT_TRUE(run->leftovers().empty());
  }
  const auto x = world_frames_without_run_id(a.log_path());
  const auto y = world_frames_without_run_id(b.log_path());
  ASSERT_EQ(x.size(), y.size());
  for (size_t i = 0; i < x.size(); ++i) ASSERT_EQ(x[i], y[i]) << "tick " << i;
}

}  // namespace
}  // namespace fleet::testing
