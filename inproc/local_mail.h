// What robots inside the world process said since the coordinator last
// waited (their hellos, their commands), delivered to it in that order on its
// next wait: the in-process buses' side of RunBus::wait.
#pragma once

#include <deque>

#include <fleet/hello_t.hpp>
#include <fleet/robot_command_t.hpp>

#include "sim/runner/run_bus.h"

namespace fleet::inproc {

class LocalMail {
 public:
  void post(const fleet::hello_t& hello) { hellos_.push_back(hello); }
  void post(const fleet::robot_command_t& command) { commands_.push_back(command); }
  bool empty() const { return hellos_.empty() && commands_.empty(); }

  // The hellos first (the coordinator may WELCOME at once: that posts nothing
  // here), then the commands.
  void deliver(sim::RunInbox& inbox) {
    while (!hellos_.empty()) {
      const fleet::hello_t hello = hellos_.front();
      hellos_.pop_front();
      inbox.on_hello(hello);
    }
    while (!commands_.empty()) {
      const fleet::robot_command_t command = commands_.front();
      commands_.pop_front();
      inbox.on_command(command, command.robot_id);
    }
  }

 private:
  std::deque<fleet::hello_t> hellos_;
  std::deque<fleet::robot_command_t> commands_;
};

}  // namespace fleet::inproc
