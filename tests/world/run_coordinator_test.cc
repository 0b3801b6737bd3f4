// The run coordinator without processes: a scripted bus whose agents answer
// after a delay, freeze, die, come back or misbehave, and a fake clock that
// the bus advances while the coordinator waits. Every case of
// docs/reliability.md's protocol table, in milliseconds of real time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "sim/runner/run_coordinator.h"
#include "tests/world/timed_messages.h"
#include "sim/scenario/scenario_parser.h"

namespace fleet::sim {
namespace {

constexpr int64_t kMs = 1000;

Scenario two_robots(double max_time_s = 4.0) {
  Scenario s = parse_scenario(R"(
name: two
seed: 1
arena: {size_m: [60, 60], walls: true}
robots:
  - {start_m: [-10, -5], goal_m: [10, -5]}
  - {start_m: [-10, 5], goal_m: [10, 5]}
)",
                              "two.yaml");
  s.stepping.max_time_s = max_time_s;
  return s;
}

// `n` robots in rows 4 m apart, each bound 40 m to the right.
Scenario many_robots(int n, double max_time_s) {
  std::string yaml = "name: many\nseed: 1\narena: {size_m: [400, 400], walls: true}\nrobots:\n";
  for (int i = 0; i < n; ++i) {
    const int x = -150 + 4 * (i % 20);
    const int y = -150 + 4 * (i / 20);
    yaml += "  - {start_m: [" + std::to_string(x) + ", " + std::to_string(y) + "], goal_m: [" + std::to_string(x + 40) +
            ", " + std::to_string(y) + "]}\n";
  }
  Scenario s = parse_scenario(yaml, "many.yaml");
  s.stepping.max_time_s = max_time_s;
  return s;
}

// One scripted agent: answers each sensor message `latency` later with a fixed
// forward force, unless frozen or dead.
struct FakeAgent {
  int32_t pid{100};
  int64_t latency_us{1 * kMs};
  // Frozen (a SIGSTOP) for `frozen_for_us` from its first sensor message of `frozen_from_tick`.
  int64_t frozen_from_tick{std::numeric_limits<int64_t>::max()};
  int64_t frozen_for_us{0};
  int64_t frozen_until_us{0};
  int64_t dies_at_tick{std::numeric_limits<int64_t>::max()};
  int64_t hello_again_at_us{-1};  // a restarted agent: hello again at this time
  double forward_force_n{60.0};
  bool welcomed{false};
  bool dead{false};
  int sensors_seen{0};
  std::map<int64_t, int> sensors_per_tick;
};

class FakeBus : public RunBus, public RunClock, public RunConsole {
 public:
  explicit FakeBus(int robots) : agents(static_cast<size_t>(robots)) {
    for (size_t i = 0; i < agents.size(); ++i) agents[i].pid = 100 + static_cast<int32_t>(i);
  }

  // RunClock
  int64_t now_us() override { return now; }
  bool stop_requested() override { return stop_at_us >= 0 && now >= stop_at_us; }
  // RunConsole
  void say(const std::string& line) override { said.push_back(line); }
  void warn(const std::string& line) override { warned.push_back(line); }

  // RunBus
  void publish_sensors(const fleet::robot_sensors_t& msg) override {
    FakeAgent& a = agents.at(static_cast<size_t>(msg.robot_id));
    ++a.sensors_seen;
    ++a.sensors_per_tick[msg.tick];
    if (msg.tick >= a.dies_at_tick) a.dead = true;
    if (a.dead || !a.welcomed) return;
    if (msg.tick == a.frozen_from_tick && a.frozen_until_us == 0) a.frozen_until_us = now + a.frozen_for_us;
    const int64_t at = std::max(now, a.frozen_until_us) + a.latency_us;
    fleet::robot_command_t c;
    c.utime = msg.utime;
    c.run_id = msg.run_id;
    c.tick = msg.tick;
    c.robot_id = msg.robot_id;
    c.forward_force_n = a.forward_force_n;
    c.turn_force_n = 0.0;
    c.linear_damping = 1.0;
    c.mode = fleet::robot_command_t::MODE_FORCE;
    c.behavior = fleet::robot_command_t::BEHAVIOR_GOAL_SEEKING;
    pending.command(at, c);
  }
  void publish_world(const fleet::world_state_t& msg) override { frames.push_back(msg); }
  void publish_scene(const fleet::scene_t& msg) override { scenes.push_back(msg); }
  void publish_event(const fleet::fleet_event_t& msg) override { events.push_back(msg); }
  void publish_control(const fleet::run_control_t& msg) override {
    controls.push_back(msg);
    if (msg.kind == fleet::run_control_t::ANNOUNCE) {
      for (size_t i = 0; i < agents.size(); ++i) {
        if (!agents[i].welcomed && !agents[i].dead) schedule_hello(static_cast<int>(i), msg.run_id);
      }
    } else if (msg.kind == fleet::run_control_t::WELCOME && msg.robot_id >= 0 &&
               msg.robot_id < static_cast<int>(agents.size()) &&
               agents[static_cast<size_t>(msg.robot_id)].pid == msg.pid) {
      agents[static_cast<size_t>(msg.robot_id)].welcomed = true;
    }
  }
  void wait(int timeout_ms, RunInbox& inbox) override {
    const int64_t until = now + timeout_ms * kMs;
    for (size_t i = 0; i < agents.size(); ++i) {  // restarted agents
      FakeAgent& a = agents[i];
      if (a.hello_again_at_us >= 0 && a.hello_again_at_us <= until) {
        a.dead = false;
        a.welcomed = false;
        a.dies_at_tick = std::numeric_limits<int64_t>::max();
        a.pid += 1000;  // a new process
        const int64_t at = std::max(now, a.hello_again_at_us);
        a.hello_again_at_us = -1;
        schedule_hello(static_cast<int>(i), run_id, at);
      }
    }
    now = pending.deliver(now, timeout_ms * kMs, inbox);
  }

  // Delivers a message of the test's own at the next wait.
  void inject_command(const fleet::robot_command_t& c) { pending.command(now, c); }
  void inject_hello(const fleet::hello_t& h, int64_t at = -1) { pending.hello(at < 0 ? now : at, h); }

  int count_events(int8_t kind, int robot = -2) const {
    return static_cast<int>(std::count_if(events.begin(), events.end(), [&](const fleet::fleet_event_t& e) {
      return e.kind == kind && (robot == -2 || e.robot_id == robot);
    }));
  }
  int count_controls(int8_t kind) const {
    return static_cast<int>(std::count_if(controls.begin(), controls.end(),
                                          [&](const fleet::run_control_t& c) { return c.kind == kind; }));
  }

  std::vector<FakeAgent> agents;
  int64_t now{1000000 * kMs};
  int64_t stop_at_us{-1};
  std::string run_id{"abcdef012345"};
  std::vector<fleet::world_state_t> frames;
  std::vector<fleet::scene_t> scenes;
  std::vector<fleet::fleet_event_t> events;
  std::vector<fleet::run_control_t> controls;
  std::vector<std::string> said;
  std::vector<std::string> warned;

 private:
  void schedule_hello(int id, const std::string& rid, int64_t at = -1) {
    fleet::hello_t h{};
    h.run_id = rid;
    h.robot_id = id;
    h.pid = agents[static_cast<size_t>(id)].pid;
    h.host = "host";
    h.controller = "scripted";
    h.tick = -1;
    pending.hello(at < 0 ? now + agents[static_cast<size_t>(id)].latency_us : at, h);
  }
  testing::TimedMessages pending;
};

ProcessOptions options(const FakeBus& bus) {
  ProcessOptions o;
  o.lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  o.run_id = bus.run_id;
  return o;
}

struct Outcome {
  int code;
  RunFacts facts;
};

Outcome run(const Scenario& scenario, FakeBus& bus, const ProcessOptions& o) {
  RunCoordinator coordinator(scenario, o, bus, bus, bus);
  const int code = coordinator.run();
  return {code, coordinator.facts()};
}

TEST(RunCoordinator, EveryTickIsAnsweredOnceAndOneWorldFrameIsPublishedPerTick) {
  const Scenario s = two_robots(2.0);
  FakeBus bus(2);
  const Outcome out = run(s, bus, options(bus));
  EXPECT_EQ(out.code, kExitCompleted);
  EXPECT_EQ(out.facts.outcome, "timeout");
  EXPECT_EQ(out.facts.ticks, 120);
  ASSERT_EQ(bus.frames.size(), 120u);
  for (size_t i = 0; i < bus.frames.size(); ++i) EXPECT_EQ(bus.frames[i].tick, static_cast<int64_t>(i));
  EXPECT_EQ(bus.agents[0].sensors_seen, 120);
  EXPECT_EQ(out.facts.resent_sensors, 0);
  EXPECT_EQ(bus.count_controls(fleet::run_control_t::WELCOME), 2);
  EXPECT_EQ(bus.count_controls(fleet::run_control_t::START), 1);
  EXPECT_EQ(bus.count_controls(fleet::run_control_t::STOP), 3);
  EXPECT_GT(bus.frames.back().robots[0].speed_mps, 0.5f);  // the commands were applied
}

TEST(RunCoordinator, ALateAnswerIsReSentForAndTheFramesEqualAPromptRun) {
  const Scenario s = two_robots(2.0);
  FakeBus prompt(2);
  run(s, prompt, options(prompt));
  FakeBus late(2);
  late.agents[1].frozen_from_tick = 20;  // frozen 100 ms, under the 250 ms deadline
  late.agents[1].frozen_for_us = 100 * kMs;
  const Outcome out = run(s, late, options(late));
  EXPECT_GT(out.facts.resent_sensors, 0);
  ASSERT_EQ(prompt.frames.size(), late.frames.size());
  for (size_t i = 0; i < prompt.frames.size(); ++i) {
    ASSERT_EQ(prompt.frames[i].robots[1].speed_mps, late.frames[i].robots[1].speed_mps) << "tick " << i;
  }
  EXPECT_EQ(late.count_events(fleet::fleet_event_t::MISSED_DEADLINE), 0);
}

TEST(RunCoordinator, ATickWhoseAnswersKeepComingIsNotReSentEvenWhenItTakesLongerThanTheRetry) {
  // 50 agents answering 1, 2, ... 50 ms after their sensors, as 1000 agents on 2 cores do
  // over a longer span: the exchange never stalls for the 20 ms retry, so nothing is re-sent.
  const Scenario s = many_robots(50, 0.5);
  FakeBus bus(50);
  for (size_t i = 0; i < bus.agents.size(); ++i) bus.agents[i].latency_us = static_cast<int64_t>(i + 1) * kMs;
  const Outcome out = run(s, bus, options(bus));
  EXPECT_EQ(out.code, kExitCompleted);
  EXPECT_EQ(out.facts.ticks, 30);
  EXPECT_EQ(out.facts.resent_sensors, 0);
  for (const FakeAgent& a : bus.agents) EXPECT_EQ(a.sensors_seen, 30);  // one sensor message per tick
  EXPECT_EQ(bus.count_events(fleet::fleet_event_t::MISSED_DEADLINE), 0);
}

TEST(RunCoordinator, AStalledTickIsReSentWithBackoffNotEveryRetryUntilTheAnswerComes) {
  const Scenario s = two_robots(1.0);
  FakeBus bus(2);
  bus.agents[1].frozen_from_tick = 20;
  bus.agents[1].frozen_for_us = 1500 * kMs;
  ProcessOptions o = options(bus);
  o.deadline_ms = 2000.0;
  o.lost_timeout_s = 4.0;
  const Outcome out = run(s, bus, o);
  // Re-sent 20, 60, 140, 300, 620, 940, 1260 ms into the stall (the gap doubles to 16
  // retries), not 75 times at every 20 ms; and still answered within the deadline.
  EXPECT_GE(bus.agents[1].sensors_per_tick[20], 6);
  EXPECT_LE(bus.agents[1].sensors_per_tick[20], 9);
  EXPECT_EQ(bus.count_events(fleet::fleet_event_t::MISSED_DEADLINE), 0);
  EXPECT_EQ(out.facts.ticks, 60);
  EXPECT_EQ(bus.agents[0].sensors_per_tick[20], 1);  // the prompt agent was not re-sent to
}

TEST(RunCoordinator, NoAnswerByTheDeadlineBrakesTheRobotAndCountsAMissedDeadline) {
  const Scenario s = two_robots(2.0);
  FakeBus bus(2);
  bus.agents[0].frozen_from_tick = 20;
  bus.agents[0].frozen_for_us = 700 * kMs;  // past the deadline, under the lost timeout
  const Outcome out = run(s, bus, options(bus));
  const int missed = bus.count_events(fleet::fleet_event_t::MISSED_DEADLINE, 0);
  EXPECT_GE(missed, 1);
  EXPECT_LE(missed, 3);
  EXPECT_EQ(bus.count_events(fleet::fleet_event_t::AGENT_LOST), 0);
  EXPECT_EQ(out.facts.outcome, "timeout");
}

TEST(RunCoordinator, ASilentAgentIsLostAfterTheLostTimeoutAndTheOtherGoesOn) {
  const Scenario s = two_robots(8.0);
  FakeBus bus(2);
  bus.agents[1].dies_at_tick = 30;
  bus.agents[0].forward_force_n = 5.0;  // robot 0 must not arrive before the end
  ProcessOptions o = options(bus);
  const Outcome out = run(s, bus, o);
  EXPECT_EQ(bus.count_events(fleet::fleet_event_t::AGENT_LOST, 1), 1);
  EXPECT_EQ(bus.count_events(fleet::fleet_event_t::AGENT_LOST, 0), 0);
  // Lost at the first missed deadline after 2 s of silence: 2 s / 250 ms = 8 deadlines, +-1.
  const int missed = bus.count_events(fleet::fleet_event_t::MISSED_DEADLINE, 1);
  EXPECT_GE(missed, 8);
  EXPECT_LE(missed, 10);
  EXPECT_EQ(out.facts.ticks, 480);  // the run went on to its end
  const auto& last = bus.frames.back().robots;
  EXPECT_EQ(int{last[1].status}, int{fleet::robot_state_t::STATUS_LOST});
  EXPECT_EQ(int{last[0].status}, int{fleet::robot_state_t::STATUS_RUNNING});
  EXPECT_LT(bus.agents[1].sensors_per_tick.rbegin()->first, 479);  // a lost robot hears no more sensors
}

TEST(RunCoordinator, EveryAgentLostWaitsForARejoinThenGoesOn) {
  const Scenario s = two_robots(1.0);
  FakeBus bus(1);
  Scenario one = s;
  one.robots.resize(1);
  bus.agents[0].dies_at_tick = 10;
  bus.agents[0].hello_again_at_us = bus.now + 6000 * kMs;  // after it is lost (2 s), before 10 s
  const Outcome out = run(one, bus, options(bus));
  EXPECT_EQ(bus.count_events(fleet::fleet_event_t::AGENT_LOST, 0), 1);
  int rejoined = 0;
  for (const auto& e : bus.events) rejoined += e.text.rfind("rejoined", 0) == 0;
  EXPECT_EQ(rejoined, 1);
  EXPECT_EQ(out.facts.outcome, "timeout");
  EXPECT_EQ(out.facts.ticks, 60);
  EXPECT_TRUE(std::any_of(bus.warned.begin(), bus.warned.end(),
                          [](const std::string& w) { return w.find("waiting 10 s for one to rejoin") != std::string::npos; }));
}

TEST(RunCoordinator, EveryAgentLostAndNoneBackAbortsAfterTheRejoinTimeout) {
  Scenario one = two_robots(4.0);
  one.robots.resize(1);
  FakeBus bus(1);
  bus.agents[0].dies_at_tick = 5;
  const Outcome out = run(one, bus, options(bus));
  EXPECT_EQ(out.code, kExitAborted);
  EXPECT_EQ(out.facts.outcome, "aborted");
  EXPECT_NE(out.facts.abort_reason.find("lost its agent"), std::string::npos);
}

TEST(RunCoordinator, AnAgentThatNeverSaysHelloAbortsTheRunNamingTheRobot) {
  const Scenario s = two_robots(1.0);
  FakeBus bus(2);
  bus.agents[1].dead = true;
  ProcessOptions o = options(bus);
  o.hello_timeout_s = 3.0;
  const Outcome out = run(s, bus, o);
  EXPECT_EQ(out.code, kExitAborted);
  EXPECT_NE(out.facts.abort_reason.find("robots 1 never said hello"), std::string::npos) << out.facts.abort_reason;
  EXPECT_TRUE(bus.frames.empty());
}

TEST(RunCoordinator, ASecondAgentForTheSameRobotIsRefused) {
  const Scenario s = two_robots(1.0);
  FakeBus bus(2);
  fleet::hello_t intruder{};
  intruder.run_id = bus.run_id;
  intruder.robot_id = 0;
  intruder.pid = 999;
  intruder.host = "elsewhere";
  bus.inject_hello(intruder, bus.now + 20 * kMs);  // after robot 0's own agent joined
  const Outcome out = run(s, bus, options(bus));
  int refused = 0;
  for (const auto& c : bus.controls) refused += c.kind == fleet::run_control_t::REFUSE && c.pid == 999;
  EXPECT_EQ(refused, 1);
  EXPECT_EQ(bus.count_events(fleet::fleet_event_t::AGENT_REFUSED, 0), 1);
  EXPECT_EQ(bus.count_events(fleet::fleet_event_t::AGENT_LOST), 0);
  EXPECT_EQ(bus.agents[0].sensors_seen, 60);  // the first agent still drives it
  EXPECT_EQ(out.facts.outcome, "timeout");
}

TEST(RunCoordinator, ForeignStaleNanAndUndecodableMessagesAreCountedByReason) {
  const Scenario s = two_robots(0.5);
  FakeBus bus(2);
  fleet::robot_command_t foreign;
  foreign.run_id = "ffffffffffff";
  foreign.robot_id = 0;
  foreign.tick = 0;
  foreign.mode = fleet::robot_command_t::MODE_FORCE;
  fleet::robot_command_t nan = foreign;
  nan.run_id = bus.run_id;
  nan.forward_force_n = std::nan("");
  nan.tick = 0;
  fleet::robot_command_t unknown = nan;
  unknown.forward_force_n = 1.0;
  unknown.robot_id = 7;
  fleet::hello_t stranger{};
  stranger.run_id = "ffffffffffff";
  stranger.robot_id = 0;
  bus.inject_command(foreign);
  bus.inject_command(nan);
  bus.inject_command(unknown);
  bus.inject_hello(stranger);
  const Outcome out = run(s, bus, options(bus));
  const auto& by = out.facts.rejected.by_reason;
  EXPECT_EQ(by[static_cast<size_t>(Rejection::kForeignRun)], 2);
  EXPECT_GE(by[static_cast<size_t>(Rejection::kNonFinite)] + by[static_cast<size_t>(Rejection::kFutureTick)] +
                by[static_cast<size_t>(Rejection::kStaleTick)],
            1);
  EXPECT_EQ(by[static_cast<size_t>(Rejection::kUnknownRobot)], 1);
  EXPECT_EQ(out.facts.outcome, "timeout");
}

TEST(RunCoordinator, AnAgentWhoseRobotArrivedHearsHeartbeatsUntilTheEnd) {
  Scenario s = two_robots(6.0);
  s.robots[0].goal_m = s.robots[0].start_m + Eigen::Vector2d(1.0, 0.0);  // reached at once
  FakeBus bus(2);
  bus.agents[1].forward_force_n = 0.0;  // robot 1 never arrives
  bus.agents[1].latency_us = 20 * kMs;  // 360 ticks: about 7 s of wall clock
  const Outcome out = run(s, bus, options(bus));
  EXPECT_EQ(bus.agents[0].sensors_seen, 1);  // tick 0 only: then it has arrived
  EXPECT_GE(bus.count_controls(fleet::run_control_t::HEARTBEAT), 10);  // 6 s at one per 0.5 s
  EXPECT_EQ(out.facts.outcome, "timeout");
}

TEST(RunCoordinator, ASignalStopsTheRunAsAborted) {
  const Scenario s = two_robots(4.0);
  FakeBus bus(2);
  bus.stop_at_us = bus.now + 100 * kMs;  // about tick 100
  const Outcome out = run(s, bus, options(bus));
  EXPECT_EQ(out.code, kExitAborted);
  EXPECT_EQ(out.facts.abort_reason, "stopped by a signal");
  EXPECT_EQ(bus.count_controls(fleet::run_control_t::STOP), 3);
}

TEST(RunCoordinator, WelcomeCarriesTheLaneAndThePhysics) {
  const Scenario s = two_robots(0.2);
  FakeBus bus(2);
  ProcessOptions o = options(bus);
  o.lanes = 2;
  run(s, bus, o);
  std::vector<std::string> lanes;
  for (const auto& c : bus.controls) {
    if (c.kind != fleet::run_control_t::WELCOME) continue;
    lanes.push_back(c.lane_url);
    EXPECT_DOUBLE_EQ(c.physics.mass_kg, s.robot_body.mass_kg);
    EXPECT_DOUBLE_EQ(c.physics.control_dt_s, 1.0 / s.stepping.control_rate_hz);
  }
  ASSERT_EQ(lanes.size(), 2u);
  EXPECT_NE(lanes[0], lanes[1]);
  EXPECT_NE(lanes[0].find(":7669"), std::string::npos) << lanes[0];
}

}  // namespace
}  // namespace fleet::sim
