#include "agent/batch_agent_process.h"

#include <unistd.h>

#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>

#include <fleet/commands_batch_t.hpp>
#include <fleet/hello_t.hpp>
#include <fleet/run_control_t.hpp>
#include <fleet/sensors_batch_t.hpp>

#include "agent/agent_auth.h"
#include "agent/hello_backoff.h"
#include "agent/robot_agent.h"
#include "common/process_stats.h"
#include "common/stop_flag.h"
#include "common/wall_clock.h"
#include "protocol/lanes.h"
#include "protocol/lcm_connection.h"

namespace fleet::agent {
namespace {

class BatchAgentProcess {
 public:
  BatchAgentProcess(const AgentOptions& options, const std::vector<int>& ids)
      : options_(options),
        run_id_(options.run_id),
        host_(common::host_name()),
        pid_(getpid()),
        first_(ids.front()),
        backoff_(ids.front()),
        auth_(options.auth_secret, options.run_id) {
    for (int id : ids) robots_.emplace(id, RobotAgent(id, options.controller, options.params, options.make));
    control_ = &lcm_.at(options.lcm_url);
    lane_ = control_;  // until robot first_'s WELCOME names its lane
    control_->subscribe(protocol::kControlChannel, &BatchAgentProcess::on_control, this);
    control_->subscribe(protocol::sensors_batch_channel(first_), &BatchAgentProcess::on_batch, this);
    if (options.lanes) learn_lanes(*options.lanes);
  }

  int run() {
    const int64_t start_us = common::monotonic_us();
    while (!exit_code_) {
      if (common::stop_requested()) return kAgentExitDone;
      const int64_t now = common::monotonic_us();
      // As fleet-agent's: hellos wait for the lane count and go on robot first_'s lane,
      // where the world answers each (every robot's WELCOME comes on that one lane).
      if (!run_id_.empty() && (lanes_known_ || now - start_us >= kHelloFirstIntervalUs) && welcomed_ < robots_.size() &&
          now >= next_hello_us_) {
        send_hellos();
        next_hello_us_ = now + backoff_.next_interval_us();
      }
      if (last_heard_us_ == 0 && now - start_us > static_cast<int64_t>(options_.wait_timeout_s * 1e6)) {
        std::fprintf(stderr, "fleet-agent %s: no world answered within %.0f s on %s, exiting%s\n", name().c_str(),
                     options_.wait_timeout_s, options_.lcm_url.c_str(), auth_.bad_signature_note().c_str());
        return kAgentExitSilent;
      }
      if (silent_since(now)) {
        std::fprintf(stderr, "fleet-agent %s: the world has been silent for %.1f s, exiting\n", name().c_str(),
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

  std::string name() const {
    return std::to_string(first_) + "-" + std::to_string(robots_.rbegin()->first);
  }

  void send_hellos() {
    for (const auto& [id, robot] : robots_) {
      if (robot.welcomed()) continue;
      fleet::hello_t hello{};
      hello.utime = common::epoch_us();
      hello.run_id = run_id_;
      hello.tick = robot.last_tick();
      hello.robot_id = id;
      hello.controller = robot.controller_name();
      hello.pid = pid_;
      hello.host = host_;
      hello.batch_first = first_;
      hello.batch_count = static_cast<int32_t>(robots_.size());
      auth_.publish(*lane_, protocol::kHelloChannel, hello);
    }
  }

  void on_control(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    fleet::run_control_t msg;
    if (msg.decode(buffer->data, 0, buffer->data_size) < 0) return;
    if (run_id_.empty() && msg.kind == fleet::run_control_t::ANNOUNCE) {
      if (!auth_.adopt(msg.run_id, buffer, channel)) return;
      run_id_ = msg.run_id;
    } else if (msg.run_id != run_id_ || !auth_.accepts(buffer, channel)) {
      return;
    }
    if (auth_.missing_key_for(buffer)) {
      std::fprintf(stderr, "fleet-agent %s: run %s signs its messages: start the agent with --auth-key FILE (the "
                   "world's key file)\n", name().c_str(), run_id_.c_str());
      exit_code_ = kAgentExitBadInput;
      return;
    }
    last_heard_us_ = common::monotonic_us();
    if (!lanes_known_ || (msg.lanes != lanes_ && welcomed_ == 0)) learn_lanes(msg.lanes);  // --lanes was wrong
    auto robot = robots_.find(msg.robot_id);
    const bool for_me = robot != robots_.end() && msg.pid == pid_;
    if (msg.kind == fleet::run_control_t::WELCOME && for_me && !robot->second.welcomed()) {
      try {
        robot->second.welcome(msg);
      } catch (const std::invalid_argument& error) {
        std::fprintf(stderr, "fleet-agent %d: %s\n", msg.robot_id, error.what());
        exit_code_ = kAgentExitBadInput;
        return;
      }
      ++welcomed_;
      if (msg.robot_id == first_) join_lane(msg.lane_url);
      if (welcomed_ == robots_.size()) {
        std::printf("fleet-agent %s: joined run %s with %zu robots\n", name().c_str(), run_id_.c_str(),
                    robots_.size());
        std::fflush(stdout);
      }
    } else if (msg.kind == fleet::run_control_t::REFUSE && for_me) {
      std::fprintf(stderr, "fleet-agent %d: refused by the world: %s\n", msg.robot_id, msg.reason.c_str());
      exit_code_ = kAgentExitRefused;
    } else if (msg.kind == fleet::run_control_t::STOP) {
      int64_t answered = 0;
      for (const auto& entry : robots_) answered += entry.second.answered();
      std::printf("fleet-agent %s: run ended (%s), %lld ticks answered, peak RSS %.1f MB\n", name().c_str(),
                  msg.reason.c_str(), static_cast<long long>(answered), common::peak_rss_mb());
      exit_code_ = kAgentExitDone;
    }
  }

  // Robot first_'s lane (see fleet-agent's learn_lanes): hellos and WELCOMEs go there.
  void learn_lanes(int32_t lanes) {
    lanes_known_ = true;
    lanes_ = lanes;
    if (lanes <= 0) {
      lane_ = control_;
      lane_url_.clear();
      return;
    }
    open_lane(protocol::LaneLayout{lanes}.robot_url(options_.lcm_url, first_));
  }

  void join_lane(const std::string& url) {
    if (url == options_.lcm_url) return;
    open_lane(url);
  }

  void open_lane(const std::string& url) {
    if (url.empty() || url == lane_url_) return;
    lane_ = &lcm_.at(url);
    lane_url_ = url;
    lane_->subscribe(protocol::kControlChannel, &BatchAgentProcess::on_control, this);
    lane_->subscribe(protocol::sensors_batch_channel(first_), &BatchAgentProcess::on_batch, this);
  }

  void on_batch(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    fleet::sensors_batch_t batch;
    if (batch.decode(buffer->data, 0, buffer->data_size) < 0) return;
    if (batch.run_id != run_id_ || !auth_.accepts(buffer, channel)) return;
    last_heard_us_ = common::monotonic_us();
    fleet::commands_batch_t& out = commands_;  // reused
    out.commands.clear();
    for (const fleet::robot_sensors_t& sensors : batch.sensors) {
      auto robot = robots_.find(sensors.robot_id);
      if (robot == robots_.end() || !robot->second.welcomed() || sensors.run_id != run_id_) continue;
      try {
        if (const fleet::robot_command_t* command = robot->second.answer(sensors)) out.commands.push_back(*command);
      } catch (const std::invalid_argument& error) {
        std::fprintf(stderr, "fleet-agent %d: %s\n", sensors.robot_id, error.what());
        exit_code_ = kAgentExitBadInput;
        return;
      }
    }
    if (out.commands.empty()) return;
    out.utime = batch.utime;
    out.run_id = run_id_;
    out.tick = batch.tick;
    out.batch_first = first_;
    out.num_commands = static_cast<int32_t>(out.commands.size());
    auth_.publish(*lane_, protocol::command_batch_channel(first_), out);
    // The world spoke when the batch came; the time spent computing 250 answers is not its silence.
    last_heard_us_ = common::monotonic_us();
  }

  AgentOptions options_;
  std::string run_id_;
  std::string host_;
  int32_t pid_;
  int first_;
  std::map<int, RobotAgent> robots_;
  size_t welcomed_{0};
  protocol::LcmGroup lcm_;
  lcm::LCM* control_{};
  lcm::LCM* lane_{};
  std::string lane_url_;  // empty: the control URL
  bool lanes_known_{false};
  int32_t lanes_{-1};
  fleet::commands_batch_t commands_;
  int64_t last_heard_us_{0};
  int64_t next_hello_us_{0};
  HelloBackoff backoff_;
  std::optional<int> exit_code_;
  AgentAuth auth_;
};

}  // namespace

int run_batch_agent_process(const AgentOptions& options, const std::vector<int>& ids) {
  if (ids.empty()) throw std::invalid_argument("no robot ids");
  BatchAgentProcess process(options, ids);
  return process.run();
}

}  // namespace fleet::agent
