// What the run coordinator needs from the outside, injected: a bus that carries
// the run's messages, and a clock. fleet-sim gives it LCM and the wall clock
// (lcm_run_bus.h); --inproc gives it agents called in-process; the unit tests
// give it a scripted bus and a fake clock.
#pragma once

#include <cstdint>
#include <string>

#include <fleet/fleet_event_t.hpp>
#include <fleet/hello_t.hpp>
#include <fleet/robot_command_t.hpp>
#include <fleet/robot_sensors_t.hpp>
#include <fleet/run_control_t.hpp>
#include <fleet/scene_t.hpp>
#include <fleet/world_state_t.hpp>

namespace fleet::sim {

// Where the bus delivers what it received.
class RunInbox {
 public:
  virtual ~RunInbox() = default;
  virtual void on_hello(const fleet::hello_t& hello) = 0;
  // `channel_robot_id`: the id in the channel's name (FLEET_COMMAND_<id>), -1 if none.
  virtual void on_command(const fleet::robot_command_t& command, int channel_robot_id) = 0;
  // A message on one of our channels that is not of its type.
  virtual void on_undecodable() = 0;
  // The bus knows robot `robot_id` will not answer this tick (a re-simulation of a
  // tick whose deadline the recorded run missed): it misses its deadline now.
  virtual void on_silent(int robot_id) = 0;
  // A keyed run's message whose signature is missing or wrong (dropped undecoded).
  virtual void on_bad_signature() = 0;
};

class RunBus {
 public:
  virtual ~RunBus() = default;
  virtual void publish_sensors(const fleet::robot_sensors_t& msg) = 0;
  virtual void publish_world(const fleet::world_state_t& msg) = 0;
  virtual void publish_scene(const fleet::scene_t& msg) = 0;
  virtual void publish_event(const fleet::fleet_event_t& msg) = 0;
  virtual void publish_control(const fleet::run_control_t& msg) = 0;
  // Delivers to `inbox` what arrives within `timeout_ms` (returns once at least
  // one message was delivered, or the time is up).
  virtual void wait(int timeout_ms, RunInbox& inbox) = 0;
};

class RunClock {
 public:
  virtual ~RunClock() = default;
  virtual int64_t now_us() = 0;
  // Asked between ticks and while waiting: a stop was requested (a signal).
  virtual bool stop_requested() = 0;
};

// The process's own lines: status on stdout, problems on stderr.
class RunConsole {
 public:
  virtual ~RunConsole() = default;
  virtual void say(const std::string& line) = 0;
  virtual void warn(const std::string& line) = 0;
};

}  // namespace fleet::sim
