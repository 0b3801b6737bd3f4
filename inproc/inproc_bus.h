// fleet-sim --inproc: every robot's agent runs inside the world process. The
// bus hands each sensor message to that robot's RobotAgent (agent/robot_agent.h,
// the same code fleet-agent runs) and its command back to the coordinator; the
// rest (FLEET_WORLD, FLEET_EVENTS, FLEET_CONTROL) goes on to the outside bus,
// so loggers and viewers see the run as they would with agent processes.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "agent/robot_agent.h"
#include "inproc/local_mail.h"
#include "sim/runner/run_bus.h"

namespace fleet::inproc {

struct InprocAgents {
  std::optional<std::string> controller;  // set: overrides the scenario's (fleet-agent --controller)
  std::map<std::string, double> params;   // applied after the world's (fleet-agent --param)
  int32_t pid{};                          // the hello's pid and host: the world process's
  std::string host;
};

// The hello an in-process agent says for `robot_id` on hearing `announce`.
fleet::hello_t in_process_hello(const fleet::run_control_t& announce, int robot_id, const std::string& controller,
                                const InprocAgents& agents);

class InprocBus : public sim::RunBus {
 public:
  // Throws std::invalid_argument (from a robot's WELCOME or first sensor message)
  // for a bad controller name, parameter or ray layout.
  InprocBus(sim::RunBus& outside, int robot_count, const InprocAgents& agents);

  void publish_sensors(const fleet::robot_sensors_t& msg) override;
  void publish_world(const fleet::world_state_t& msg) override { outside_.publish_world(msg); }
  void publish_scene(const fleet::scene_t& msg) override { outside_.publish_scene(msg); }
  void publish_event(const fleet::fleet_event_t& msg) override { outside_.publish_event(msg); }
  void publish_control(const fleet::run_control_t& msg) override;
  void wait(int timeout_ms, sim::RunInbox& inbox) override;

 private:
  sim::RunBus& outside_;
  InprocAgents options_;
  std::vector<agent::RobotAgent> robots_;
  std::vector<bool> said_hello_;
  LocalMail mail_;  // what our robots said, for the next wait
};

}  // namespace fleet::inproc
