#include "agent/run_link.h"

#include <unistd.h>

#include <cstdio>
#include <utility>

#include "common/process_stats.h"
#include "common/stop_flag.h"
#include "common/wall_clock.h"

namespace fleet::agent {

RunLink::RunLink(const AgentOptions& options, int lane_robot, std::string name,
                 std::function<void(protocol::Bus&)> listen)
    : options_(options),
      lane_robot_(lane_robot),
      name_(std::move(name)),
      listen_(std::move(listen)),
      run_id_(options.run_id),
      host_(common::host_name()),
      pid_(getpid()),
      backoff_(lane_robot),
      auth_(options.auth_secret, options.run_id) {
  control_ = &lcm_.at(options.lcm_url);
  lane_ = control_;  // until the lane count or WELCOME names the robot's lane
  listen_(*control_);
  if (options.lanes) learn_lanes(*options.lanes);
}

int RunLink::run(const std::function<bool()>& hellos_due, const std::function<void()>& send_hellos) {
  const int64_t start_us = common::monotonic_us();
  while (!exit_code_) {
    if (common::stop_requested()) return kAgentExitDone;
    const int64_t now = common::monotonic_us();
    // The hello waits for the run's lane count (any control message of the run
    // carries it: ANNOUNCE every 0.2 s while the world waits, HEARTBEAT every 0.5 s
    // while it runs) so that it can go on the robot's lane, not the shared one;
    // heard none after the first interval, it goes on the control lane.
    if (!run_id_.empty() && (lanes_known_ || now - start_us >= kHelloFirstIntervalUs) && hellos_due() &&
        now >= next_hello_us_) {
      send_hellos();
      next_hello_us_ = now + backoff_.next_interval_us();
    }
    if (last_heard_us_ == 0 && now - start_us > static_cast<int64_t>(options_.wait_timeout_s * 1e6)) {
      std::fprintf(stderr, "fleet-agent %s: no world answered within %.0f s on %s, exiting%s\n", name_.c_str(),
                   options_.wait_timeout_s, options_.lcm_url.c_str(), auth_.bad_signature_note().c_str());
      return kAgentExitSilent;
    }
    if (silent_since(now)) {
      std::fprintf(stderr, "fleet-agent %s: the world has been silent for %.1f s, exiting\n", name_.c_str(),
                   options_.silence_timeout_s);
      return kAgentExitSilent;
    }
    lcm_.handle_timeout(50);
  }
  return *exit_code_;
}

// The world said nothing of this run for --silence-timeout. A process that got no
// CPU for that long (1000 agents on 2 cores) first reads what waited for it.
bool RunLink::silent_since(int64_t now_us) {
  const int64_t limit = static_cast<int64_t>(options_.silence_timeout_s * 1e6);
  if (last_heard_us_ == 0 || now_us - last_heard_us_ <= limit) return false;
  for (int i = 0; i < 100000 && lcm_.handle_timeout(0) > 0; ++i) {
  }
  return now_us - last_heard_us_ > limit;
}

bool RunLink::hear_control(const lcm::ReceiveBuffer* buffer, const std::string& channel, fleet::run_control_t& msg,
                           bool joined) {
  if (msg.decode(buffer->data, 0, buffer->data_size) < 0) return false;  // not ours: ignore
  if (run_id_.empty() && msg.kind == fleet::run_control_t::ANNOUNCE) {
    if (!auth_.adopt(msg.run_id, buffer, channel)) return false;
    run_id_ = msg.run_id;
  } else if (msg.run_id != run_id_ || !auth_.accepts(buffer, channel)) {
    return false;
  }
  if (auth_.missing_key_for(buffer)) {
    std::fprintf(stderr, "fleet-agent %s: run %s signs its messages: start the agent with --auth-key FILE (the "
                 "world's key file)\n", name_.c_str(), run_id_.c_str());
    exit_code_ = kAgentExitBadInput;
    return false;
  }
  heard();
  if (!lanes_known_ || (msg.lanes != lanes_ && !joined)) learn_lanes(msg.lanes);  // --lanes was wrong
  return true;
}

bool RunLink::hear(const lcm::ReceiveBuffer* buffer, const std::string& channel, const std::string& run_id) {
  if (run_id != run_id_ || !auth_.accepts(buffer, channel)) return false;
  heard();
  return true;
}

void RunLink::heard() { last_heard_us_ = common::monotonic_us(); }

// The robot's lane, from the run's lane count (protocol/lanes.h, the world's own
// layout): hello and WELCOME travel there, so no agent hears another lane's
// handshake (at 1000 robots the shared lane carried N hellos and N welcomes per
// interval to every process). No lanes: everything stays on the one URL.
void RunLink::learn_lanes(int32_t lanes) {
  lanes_known_ = true;
  lanes_ = lanes;
  if (lanes <= 0) {
    lane_ = control_;
    lane_url_.clear();
    return;
  }
  open_lane(protocol::LaneLayout{lanes}.robot_url(options_.lcm_url, lane_robot_));
}

void RunLink::join_lane(const std::string& url) {
  if (url == options_.lcm_url) return;
  open_lane(url);
}

void RunLink::open_lane(const std::string& url) {
  if (url.empty() || url == lane_url_) return;
  lane_ = &lcm_.at(url);
  lane_url_ = url;
  listen_(*lane_);
}

fleet::hello_t RunLink::hello(int robot_id, int64_t last_tick, const std::string& controller) const {
  fleet::hello_t hello{};
  hello.utime = common::epoch_us();
  hello.run_id = run_id_;
  hello.tick = last_tick;
  hello.robot_id = robot_id;
  hello.controller = controller;
  hello.pid = pid_;
  hello.host = host_;
  return hello;
}

}  // namespace fleet::agent
