// The run bus over LCM: the control lane (hello, control, events), the world
// lane (FLEET_WORLD) and the robots' lanes (protocol/lanes.h), each decoded
// into the coordinator's inbox. The only place fleet-sim touches LCM. With a
// key (message_auth.h) every message it publishes is signed, and a hello or a
// command whose signature is missing or wrong is dropped before decoding and
// counted (Rejection::kBadSignature).
//
// Hellos are heard on the control lane (Python agents, older agents) and on every
// robot lane (fleet-agent says hello on its robot's lane once a control message
// told it the lane count); the WELCOME or REFUSE that answers a hello goes out on
// the lane the hello came in on, so with lanes no process hears another lane's
// handshake.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "protocol/lanes.h"
#include "protocol/message_auth.h"
#include "sim/runner/run_bus.h"

#include <fleet/commands_batch_t.hpp>
#include <fleet/sensors_batch_t.hpp>

namespace fleet::sim {

class LcmRunBus : public RunBus {
 public:
  // Opens every lane of `layout` on `base_url` for `robot_count` robots; throws
  // std::runtime_error naming the URL when LCM cannot open it. `auth` off: no signing.
  LcmRunBus(const std::string& base_url, const protocol::LaneLayout& layout, int robot_count,
            protocol::MessageAuth auth = {});

  void publish_sensors(const fleet::robot_sensors_t& msg) override;
  void publish_world(const fleet::world_state_t& msg) override;
  void publish_scene(const fleet::scene_t& msg) override;
  void publish_event(const fleet::fleet_event_t& msg) override;
  void publish_control(const fleet::run_control_t& msg) override;
  void wait(int timeout_ms, RunInbox& inbox) override;

 private:
  struct HelloLane {
    LcmRunBus* bus;
    protocol::Bus* lane;
  };
  static void on_hello_at(const lcm::ReceiveBuffer* buffer, const std::string& channel, HelloLane* at);
  void on_hello(const lcm::ReceiveBuffer* buffer, const std::string& channel, protocol::Bus* lane);
  void on_command(const lcm::ReceiveBuffer* buffer, const std::string& channel);
  void on_command_batch(const lcm::ReceiveBuffer* buffer, const std::string& channel);
  void flush_batches();
  template <class Message>
  void send(protocol::Bus* lane, const std::string& channel, const Message& msg);
  // The size of the message's own bytes, or -1 (counted) when its signature is bad.
  int verified_size(const lcm::ReceiveBuffer* buffer, const std::string& channel);

  protocol::LcmGroup lcm_;
  protocol::Bus* control_{};                // hello, control, events
  protocol::Bus* world_lane_{};             // FLEET_WORLD
  std::vector<protocol::Bus*> robot_lane_;  // by robot id: its sensors and commands
  RunInbox* inbox_{};                  // set while waiting
  std::vector<std::unique_ptr<HelloLane>> hello_lanes_;  // the subscriptions' contexts
  protocol::Bus* answer_lane_{};            // while a hello is handled: where it came in
  // Batched agents (hello_t.batch_*): robot id -> its batch's first robot, -1 for none;
  // the sensor messages of a batch wait here for the next wait() and go as one message.
  std::vector<int> batch_of_;
  std::vector<fleet::sensors_batch_t> pending_;  // by batch first robot
  std::vector<int> pending_batches_;
  protocol::MessageAuth auth_;
  protocol::Bytes signed_;             // reused: the message being published, signed
};

// The id in a FLEET_COMMAND_<id> channel name, -1 when there is none.
int command_channel_robot_id(const std::string& channel);

}  // namespace fleet::sim
