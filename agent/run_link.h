// One agent process's link to a run, shared by fleet-agent's one-robot and
// batched processes (agent_process.cc, batch_agent_process.cc): the LCM
// instances (the control URL and the lane of one robot, protocol/lanes.h), the
// run it adopts from an ANNOUNCE (signed for it when keyed, agent_auth.h), the
// lane count it learns from the run's control messages, the hello schedule
// (hello_backoff.h) and when the world was last heard. What its robots say and
// answer is the process's.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <fleet/hello_t.hpp>
#include <fleet/run_control_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include "agent/agent_auth.h"
#include "agent/agent_process.h"
#include "agent/hello_backoff.h"
#include "protocol/lanes.h"

namespace fleet::agent {

class RunLink {
 public:
  // `lane_robot`: whose lane the process uses (its robot; a batch's first).
  // `name`: how the process names itself in its lines ("3", "0-249").
  // `listen(lcm)` subscribes the process's handlers on an instance: the control
  // URL's now, the lane's when it opens.
  RunLink(const AgentOptions& options, int lane_robot, std::string name, std::function<void(protocol::Bus&)> listen);

  // Until exit() or a stop signal: says hello through send_hellos() while
  // hellos_due() and the backoff allow (once the lane count is known, or after
  // the first interval without it: then on the control URL), and ends a run whose
  // world never came or fell silent with one line. Returns the exit code.
  int run(const std::function<bool()>& hellos_due, const std::function<void()>& send_hellos);

  // The first check of a control message: decodes it into `msg`, adopts the run
  // of an ANNOUNCE, and says whether it is of this run and may be heard; learns
  // the lane count from it unless `joined` (a WELCOME came already). A signed
  // run heard without a key ends the process.
  bool hear_control(const lcm::ReceiveBuffer* buffer, const std::string& channel, fleet::run_control_t& msg,
                    bool joined);
  // Whether a message of run `run_id` on `channel` may be heard (signed for the
  // run when keyed); if so the world was heard.
  bool hear(const lcm::ReceiveBuffer* buffer, const std::string& channel, const std::string& run_id);
  // The world spoke a moment ago: the time the process then spent computing is not its silence.
  void heard();
  // The lane WELCOME names (normally the one already open).
  void join_lane(const std::string& url);

  // A hello of this run and process for `robot_id`, the rest left to the caller.
  fleet::hello_t hello(int robot_id, int64_t last_tick, const std::string& controller) const;
  // Publishes on the lane, signed when keyed.
  template <class Message>
  void publish(const std::string& channel, const Message& msg) {
    auth_.publish(*lane_, channel, msg);
  }

  void exit(int code) { exit_code_ = code; }
  bool exiting() const { return exit_code_.has_value(); }
  const std::string& run_id() const { return run_id_; }
  int32_t pid() const { return pid_; }

 private:
  bool silent_since(int64_t now_us);
  void learn_lanes(int32_t lanes);
  void open_lane(const std::string& url);

  const AgentOptions& options_;
  int lane_robot_;
  std::string name_;
  std::function<void(protocol::Bus&)> listen_;
  std::string run_id_;
  std::string host_;
  int32_t pid_;
  protocol::LcmGroup lcm_;
  protocol::Bus* control_{};
  protocol::Bus* lane_{};        // the robot's lane once known, else the control URL's instance
  std::string lane_url_;    // empty: the control URL
  bool lanes_known_{false};
  int32_t lanes_{-1};
  int64_t last_heard_us_{0};
  int64_t next_hello_us_{0};
  HelloBackoff backoff_;
  std::optional<int> exit_code_;
  AgentAuth auth_;
};

}  // namespace fleet::agent
