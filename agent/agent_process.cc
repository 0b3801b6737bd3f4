#include "agent/agent_process.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include <fleet/hello_t.hpp>
#include <fleet/robot_command_t.hpp>
#include <fleet/robot_sensors_t.hpp>
#include <fleet/run_control_t.hpp>

#include "agent/agent_auth.h"
#include "agent/hello_backoff.h"
#include "agent/robot_agent.h"
#include "common/process_stats.h"
#include "common/stop_flag.h"
#include "common/wall_clock.h"
#include "protocol/lanes.h"
#include "protocol/lcm_connection.h"
#include "protocol/wire_codes.h"

namespace fleet::agent {
namespace {

class AgentProcess {
 public:
  explicit AgentProcess(const AgentOptions& options)
      : options_(options),
        run_id_(options.run_id),
        host_(common::host_name()),
        pid_(getpid()),
        robot_(options.robot_id, options.controller, options.params, options.make),
        backoff_(options.robot_id),
        auth_(options.auth_secret, options.run_id) {
    control_ = &lcm_.at(options.lcm_url);
    robot_lane_ = control_;  // until WELCOME names the robot's lane
    control_->subscribe(protocol::kControlChannel, &AgentProcess::on_control, this);
    control_->subscribe(protocol::sensors_channel(options.robot_id), &AgentProcess::on_sensors, this);
    if (options.lanes) learn_lanes(*options.lanes);
  }

  int run() {
    const int64_t start_us = common::monotonic_us();
    while (!exit_code_) {
      if (common::stop_requested()) return kAgentExitDone;
      const int64_t now = common::monotonic_us();
      // The hello waits for the run's lane count (any control message of the run
      // carries it: ANNOUNCE every 0.2 s while the world waits, HEARTBEAT every 0.5 s
      // while it runs) so that it can go on the robot's lane, not the shared one;
      // heard none after the first interval, it goes on the control lane.
      if (!welcomed_ && !run_id_.empty() && (lanes_known_ || now - start_us >= kHelloFirstIntervalUs) &&
          now >= next_hello_us_) {
        send_hello();
        next_hello_us_ = now + backoff_.next_interval_us();
      }
      if (last_heard_us_ == 0 && now - start_us > static_cast<int64_t>(options_.wait_timeout_s * 1e6)) {
        std::fprintf(stderr, "fleet-agent %d: no world answered within %.0f s on %s, exiting%s\n", options_.robot_id,
                     options_.wait_timeout_s, options_.lcm_url.c_str(), auth_.bad_signature_note().c_str());
        return kAgentExitSilent;
      }
      if (silent_since(now)) {
        std::fprintf(stderr, "fleet-agent %d: the world has been silent for %.1f s, exiting\n", options_.robot_id,
                     options_.silence_timeout_s);
        return kAgentExitSilent;
      }
      lcm_.handle_timeout(50);
    }
    return *exit_code_;
  }

 private:
  // The world said nothing of this run for --silence-timeout. A process that got no
  // CPU for that long (1000 agents on 2 cores) first reads what waited for it.
  bool silent_since(int64_t now) {
    const int64_t limit = static_cast<int64_t>(options_.silence_timeout_s * 1e6);
    if (last_heard_us_ == 0 || now - last_heard_us_ <= limit) return false;
    for (int i = 0; i < 100000 && lcm_.handle_timeout(0) > 0; ++i) {
    }
    return now - last_heard_us_ > limit;
  }

  void send_hello() {
    fleet::hello_t hello{};
    hello.utime = common::epoch_us();
    hello.run_id = run_id_;
    hello.tick = robot_.last_tick();
    hello.robot_id = options_.robot_id;
    hello.controller = robot_.controller_name();
    hello.pid = pid_;
    hello.host = host_;
    auth_.publish(*robot_lane_, protocol::kHelloChannel, hello);
  }

  // The robot's lane, from the run's lane count (protocol/lanes.h, the world's own
  // layout): hello and WELCOME travel there, so no agent hears another lane's
  // handshake (at 1000 robots the shared lane carried N hellos and N welcomes per
  // interval to every process). No lanes: everything stays on the one URL.
  void learn_lanes(int32_t lanes) {
    lanes_known_ = true;
    lanes_ = lanes;
    if (lanes <= 0) {
      robot_lane_ = control_;
      robot_lane_url_.clear();
      return;
    }
    open_lane(protocol::LaneLayout{lanes}.robot_url(options_.lcm_url, options_.robot_id));
  }

  void open_lane(const std::string& url) {
    if (url.empty() || url == robot_lane_url_) return;
    robot_lane_ = &lcm_.at(url);
    robot_lane_url_ = url;
    robot_lane_->subscribe(protocol::kControlChannel, &AgentProcess::on_control, this);
    robot_lane_->subscribe(protocol::sensors_channel(options_.robot_id), &AgentProcess::on_sensors, this);
  }

  void on_control(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    fleet::run_control_t msg;
    if (msg.decode(buffer->data, 0, buffer->data_size) < 0) return;  // not ours: ignore
    if (run_id_.empty() && msg.kind == fleet::run_control_t::ANNOUNCE) {
      if (!auth_.adopt(msg.run_id, buffer, channel)) return;
      run_id_ = msg.run_id;
    } else if (msg.run_id != run_id_ || !auth_.accepts(buffer, channel)) {
      return;
    }
    if (auth_.missing_key_for(buffer)) {
      std::fprintf(stderr, "fleet-agent %d: run %s signs its messages: start the agent with --auth-key FILE (the "
                   "world's key file)\n", options_.robot_id, run_id_.c_str());
      exit_code_ = kAgentExitBadInput;
      return;
    }
    last_heard_us_ = common::monotonic_us();
    if (!lanes_known_ || (msg.lanes != lanes_ && !welcomed_)) learn_lanes(msg.lanes);  // --lanes was wrong
    const bool for_me = msg.robot_id == options_.robot_id && msg.pid == pid_;
    if (msg.kind == fleet::run_control_t::WELCOME && for_me && !welcomed_) {
      welcome(msg);
    } else if (msg.kind == fleet::run_control_t::REFUSE && for_me) {
      std::fprintf(stderr, "fleet-agent %d: refused by the world: %s\n", options_.robot_id, msg.reason.c_str());
      exit_code_ = kAgentExitRefused;
    } else if (msg.kind == fleet::run_control_t::STOP) {
      std::printf("fleet-agent %d: run ended (%s), %lld ticks answered, peak RSS %.1f MB\n", options_.robot_id,
                  msg.reason.c_str(), static_cast<long long>(robot_.answered()), common::peak_rss_mb());
      exit_code_ = kAgentExitDone;
    }
  }

  // The robot's own lane, the URL the world gives in WELCOME (normally the one
  // already open: the world and the agent share protocol/lanes.h).
  void join_lane(const std::string& url) {
    if (url == options_.lcm_url) return;
    open_lane(url);
  }

  void welcome(const fleet::run_control_t& msg) {
    try {
      robot_.welcome(msg);
    } catch (const std::invalid_argument& error) {
      std::fprintf(stderr, "fleet-agent %d: %s\n", options_.robot_id, error.what());
      exit_code_ = kAgentExitBadInput;
      return;
    }
    join_lane(msg.lane_url);
    welcomed_ = true;
    std::printf("fleet-agent %d: joined run %s with controller %s\n", options_.robot_id, run_id_.c_str(),
                robot_.controller_name().c_str());
    std::fflush(stdout);
  }

  void on_sensors(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    fleet::robot_sensors_t msg;
    if (msg.decode(buffer->data, 0, buffer->data_size) < 0) return;
    if (msg.run_id != run_id_ || msg.robot_id != options_.robot_id) return;
    if (!auth_.accepts(buffer, channel)) return;
    last_heard_us_ = common::monotonic_us();
    if (!welcomed_) return;  // the hello loop is still running; the world re-sends
    const fleet::robot_command_t* command = nullptr;
    try {
      command = robot_.answer(msg);
    } catch (const std::invalid_argument& error) {
      std::fprintf(stderr, "fleet-agent %d: %s\n", options_.robot_id, error.what());
      exit_code_ = kAgentExitBadInput;
      return;
    }
    if (command != nullptr) auth_.publish(*robot_lane_, protocol::command_channel(options_.robot_id), *command);
    last_heard_us_ = common::monotonic_us();  // a slow controller's step is not the world's silence
  }

  AgentOptions options_;
  std::string run_id_;
  std::string host_;
  int32_t pid_;
  protocol::LcmGroup lcm_;
  lcm::LCM* control_{};     // hello and control
  lcm::LCM* robot_lane_{};  // this robot's hello, welcome, sensors and commands
  std::string robot_lane_url_;  // empty: the control URL
  bool lanes_known_{false};
  int32_t lanes_{-1};
  RobotAgent robot_;
  bool welcomed_{false};
  int64_t last_heard_us_{0};
  int64_t next_hello_us_{0};
  HelloBackoff backoff_;
  std::optional<int> exit_code_;
  AgentAuth auth_;
};

}  // namespace

int run_agent_process(const AgentOptions& options) {
  AgentProcess process(options);
  return process.run();
}

}  // namespace fleet::agent
