#include "agent/agent_process.h"

#include <cstdio>
#include <stdexcept>
#include <string>

#include <fleet/robot_command_t.hpp>
#include <fleet/robot_sensors_t.hpp>
#include <fleet/run_control_t.hpp>

#include "agent/robot_agent.h"
#include "agent/run_link.h"
#include "common/process_stats.h"
#include "protocol/lcm_connection.h"

namespace fleet::agent {
namespace {

class AgentProcess {
 public:
  explicit AgentProcess(const AgentOptions& options)
      : options_(options),
        robot_(options.robot_id, options.controller, options.params, options.make),
        link_(options_, options.robot_id, std::to_string(options.robot_id), [this](protocol::Bus& lcm) {
          lcm.subscribe(protocol::kControlChannel, &AgentProcess::on_control, this);
          lcm.subscribe(protocol::sensors_channel(options_.robot_id), &AgentProcess::on_sensors, this);
        }) {}

  int run() {
    return link_.run([this] { return !welcomed_; }, [this] {
      link_.publish(protocol::kHelloChannel,
                    link_.hello(options_.robot_id, robot_.last_tick(), robot_.controller_name()));
    });
  }

 private:
  void on_control(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    fleet::run_control_t msg;
    if (!link_.hear_control(buffer, channel, msg, welcomed_)) return;
    const bool for_me = msg.robot_id == options_.robot_id && msg.pid == link_.pid();
    if (msg.kind == fleet::run_control_t::WELCOME && for_me && !welcomed_) {
      welcome(msg);
    } else if (msg.kind == fleet::run_control_t::REFUSE && for_me) {
      std::fprintf(stderr, "fleet-agent %d: refused by the world: %s\n", options_.robot_id, msg.reason.c_str());
      link_.exit(kAgentExitRefused);
    } else if (msg.kind == fleet::run_control_t::STOP) {
      std::printf("fleet-agent %d: run ended (%s), %lld ticks answered, peak RSS %.1f MB\n", options_.robot_id,
                  msg.reason.c_str(), static_cast<long long>(robot_.answered()), common::peak_rss_mb());
      link_.exit(kAgentExitDone);
    }
  }

  void welcome(const fleet::run_control_t& msg) {
    try {
      robot_.welcome(msg);
    } catch (const std::invalid_argument& error) {
      std::fprintf(stderr, "fleet-agent %d: %s\n", options_.robot_id, error.what());
      link_.exit(kAgentExitBadInput);
      return;
    }
    link_.join_lane(msg.lane_url);
    welcomed_ = true;
    std::printf("fleet-agent %d: joined run %s with controller %s\n", options_.robot_id, link_.run_id().c_str(),
                robot_.controller_name().c_str());
    std::fflush(stdout);
  }

  void on_sensors(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    fleet::robot_sensors_t msg;
    if (msg.decode(buffer->data, 0, buffer->data_size) < 0) return;
    if (msg.robot_id != options_.robot_id || !link_.hear(buffer, channel, msg.run_id)) return;
    if (!welcomed_) return;  // the hello loop is still running; the world re-sends
    const fleet::robot_command_t* command = nullptr;
    try {
      command = robot_.answer(msg);
    } catch (const std::invalid_argument& error) {
      std::fprintf(stderr, "fleet-agent %d: %s\n", options_.robot_id, error.what());
      link_.exit(kAgentExitBadInput);
      return;
    }
    if (command != nullptr) link_.publish(protocol::command_channel(options_.robot_id), *command);
    link_.heard();  // a slow controller's step is not the world's silence
  }

  AgentOptions options_;
  RobotAgent robot_;
  bool welcomed_{false};
  RunLink link_;  // last: its handlers reach the members above
};

}  // namespace

int run_agent_process(const AgentOptions& options) {
  AgentProcess process(options);
  return process.run();
}

}  // namespace fleet::agent
