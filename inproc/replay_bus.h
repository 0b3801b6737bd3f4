// tools/fleet resim: a run whose agents are a recorded log. Each robot's
// sensor message of tick t is answered with the command the log holds for
// (robot, t); a tick whose deadline the recorded run missed is answered with
// silence (the coordinator brakes the robot, as it did then). From a takeover
// tick on, chosen robots are handed to in-process agents (agent/robot_agent.h)
// that have seen every sensor message since the start: the counterfactual
// "what if this robot had been driven by another controller from here".
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "agent/robot_agent.h"
#include "inproc/inproc_bus.h"
#include "inproc/local_mail.h"
#include "sim/runner/run_bus.h"

namespace fleet::inproc {

// What a log recorded of the agents: the first command per (robot, tick) and
// the (robot, tick) pairs whose deadline was missed (FLEET_EVENTS).
struct RecordedCommands {
  std::map<std::pair<int, int64_t>, fleet::robot_command_t> commands;
  std::set<std::pair<int, int64_t>> missed;
};

struct Takeover {
  int64_t from_tick{-1};  // -1: no takeover, every robot replays the log
  std::set<int> robots;   // the robots handed to live agents at from_tick
  InprocAgents agents;    // their controller and parameters
};

class ReplayBus : public sim::RunBus {
 public:
  ReplayBus(sim::RunBus& outside, int robot_count, RecordedCommands recorded, const Takeover& takeover);

  void publish_sensors(const fleet::robot_sensors_t& msg) override;
  void publish_world(const fleet::world_state_t& msg) override { outside_.publish_world(msg); }
  void publish_scene(const fleet::scene_t& msg) override { outside_.publish_scene(msg); }
  void publish_event(const fleet::fleet_event_t& msg) override { outside_.publish_event(msg); }
  void publish_control(const fleet::run_control_t& msg) override;
  void wait(int timeout_ms, sim::RunInbox& inbox) override;

  // (robot, tick) pairs the log had no command for and that did not miss their deadline.
  int64_t unrecorded() const { return unrecorded_; }

 private:
  bool live(int robot_id, int64_t tick) const {
    return takeover_.from_tick >= 0 && tick >= takeover_.from_tick && takeover_.robots.count(robot_id) > 0;
  }

  sim::RunBus& outside_;
  RecordedCommands recorded_;
  Takeover takeover_;
  std::map<int, agent::RobotAgent> agents_;  // the robots taken over
  std::vector<bool> said_hello_;
  LocalMail mail_;  // what our robots said, for the next wait
  std::vector<int> silent_;
  int64_t unrecorded_{0};
};

}  // namespace fleet::inproc
