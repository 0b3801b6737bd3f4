#include "inproc/inproc_bus.h"

#include <stdexcept>

namespace fleet::inproc {

fleet::hello_t in_process_hello(const fleet::run_control_t& announce, int robot_id, const std::string& controller,
                                const InprocAgents& agents) {
  fleet::hello_t hello{};
  hello.utime = announce.utime;
  hello.run_id = announce.run_id;
  hello.tick = -1;
  hello.robot_id = static_cast<int32_t>(robot_id);
  hello.controller = controller;
  hello.pid = agents.pid;
  hello.host = agents.host;
  return hello;
}

InprocBus::InprocBus(sim::RunBus& outside, int robot_count, const InprocAgents& agents)
    : outside_(outside), options_(agents), said_hello_(static_cast<size_t>(robot_count), false) {
  robots_.reserve(static_cast<size_t>(robot_count));
  for (int id = 0; id < robot_count; ++id) robots_.emplace_back(id, agents.controller, agents.params);
}

void InprocBus::publish_sensors(const fleet::robot_sensors_t& msg) {
  if (msg.robot_id < 0 || msg.robot_id >= static_cast<int>(robots_.size())) return;
  agent::RobotAgent& robot = robots_[static_cast<size_t>(msg.robot_id)];
  try {
    if (const fleet::robot_command_t* command = robot.answer(msg)) mail_.post(*command);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument("robot " + std::to_string(msg.robot_id) + ": " + error.what());
  }
}

void InprocBus::publish_control(const fleet::run_control_t& msg) {
  outside_.publish_control(msg);
  if (msg.kind == fleet::run_control_t::ANNOUNCE) {
    // Each agent says hello once, as an agent process does until welcomed.
    for (size_t id = 0; id < robots_.size(); ++id) {
      if (said_hello_[id]) continue;
      said_hello_[id] = true;
      mail_.post(in_process_hello(msg, static_cast<int>(id), robots_[id].controller_name(), options_));
    }
  } else if (msg.kind == fleet::run_control_t::WELCOME && msg.robot_id >= 0 &&
             msg.robot_id < static_cast<int>(robots_.size())) {
    try {
      robots_[static_cast<size_t>(msg.robot_id)].welcome(msg);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument("robot " + std::to_string(msg.robot_id) + ": " + error.what());
    }
  }
}

void InprocBus::wait(int timeout_ms, sim::RunInbox& inbox) {
  if (mail_.empty()) {
    outside_.wait(timeout_ms, inbox);  // nothing of ours: whatever the outside brings, or the time
    return;
  }
  mail_.deliver(inbox);
}

}  // namespace fleet::inproc
