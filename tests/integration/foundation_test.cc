// The first vertical slice end to end: real fleet-sim, fleet-agent and
// lcm-logger processes on a private udpm URL, real log files.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <set>
#include <thread>

#include <fleet/hello_t.hpp>
#include <fleet/run_control_t.hpp>
#include <fleet/scene_t.hpp>
#include <fleet/world_state_t.hpp>
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include "protocol/bus.h"
#include "tests/integration/fleet_run.h"
#include "tools/log/log_reader.h"

namespace fleet::testing {
namespace {

void expect_reached_without_collision(const nlohmann::json& summary) {
  EXPECT_EQ(summary["outcome"], "all_reached") << summary.dump(2);
  for (const auto& robot : summary["robots"]) {
    EXPECT_TRUE(robot["reached_goal"].get<bool>()) << robot.dump();
    EXPECT_EQ(robot["collisions"]["static"], 0) << robot.dump();
    EXPECT_EQ(robot["collisions"]["moving"], 0) << robot.dump();
    EXPECT_EQ(robot["collisions"]["robot"], 0) << robot.dump();
  }
}

void expect_one_world_message_per_tick(const FleetRun& run) {
  const auto frames = log::read_channel<fleet::world_state_t>(run.log_path(), "FLEET_WORLD");
  const int64_t ticks = run.summary()["ticks"].get<int64_t>();
  ASSERT_EQ(static_cast<int64_t>(frames.size()), ticks);
  for (size_t i = 0; i < frames.size(); ++i) ASSERT_EQ(frames[i].tick, static_cast<int64_t>(i));
}

TEST(Foundation, OneRobotReachesTheGoalInEmpty) {
  FleetRun run("empty", {"empty"});
  run.start();
  EXPECT_EQ(run.finish(), 0);
  expect_reached_without_collision(run.summary());
  expect_one_world_message_per_tick(run);
  EXPECT_EQ(run.agent_exit_codes(), std::vector<int>{0}) << "the agent exits by itself at run end";
  EXPECT_TRUE(run.leftovers().empty());
}

TEST(Foundation, OneRobotReachesTheGoalInLShape) {
  FleetRun run("l_shape", {"l_shape", 1});
  run.start();
  EXPECT_EQ(run.finish(), 0);
  expect_reached_without_collision(run.summary());
  EXPECT_TRUE(run.leftovers().empty());
}

TEST(Foundation, AgentStartedBeforeTheWorld) {
  RunSpec spec{"empty"};
  spec.agents_first = true;
  FleetRun run("agent_first", spec);
  run.start();
  EXPECT_EQ(run.finish(), 0);
  expect_reached_without_collision(run.summary());
  EXPECT_TRUE(run.leftovers().empty());
}

TEST(Foundation, AgentStartedAfterTheWorldIsUp) {
  RunSpec spec{"empty"};
  spec.skip_agents = {0};
  FleetRun run("agent_after", spec);
  run.start();
  // Handshake, not a sleep: the world says it is waiting before the agent starts.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (read_file(run.dir() + "/logs/sim.log").find("fleet-sim: run") == std::string::npos) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "fleet-sim never came up";
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  Child agent(run.agent_command(0), run.dir() + "/logs/agent-0.log");
  EXPECT_EQ(run.finish(), 0);
  EXPECT_EQ(agent.wait_for(10.0).value_or(-1), 0);
  expect_reached_without_collision(run.summary());
  EXPECT_TRUE(run.leftovers().empty());
}

TEST(Foundation, TheSceneIsRecordedOnceAndTheFramesCarryOnlyWhatMoves) {
  FleetRun run("scene_split", {"four_cubes", 1, {"--max-time", "6", "--moving", "3"}});
  run.start();
  ASSERT_EQ(run.finish(), 0);
  const auto scenes = log::read_channel<fleet::scene_t>(run.log_path(), "FLEET_SCENE");
  ASSERT_GE(scenes.size(), 2u) << "before the first tick and every 300 ticks";
  const fleet::scene_t& scene = scenes.front();
  EXPECT_EQ(scene.scenario, "four_cubes");
  EXPECT_EQ(scene.num_statics, 4 + 4) << "four walls and the four cubes";
  for (const fleet::body_t& body : scene.statics) EXPECT_EQ(int{body.kind}, int{fleet::body_t::KIND_STATIC});
  EXPECT_EQ(scene.scenario_file, "four_cubes.yaml");
  EXPECT_NE(scene.scenario_text.find("name: four_cubes"), std::string::npos) << "the file's own text";
  EXPECT_EQ(scene.world_args, (std::vector<std::string>{"--agents", "1", "--max-time", "6", "--moving", "3"}));
  EXPECT_EQ(scene.mode, "lockstep");
  const auto frames = log::read_channel<fleet::world_state_t>(run.log_path(), "FLEET_WORLD");
  ASSERT_FALSE(frames.empty());
  for (const auto& frame : frames) {
    EXPECT_EQ(frame.num_bodies, 3 + 1) << "three moving obstacles and the robot, no statics";
    for (const fleet::body_t& body : frame.bodies) ASSERT_NE(int{body.kind}, int{fleet::body_t::KIND_STATIC});
  }
  EXPECT_TRUE(run.leftovers().empty());
}

TEST(Foundation, SameSeedGivesIdenticalWorldSequences) {
  // A generous deadline: on a loaded machine a missed one brakes a robot, which is no fault of
  // lockstep's determinism (the test is about that, not about deadlines).
  RunSpec spec{"l_shape", 1, {"--seed", "3", "--max-time", "20", "--deadline-ms", "1500"}};
  FleetRun first("determinism_a", spec);
  first.start();
  ASSERT_EQ(first.finish(), 0);
  FleetRun second("determinism_b", spec);
  second.start();
  ASSERT_EQ(second.finish(), 0);
  const auto a = world_frames_without_run_id(first.log_path());
  const auto b = world_frames_without_run_id(second.log_path());
  ASSERT_GT(a.size(), 100u);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "FLEET_WORLD differs at tick " << i;
  EXPECT_TRUE(first.leftovers().empty());
  EXPECT_TRUE(second.leftovers().empty());
}

TEST(Foundation, LanesChangeTheTrafficNotTheRun) {
  RunSpec spec{"circle_8", 8, {"--max-time", "20", "--deadline-ms", "1500"}};  // see above
  FleetRun one_url("lanes_none", spec);
  one_url.start();
  ASSERT_EQ(one_url.finish(), 0);
  spec.lanes = 8;  // one UDP port per robot: each agent hears only its own robot
  FleetRun lanes("lanes_eight", spec);
  lanes.start();
  ASSERT_EQ(lanes.finish(), 0);
  const auto a = world_frames_without_run_id(one_url.log_path());
  const auto b = world_frames_without_run_id(lanes.log_path());
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "FLEET_WORLD differs at tick " << i;
  // The logger reads ten sockets; it writes their messages in the order they
  // arrived (LCM's provider, FLEET_LCM_PROVIDER=lcm, promises no such order).
  log::LogReader reader(lanes.log_path());
  log::LogEvent event;
  int64_t previous_us = 0, commands = 0;
  while (reader.next(event)) {
    if (!protocol::lcm_provider_forced()) {
      ASSERT_GE(event.timestamp_us, previous_us) << "event " << event.event_number << " on " << event.channel;
    }
    previous_us = event.timestamp_us;
    if (event.channel.rfind("FLEET_COMMAND_", 0) == 0) ++commands;
  }
  EXPECT_GT(commands, static_cast<int64_t>(a.size())) << "the robots' lanes were recorded";
  EXPECT_TRUE(one_url.leftovers().empty());
  EXPECT_TRUE(lanes.leftovers().empty());
}

// What a process on the control lane (port P) hears of the handshake.
struct ControlLaneEar {
  explicit ControlLaneEar(const std::string& url) : lcm(url) {
    lcm.subscribe("FLEET_HELLO", &ControlLaneEar::on_hello, this);
    lcm.subscribe("FLEET_CONTROL", &ControlLaneEar::on_control, this);
    thread = std::thread([this] {
      while (!stop) lcm.handleTimeout(20);
    });
  }
  ~ControlLaneEar() {
    stop = true;
    thread.join();
  }
  void on_hello(const lcm::ReceiveBuffer*, const std::string&) { ++hellos; }
  void on_control(const lcm::ReceiveBuffer* buffer, const std::string&) {
    fleet::run_control_t msg;
    if (msg.decode(buffer->data, 0, buffer->data_size) < 0) return;
    if (msg.kind == fleet::run_control_t::ANNOUNCE) ++announces;
    if (msg.kind == fleet::run_control_t::WELCOME) ++welcomes;
  }
  lcm::LCM lcm;
  std::atomic<int> hellos{0}, welcomes{0}, announces{0};
  std::atomic<bool> stop{false};
  std::thread thread;
};

// At 1000 robots every process heard every hello and every WELCOME on the control
// lane and the handshake never converged: with lanes, fleet-agent's hello and the
// world's answer travel on the robot's lane, and the control lane hears neither.
TEST(Foundation, WithLanesTheHandshakeTravelsOnTheRobotsLanesNotTheControlLane) {
  RunSpec spec{"circle_8", 8, {"--max-time", "3", "--deadline-ms", "1500"}};
  spec.lanes = 4;  // two robots per lane: each agent also hears its lane-mate's handshake
  FleetRun run("handshake_on_lanes", spec);
  ControlLaneEar ear(run.url());
  run.start();
  ASSERT_EQ(run.finish(), 0);
  EXPECT_GT(ear.announces.load(), 0) << "the ear heard nothing of the run";
  EXPECT_EQ(ear.hellos.load(), 0);
  EXPECT_EQ(ear.welcomes.load(), 0);
  // The handshake happened, on the lanes (the logger records them all): every robot welcomed.
  std::set<int> said_hello;
  for (const auto& h : log::read_channel<fleet::hello_t>(run.log_path(), "FLEET_HELLO")) said_hello.insert(h.robot_id);
  std::set<int> welcomed;
  for (const auto& c : log::read_channel<fleet::run_control_t>(run.log_path(), "FLEET_CONTROL")) {
    if (c.kind == fleet::run_control_t::WELCOME) welcomed.insert(c.robot_id);
  }
  EXPECT_EQ(said_hello.size(), 8u);
  EXPECT_EQ(welcomed.size(), 8u);
  EXPECT_TRUE(run.leftovers().empty());
}

}  // namespace
}  // namespace fleet::testing
