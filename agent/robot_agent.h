// One robot's side of the lockstep protocol without any I/O: the WELCOME that
// makes the controller, and the answer to each sensor message (a re-sent tick
// gets the same answer, a stale one none). fleet-agent wires it to LCM;
// fleet-sim --inproc calls it directly, so both compute the same commands.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <fleet/robot_command_t.hpp>
#include <fleet/robot_sensors_t.hpp>
#include <fleet/run_control_t.hpp>

#include "agent/controller/controller.h"

namespace fleet::agent {

// Makes the controller once the world has welcomed the agent; throws
// std::invalid_argument for a bad name or parameters.
using ControllerFactory = std::function<std::unique_ptr<Controller>(const std::string& name, const ControllerParams&)>;

inline constexpr const char* kDefaultController = "fleet";

class RobotAgent {
 public:
  // `controller` set: overrides the scenario's; `params` are applied after the world's.
  RobotAgent(int robot_id, std::optional<std::string> controller, std::map<std::string, double> params,
             ControllerFactory make = make_controller);

  int robot_id() const { return robot_id_; }
  bool welcomed() const { return controller_ != nullptr; }
  // The controller named in the hello: the override, the one made, or the default.
  std::string controller_name() const;
  int64_t answered() const { return answered_; }
  int64_t last_tick() const { return last_tick_; }

  // WELCOME for this robot: applies the world's physics and parameters and makes
  // the controller (once). Throws std::invalid_argument for bad parameters.
  void welcome(const fleet::run_control_t& msg);

  // The command for `msg` (a sensor message of this robot and run), or nullptr for
  // a tick older than the last answered. Throws std::invalid_argument when the
  // ray layout does not fit the controller. Valid until the next call.
  const fleet::robot_command_t* answer(const fleet::robot_sensors_t& msg);

 private:
  int robot_id_;
  std::optional<std::string> controller_override_;
  std::map<std::string, double> params_override_;
  ControllerFactory make_;
  std::unique_ptr<Controller> controller_;
  ControllerParams params_;
  Observation observation_;  // reused: no allocation per tick
  fleet::robot_command_t last_command_;
  bool rays_checked_{false};
  int64_t last_tick_{-1};
  int64_t answered_{0};
};

// The sensor message as the controller sees it.
void to_observation(const fleet::robot_sensors_t& msg, Observation& obs);

}  // namespace fleet::agent
