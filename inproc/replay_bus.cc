#include "inproc/replay_bus.h"

#include <stdexcept>
#include <utility>

namespace fleet::inproc {

ReplayBus::ReplayBus(sim::RunBus& outside, int robot_count, RecordedCommands recorded, const Takeover& takeover)
    : outside_(outside),
      recorded_(std::move(recorded)),
      takeover_(takeover),
      said_hello_(static_cast<size_t>(robot_count), false) {
  for (int id : takeover.robots) {
    if (id < 0 || id >= robot_count) {
      throw std::invalid_argument("robot " + std::to_string(id) + " is not in this run (robots 0.." +
                                  std::to_string(robot_count - 1) + ")");
    }
    agents_.emplace(id, agent::RobotAgent(id, takeover.agents.controller, takeover.agents.params));
  }
}

void ReplayBus::publish_sensors(const fleet::robot_sensors_t& msg) {
  const int id = msg.robot_id;
  auto agent = agents_.find(id);
  const fleet::robot_command_t* own = nullptr;
  if (agent != agents_.end()) {
    // A taken-over robot's agent sees every sensor message from the start, so its
    // controller's memory (map, way, stall state) is warm at the takeover.
    try {
      own = agent->second.answer(msg);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument("robot " + std::to_string(id) + ": " + error.what());
    }
  }
  if (live(id, msg.tick)) {
    if (own != nullptr) mail_.post(*own);
    return;
  }
  const auto key = std::make_pair(id, msg.tick);
  const auto recorded = recorded_.commands.find(key);
  if (recorded_.missed.count(key) > 0 || recorded == recorded_.commands.end()) {
    if (recorded == recorded_.commands.end() && recorded_.missed.count(key) == 0) ++unrecorded_;
    silent_.push_back(id);
    return;
  }
  fleet::robot_command_t command = recorded->second;
  command.run_id = msg.run_id;  // the recorded run's id (resim reuses it), whatever the log said
  mail_.post(command);
}

void ReplayBus::publish_control(const fleet::run_control_t& msg) {
  outside_.publish_control(msg);
  if (msg.kind == fleet::run_control_t::ANNOUNCE) {
    for (size_t id = 0; id < said_hello_.size(); ++id) {
      if (said_hello_[id]) continue;
      said_hello_[id] = true;
      const auto agent = agents_.find(static_cast<int>(id));
      mail_.post(in_process_hello(msg, static_cast<int>(id),
                                         agent != agents_.end() ? agent->second.controller_name() : "replay",
                                         takeover_.agents));
    }
  } else if (msg.kind == fleet::run_control_t::WELCOME) {
    const auto agent = agents_.find(msg.robot_id);
    if (agent != agents_.end()) {
      try {
        agent->second.welcome(msg);
      } catch (const std::invalid_argument& error) {
        throw std::invalid_argument("robot " + std::to_string(msg.robot_id) + ": " + error.what());
      }
    }
  }
}

void ReplayBus::wait(int timeout_ms, sim::RunInbox& inbox) {
  if (mail_.empty() && silent_.empty()) {
    outside_.wait(timeout_ms, inbox);
    return;
  }
  mail_.deliver(inbox);
  for (int id : silent_) inbox.on_silent(id);
  silent_.clear();
}

}  // namespace fleet::inproc
