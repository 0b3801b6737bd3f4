// The run bus over LCM: the control lane (hello, control, events), the world
// lane (FLEET_WORLD) and the robots' lanes (protocol/lanes.h), each decoded
// into the coordinator's inbox. The only place fleet-sim touches LCM.
#pragma once

#include <string>
#include <vector>

#include "protocol/lanes.h"
#include "sim/runner/run_bus.h"

#include <fleet/commands_batch_t.hpp>
#include <fleet/sensors_batch_t.hpp>

namespace fleet::sim {

class LcmRunBus : public RunBus {
 public:
  // Opens every lane of `layout` on `base_url` for `robot_count` robots; throws
  // std::runtime_error naming the URL when LCM cannot open it.
  LcmRunBus(const std::string& base_url, const protocol::LaneLayout& layout, int robot_count);

  void publish_sensors(const fleet::robot_sensors_t& msg) override;
  void publish_world(const fleet::world_state_t& msg) override;
  void publish_scene(const fleet::scene_t& msg) override;
  void publish_event(const fleet::fleet_event_t& msg) override;
  void publish_control(const fleet::run_control_t& msg) override;
  void wait(int timeout_ms, RunInbox& inbox) override;

 private:
  void on_hello(const lcm::ReceiveBuffer* buffer, const std::string& channel);
  void on_command(const lcm::ReceiveBuffer* buffer, const std::string& channel);
  void on_command_batch(const lcm::ReceiveBuffer* buffer, const std::string& channel);
  void flush_batches();

  protocol::LcmGroup lcm_;
  lcm::LCM* control_{};                // hello, control, events
  lcm::LCM* world_lane_{};             // FLEET_WORLD
  std::vector<lcm::LCM*> robot_lane_;  // by robot id: its sensors and commands
  RunInbox* inbox_{};                  // set while waiting
  // Batched agents (hello_t.batch_*): robot id -> its batch's first robot, -1 for none;
  // the sensor messages of a batch wait here for the next wait() and go as one message.
  std::vector<int> batch_of_;
  std::vector<fleet::sensors_batch_t> pending_;  // by batch first robot
  std::vector<int> pending_batches_;
};

// The id in a FLEET_COMMAND_<id> channel name, -1 when there is none.
int command_channel_robot_id(const std::string& channel);

}  // namespace fleet::sim
