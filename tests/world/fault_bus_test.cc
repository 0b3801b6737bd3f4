// The fault bus (sim/runner/fault_bus.h) around a scripted bus, driving the
// real run coordinator with a fake clock: message faults leave the frames of a
// clean run, the same seed gives the same faults, a killed agent is lost at
// tick A + 7, a restart rejoins at its tick, a freeze costs exactly its ticks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sim/runner/fault_bus.h"
#include "sim/runner/run_coordinator.h"
#include "tests/world/timed_messages.h"
#include "sim/scenario/scenario_parser.h"

namespace fleet::sim {
namespace {

constexpr int64_t kMs = 1000;

Scenario two_robots(uint64_t seed = 1) {
  Scenario s = parse_scenario(R"(
name: two
arena: {size_m: [60, 60], walls: true}
robots:
  - {start_m: [-10, -5], goal_m: [10, -5]}
  - {start_m: [-10, 5], goal_m: [10, 5]}
)",
                              "two.yaml");
  s.seed = seed;
  s.stepping.max_time_s = 3.0;  // 180 ticks
  return s;
}

// Agents that answer each sensor message 1 ms later with a force that depends
// on the reading (so a wrong or missing answer shows in the frames); they can
// be stopped, continued, killed and restarted as the fault bus asks.
class ScriptedBus : public RunBus, public RunClock, public AgentControl {
 public:
  struct Agent {
    int32_t pid{};
    bool welcomed{false};
    bool frozen{false};
    bool dead{false};
    int64_t hello_at_us{-1};
    std::vector<fleet::robot_sensors_t> unread;  // while frozen
  };
  explicit ScriptedBus(int robots) : agents(static_cast<size_t>(robots)) {
    for (size_t i = 0; i < agents.size(); ++i) agents[i].pid = 100 + static_cast<int32_t>(i);
  }

  int64_t now_us() override { return now; }
  bool stop_requested() override { return false; }

  bool act(AgentAction action, int robot, int32_t pid, const std::string& host, int64_t tick, std::string*) override {
    acts.push_back({action, robot, pid, tick});
    EXPECT_EQ(host, "host");
    Agent& a = agents.at(static_cast<size_t>(robot));
    if (action == AgentAction::kStop) a.frozen = true;
    if (action == AgentAction::kKill) a.dead = true;
    if (action == AgentAction::kContinue) {
      a.frozen = false;
      for (const auto& msg : a.unread) answer(msg);
      a.unread.clear();
    }
    if (action == AgentAction::kRestart) {
      if (!restarts) return true;  // asked, but nobody starts it
      a = Agent{};
      a.pid = 1000 + robot;
      a.hello_at_us = now + 100 * kMs;  // the launcher starts a new process
    }
    return true;
  }

  void publish_sensors(const fleet::robot_sensors_t& msg) override {
    Agent& a = agents.at(static_cast<size_t>(msg.robot_id));
    ++sensors_sent;
    if (a.dead || !a.welcomed) return;
    if (a.frozen) {
      a.unread.push_back(msg);
      return;
    }
    answer(msg);
  }
  void publish_world(const fleet::world_state_t& msg) override { frames.push_back(msg); }
  void publish_scene(const fleet::scene_t&) override {}
  void publish_event(const fleet::fleet_event_t& msg) override { events.push_back(msg); }
  void publish_control(const fleet::run_control_t& msg) override {
    if (msg.kind == fleet::run_control_t::HEARTBEAT) heartbeats.push_back(now);
    if (msg.kind == fleet::run_control_t::ANNOUNCE) {
      for (size_t i = 0; i < agents.size(); ++i) {
        if (!agents[i].welcomed && !agents[i].dead && agents[i].hello_at_us < 0) hello(static_cast<int>(i), now + kMs);
      }
    }
    if (msg.kind == fleet::run_control_t::WELCOME && agents.at(static_cast<size_t>(msg.robot_id)).pid == msg.pid) {
      agents[static_cast<size_t>(msg.robot_id)].welcomed = true;
    }
  }
  void wait(int timeout_ms, RunInbox& inbox) override {
    for (size_t i = 0; i < agents.size(); ++i) {
      if (agents[i].hello_at_us >= 0) {
        hello(static_cast<int>(i), agents[i].hello_at_us);
        agents[i].hello_at_us = -1;
      }
    }
    now = pending.deliver(now, timeout_ms * kMs, inbox);
  }

  int count(int8_t kind, int robot = -2) const {
    return static_cast<int>(std::count_if(events.begin(), events.end(), [&](const fleet::fleet_event_t& e) {
      return e.kind == kind && (robot == -2 || e.robot_id == robot);
    }));
  }
  std::vector<int64_t> ticks_of(int8_t kind, int robot) const {
    std::vector<int64_t> out;
    for (const auto& e : events) {
      if (e.kind == kind && e.robot_id == robot) out.push_back(e.tick);
    }
    return out;
  }

  struct Act {
    AgentAction action;
    int robot;
    int32_t pid;
    int64_t tick;
  };
  std::vector<Agent> agents;
  int64_t now{1000000 * kMs};
  std::string run_id{"abcdef012345"};
  std::vector<fleet::world_state_t> frames;
  std::vector<fleet::fleet_event_t> events;
  std::vector<Act> acts;
  int64_t sensors_sent{0};
  bool restarts{true};
  std::vector<int64_t> heartbeats;  // when

 private:
  void answer(const fleet::robot_sensors_t& msg) {
    fleet::robot_command_t c;
    c.utime = msg.utime;
    c.run_id = msg.run_id;
    c.tick = msg.tick;
    c.robot_id = msg.robot_id;
    c.forward_force_n = 40.0 + 5.0 * std::sin(msg.x_m + msg.tick);  // depends on what it read
    c.turn_force_n = std::cos(msg.y_m);
    c.linear_damping = 1.0;
    c.mode = fleet::robot_command_t::MODE_FORCE;
    c.behavior = fleet::robot_command_t::BEHAVIOR_GOAL_SEEKING;
    pending.command(now + kMs, c);
  }
  void hello(int id, int64_t at) {
    fleet::hello_t h{};
    h.run_id = run_id;
    h.robot_id = id;
    h.pid = agents[static_cast<size_t>(id)].pid;
    h.host = "host";
    h.controller = "scripted";
    h.tick = -1;
    pending.hello(at, h);
  }
  testing::TimedMessages pending;
};

struct Outcome {
  RunFacts facts;
  FaultCounts counts;
};

Outcome run(const Scenario& scenario, ScriptedBus& bus, const std::vector<std::string>& specs) {
  std::vector<FaultSpec> faults;
  for (const auto& text : specs) faults.push_back(parse_fault_spec(text));
  ProcessOptions o;
  o.lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  o.run_id = bus.run_id;
  FaultBusOptions fo;
  fo.seed = scenario.seed;
  fo.run_id = o.run_id;
  fo.robot_count = static_cast<int>(scenario.robots.size());
  FaultBus faulty(bus, faults, fo, bus, bus);
  struct Quiet : RunConsole {
    void say(const std::string&) override {}
    void warn(const std::string&) override {}
  } console;
  RunCoordinator coordinator(scenario, o, faulty, bus, console);
  coordinator.run();
  return {coordinator.facts(), faulty.counts()};
}

void expect_same_frames(const ScriptedBus& a, const ScriptedBus& b) {
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (size_t i = 0; i < a.frames.size(); ++i) {
    for (size_t r = 0; r < a.frames[i].robots.size(); ++r) {
      ASSERT_EQ(a.frames[i].robots[r].speed_mps, b.frames[i].robots[r].speed_mps) << "tick " << i << " robot " << r;
      ASSERT_EQ(a.frames[i].robots[r].status, b.frames[i].robots[r].status) << "tick " << i << " robot " << r;
    }
    for (size_t k = 0; k < a.frames[i].bodies.size(); ++k) {
      ASSERT_EQ(a.frames[i].bodies[k].x_m, b.frames[i].bodies[k].x_m) << "tick " << i;
      ASSERT_EQ(a.frames[i].bodies[k].yaw_rad, b.frames[i].bodies[k].yaw_rad) << "tick " << i;
    }
  }
}

const std::vector<std::string> kMessageFaults = {
    "drop:FLEET_SENSORS_0:20%", "delay:FLEET_SENSORS_1:3:20%", "duplicate:FLEET_SENSORS_*:20%",
    "reorder:FLEET_SENSORS_*:20%", "drop:FLEET_COMMAND_1:20%",  "delay:FLEET_COMMAND_0:2:20%",
    "duplicate:FLEET_COMMAND_*:20%", "reorder:FLEET_COMMAND_*:20%"};

TEST(FaultBus, MessageFaultsLeaveTheFramesOfACleanRun) {
  const Scenario s = two_robots();
  ScriptedBus clean(2);
  const Outcome c = run(s, clean, {});
  ScriptedBus faulty(2);
  const Outcome f = run(s, faulty, kMessageFaults);
  EXPECT_EQ(c.facts.ticks, 180);
  expect_same_frames(clean, faulty);
  EXPECT_GT(f.counts.drop, 10);
  EXPECT_GT(f.counts.delay, 10);
  EXPECT_GT(f.counts.duplicate, 10);
  EXPECT_GT(f.counts.reorder, 10);
  EXPECT_EQ(faulty.count(fleet::fleet_event_t::FAULT),
            f.counts.drop + f.counts.delay + f.counts.duplicate + f.counts.reorder);
  EXPECT_EQ(faulty.count(fleet::fleet_event_t::MISSED_DEADLINE), 0);
  EXPECT_GT(f.facts.resent_sensors, 0);  // lockstep recovered what was lost
  EXPECT_EQ(clean.count(fleet::fleet_event_t::FAULT), 0);
}

TEST(FaultBus, TheSameSeedGivesTheSameFaultsAnotherSeedOthers) {
  const auto fault_texts = [](const ScriptedBus& bus) {
    std::vector<std::string> out;
    for (const auto& e : bus.events) {
      if (e.kind == fleet::fleet_event_t::FAULT) out.push_back(std::to_string(e.tick) + " " + e.text);
    }
    return out;
  };
  ScriptedBus a(2), b(2), other(2);
  run(two_robots(7), a, kMessageFaults);
  b.now += 12345 * kMs;  // another start time: the draws do not depend on the clock
  run(two_robots(7), b, kMessageFaults);
  run(two_robots(8), other, kMessageFaults);
  EXPECT_EQ(fault_texts(a), fault_texts(b));
  EXPECT_NE(fault_texts(a), fault_texts(other));
  EXPECT_FALSE(fault_texts(a).empty());
  expect_same_frames(a, b);
}

TEST(FaultBus, EveryMessageOfAChannelDroppedStillRecoversByReSending) {
  ScriptedBus clean(2), faulty(2);
  run(two_robots(), clean, {});
  const Outcome f = run(two_robots(), faulty, {"drop:FLEET_SENSORS_*:100%", "drop:FLEET_COMMAND_*:100%"});
  expect_same_frames(clean, faulty);
  EXPECT_EQ(f.counts.drop, 2 * 2 * 180);  // the first of each (channel, tick); the re-sends go through
}

TEST(FaultBus, AKilledAgentIsLostAtTickAPlusSevenAndTheOtherGoesOn) {
  ScriptedBus bus(2);
  const Outcome r = run(two_robots(), bus, {"kill:1:40"});
  EXPECT_EQ(r.counts.kill, 1);
  ASSERT_EQ(bus.acts.size(), 1u);
  EXPECT_EQ(bus.acts[0].tick, 40);
  EXPECT_EQ(bus.acts[0].pid, 101);
  const std::vector<int64_t> missed = bus.ticks_of(fleet::fleet_event_t::MISSED_DEADLINE, 1);
  ASSERT_EQ(missed.size(), 8u);  // lost at its 8th missed deadline: 2 s / 250 ms
  EXPECT_EQ(missed.front(), 40);
  EXPECT_EQ(bus.ticks_of(fleet::fleet_event_t::AGENT_LOST, 1), std::vector<int64_t>{47});
  EXPECT_EQ(bus.count(fleet::fleet_event_t::AGENT_LOST, 0), 0);
  EXPECT_EQ(r.facts.ticks, 180);
  EXPECT_EQ(int{bus.frames.back().robots[1].status}, int{fleet::robot_state_t::STATUS_LOST});
}

TEST(FaultBus, ARestartedAgentRejoinsAtItsTick) {
  ScriptedBus bus(2);
  const Outcome r = run(two_robots(), bus, {"kill:1:40:restart=60"});
  EXPECT_EQ(r.counts.kill, 1);
  EXPECT_EQ(r.counts.restart, 1);
  std::vector<int64_t> joined = bus.ticks_of(fleet::fleet_event_t::AGENT_JOINED, 1);
  ASSERT_EQ(joined.size(), 2u);
  EXPECT_EQ(joined[1], 60);  // the boundary waited for its hello
  EXPECT_EQ(int{bus.frames.back().robots[1].status}, int{fleet::robot_state_t::STATUS_RUNNING});
  EXPECT_EQ(bus.ticks_of(fleet::fleet_event_t::MISSED_DEADLINE, 1).size(), 8u);  // ticks 40..47, then lost
  ScriptedBus again(2);
  run(two_robots(), again, {"kill:1:40:restart=60"});
  expect_same_frames(bus, again);
}

TEST(FaultBus, ARestartThatNeverSaysHelloHoldsTheBoundaryThreeSecondsWithHeartbeats) {
  ScriptedBus bus(2);
  bus.restarts = false;
  const Outcome r = run(two_robots(), bus, {"kill:1:40:restart=60"});
  EXPECT_EQ(r.facts.ticks, 180);
  EXPECT_EQ(int{bus.frames.back().robots[1].status}, int{fleet::robot_state_t::STATUS_LOST});
  EXPECT_EQ(bus.ticks_of(fleet::fleet_event_t::AGENT_JOINED, 1).size(), 1u);
  int64_t longest_gap_us = 0;
  for (size_t i = 1; i < bus.heartbeats.size(); ++i) {
    longest_gap_us = std::max(longest_gap_us, bus.heartbeats[i] - bus.heartbeats[i - 1]);
  }
  EXPECT_LE(longest_gap_us, 600 * kMs) << "the agents must not hear silence while the boundary is held";
  EXPECT_GE(r.facts.wall_time_s, 3.0);
}

TEST(FaultBus, ARestartWithoutAKillThatHappenedIsNotAsked) {
  ScriptedBus bus(2);
  struct Refuses : AgentControl {
    bool act(AgentAction action, int, int32_t, const std::string&, int64_t, std::string* why) override {
      actions.push_back(action);
      *why = "another host";
      return false;
    }
    std::vector<AgentAction> actions;
  } refuses;
  FaultBusOptions fo;
  fo.run_id = bus.run_id;
  fo.robot_count = 2;
  FaultBus faulty(bus, {parse_fault_spec("kill:1:40:restart=60")}, fo, refuses, bus);
  ProcessOptions o;
  o.lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  o.run_id = bus.run_id;
  struct Quiet : RunConsole {
    void say(const std::string&) override {}
    void warn(const std::string&) override {}
  } console;
  const Scenario s = two_robots();
  RunCoordinator coordinator(s, o, faulty, bus, console);
  coordinator.run();
  EXPECT_EQ(refuses.actions, std::vector<AgentAction>{AgentAction::kKill});
  EXPECT_EQ(faulty.counts().kill, 0);
  EXPECT_EQ(faulty.counts().restart, 0);
  int not_done = 0;
  for (const auto& e : bus.events) {
    if (e.kind == fleet::fleet_event_t::FAULT && e.text.find("not done") != std::string::npos) ++not_done;
  }
  EXPECT_EQ(not_done, 2);
}

TEST(FaultBus, AFreezeMissesExactlyItsTicksAndIsThawed) {
  ScriptedBus bus(2);
  const Outcome r = run(two_robots(), bus, {"freeze:0:50-55"});
  EXPECT_EQ(r.counts.freeze, 1);
  ASSERT_EQ(bus.acts.size(), 2u);
  EXPECT_EQ(bus.acts[0].action, AgentAction::kStop);
  EXPECT_EQ(bus.acts[1].action, AgentAction::kContinue);
  EXPECT_EQ(bus.acts[1].tick, 55);
  EXPECT_EQ(bus.ticks_of(fleet::fleet_event_t::MISSED_DEADLINE, 0), (std::vector<int64_t>{50, 51, 52, 53, 54}));
  EXPECT_EQ(bus.count(fleet::fleet_event_t::AGENT_LOST), 0);
  ScriptedBus again(2);
  run(two_robots(), again, {"freeze:0:50-55"});
  expect_same_frames(bus, again);
}

TEST(FaultBus, AnAgentStillFrozenAtTheEndIsThawed) {
  ScriptedBus bus(2);
  run(two_robots(), bus, {"freeze:0:170-400"});
  ASSERT_EQ(bus.acts.size(), 2u);
  EXPECT_EQ(bus.acts[1].action, AgentAction::kContinue);
  EXPECT_FALSE(bus.agents[0].frozen);
}

}  // namespace
}  // namespace fleet::sim
