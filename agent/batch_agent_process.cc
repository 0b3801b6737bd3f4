#include "agent/batch_agent_process.h"

#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>

#include <fleet/commands_batch_t.hpp>
#include <fleet/hello_t.hpp>
#include <fleet/run_control_t.hpp>
#include <fleet/sensors_batch_t.hpp>

#include "agent/robot_agent.h"
#include "agent/run_link.h"
#include "common/process_stats.h"
#include "protocol/lcm_connection.h"

namespace fleet::agent {
namespace {

class BatchAgentProcess {
 public:
  BatchAgentProcess(const AgentOptions& options, const std::vector<int>& ids)
      : options_(options),
        first_(ids.front()),
        robots_(make_robots(options, ids)),
        // Every robot's hello and WELCOME travel on robot first_'s lane.
        link_(options_, first_, name(), [this](protocol::Bus& lcm) {
          lcm.subscribe(protocol::kControlChannel, &BatchAgentProcess::on_control, this);
          lcm.subscribe(protocol::sensors_batch_channel(first_), &BatchAgentProcess::on_batch, this);
        }) {}

  int run() {
    return link_.run([this] { return welcomed_ < robots_.size(); }, [this] { send_hellos(); });
  }

 private:
  static std::map<int, RobotAgent> make_robots(const AgentOptions& options, const std::vector<int>& ids) {
    std::map<int, RobotAgent> robots;
    for (int id : ids) robots.emplace(id, RobotAgent(id, options.controller, options.params, options.make));
    return robots;
  }

  std::string name() const {
    return std::to_string(first_) + "-" + std::to_string(robots_.rbegin()->first);
  }

  void send_hellos() {
    for (const auto& [id, robot] : robots_) {
      if (robot.welcomed()) continue;
      fleet::hello_t hello = link_.hello(id, robot.last_tick(), robot.controller_name());
      hello.batch_first = first_;
      hello.batch_count = static_cast<int32_t>(robots_.size());
      link_.publish(protocol::kHelloChannel, hello);
    }
  }

  void on_control(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    fleet::run_control_t msg;
    if (!link_.hear_control(buffer, channel, msg, welcomed_ > 0)) return;
    auto robot = robots_.find(msg.robot_id);
    const bool for_me = robot != robots_.end() && msg.pid == link_.pid();
    if (msg.kind == fleet::run_control_t::WELCOME && for_me && !robot->second.welcomed()) {
      try {
        robot->second.welcome(msg);
      } catch (const std::invalid_argument& error) {
        std::fprintf(stderr, "fleet-agent %d: %s\n", msg.robot_id, error.what());
        link_.exit(kAgentExitBadInput);
        return;
      }
      ++welcomed_;
      if (msg.robot_id == first_) link_.join_lane(msg.lane_url);
      if (welcomed_ == robots_.size()) {
        std::printf("fleet-agent %s: joined run %s with %zu robots\n", name().c_str(), link_.run_id().c_str(),
                    robots_.size());
        std::fflush(stdout);
      }
    } else if (msg.kind == fleet::run_control_t::REFUSE && for_me) {
      std::fprintf(stderr, "fleet-agent %d: refused by the world: %s\n", msg.robot_id, msg.reason.c_str());
      link_.exit(kAgentExitRefused);
    } else if (msg.kind == fleet::run_control_t::STOP) {
      int64_t answered = 0;
      for (const auto& entry : robots_) answered += entry.second.answered();
      std::printf("fleet-agent %s: run ended (%s), %lld ticks answered, peak RSS %.1f MB\n", name().c_str(),
                  msg.reason.c_str(), static_cast<long long>(answered), common::peak_rss_mb());
      link_.exit(kAgentExitDone);
    }
  }

  void on_batch(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    fleet::sensors_batch_t batch;
    if (batch.decode(buffer->data, 0, buffer->data_size) < 0) return;
    if (!link_.hear(buffer, channel, batch.run_id)) return;
    fleet::commands_batch_t& out = commands_;  // reused
    out.commands.clear();
    for (const fleet::robot_sensors_t& sensors : batch.sensors) {
      auto robot = robots_.find(sensors.robot_id);
      if (robot == robots_.end() || !robot->second.welcomed() || sensors.run_id != link_.run_id()) continue;
      try {
        if (const fleet::robot_command_t* command = robot->second.answer(sensors)) out.commands.push_back(*command);
      } catch (const std::invalid_argument& error) {
        std::fprintf(stderr, "fleet-agent %d: %s\n", sensors.robot_id, error.what());
        link_.exit(kAgentExitBadInput);
        return;
      }
    }
    if (out.commands.empty()) return;
    out.utime = batch.utime;
    out.run_id = link_.run_id();
    out.tick = batch.tick;
    out.batch_first = first_;
    out.num_commands = static_cast<int32_t>(out.commands.size());
    link_.publish(protocol::command_batch_channel(first_), out);
    // The world spoke when the batch came; the time spent computing 250 answers is not its silence.
    link_.heard();
  }

  AgentOptions options_;
  int first_;
  std::map<int, RobotAgent> robots_;
  size_t welcomed_{0};
  fleet::commands_batch_t commands_;  // reused: the answers of one batch
  RunLink link_;  // last: its handlers reach the members above
};

}  // namespace

int run_batch_agent_process(const AgentOptions& options, const std::vector<int>& ids) {
  if (ids.empty()) throw std::invalid_argument("no robot ids");
  BatchAgentProcess process(options, ids);
  return process.run();
}

}  // namespace fleet::agent
