#include "sim/runner/world_process.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fleet/fleet_event_t.hpp>
#include <fleet/hello_t.hpp>
#include <fleet/robot_command_t.hpp>
#include <fleet/robot_sensors_t.hpp>
#include <fleet/run_control_t.hpp>
#include <fleet/world_state_t.hpp>

#include "common/process_stats.h"
#include "common/stop_flag.h"
#include "common/wall_clock.h"
#include "protocol/lanes.h"
#include "protocol/lcm_connection.h"
#include "protocol/wire_codes.h"
#include "sim/runner/command_check.h"
#include "sim/runner/run_summary.h"
#include "sim/runner/summary_file.h"
#include "sim/scenario/seeded_random.h"
#include "sim/world/neighbour_sensor.h"
#include "sim/world/protocol_kinds.h"
#include "sim/world/robot_metrics.h"
#include "sim/world/sensor_noise.h"
#include "sim/world/world.h"

namespace fleet::sim {
namespace {

constexpr double kAnnounceIntervalS = 0.2;
constexpr double kHeartbeatIntervalS = 0.5;
// Pedestrians farther than this from a robot do not count for its minimum distance (summary.json: null).
constexpr double kPedestrianWatch_m = 5.0;
constexpr uint64_t kNoiseSaltBase = 0x6e6f697300000000ULL;  // "nois" << 32: robot i's ray noise

std::string random_run_id() {
  std::random_device device;
  std::mt19937_64 random((static_cast<uint64_t>(device()) << 32) ^ device() ^ getpid());
  static const char* kHex = "0123456789abcdef";
  std::string id(12, '0');
  for (char& c : id) c = kHex[random() % 16];
  return id;
}

int64_t sim_utime(double sim_time_s) { return static_cast<int64_t>(std::llround(sim_time_s * 1e6)); }

int8_t behavior_or_stop(int8_t behavior) {
  return protocol::to_wire(protocol::behavior_from_wire(behavior).value_or(protocol::Behavior::kStop));
}

int channel_robot_id(const std::string& channel) {
  const std::string prefix = "FLEET_COMMAND_";
  try {
    return std::stoi(channel.substr(prefix.size()));
  } catch (const std::exception&) {
    return -1;
  }
}

// The agent side of one robot, as the world sees it.
struct AgentSlot {
  bool joined{};        // welcomed at least once
  bool lost{};
  int32_t pid{};
  std::string host;
  std::string controller;
  int64_t last_heard_us{};
  // Lockstep: the command of the current tick, once it came.
  bool answered{};
  RobotInput input{brake_input()};
  int8_t behavior{fleet::robot_command_t::BEHAVIOR_STOP};
  int32_t active_rays_mask{};
  // Realtime: the latest command and when it came.
  int64_t last_command_us{};
  int64_t last_applied_tick{-1};
};

class WorldProcess {
 public:
  WorldProcess(const Scenario& scenario, const ProcessOptions& options)
      : scenario_(scenario),
        options_(options),
        run_id_(options.run_id.empty() ? random_run_id() : options.run_id),
        world_(scenario),
        layout_{options.lanes} {
    const int n = world_.robot_count();
    agents_.resize(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      const RobotSpec& robot = scenario.robots[static_cast<size_t>(i)];
      metrics_.emplace_back(robot.start_m, robot.goal_m, StuckRule{});
      if (world_.has_pedestrians()) metrics_.back().enable_pedestrians(scenario_.pedestrians.personal_space_m);
      noise_.emplace_back(scenario.sensors.noise_sigma_m, scenario.sensors.dropout_prob,
                          derive_seed(scenario.seed, kNoiseSaltBase + static_cast<uint64_t>(i)));
      neighbour_noise_.emplace_back(scenario.sensors.neighbours,
                                    neighbour_noise_seed(scenario.seed, i));
    }
    neighbours_.resize(static_cast<size_t>(n));
    rays_.resize(static_cast<size_t>(n));
    exchange_ms_.reserve(static_cast<size_t>(scenario.stepping.max_time_s / scenario.stepping.dt_s) + 1);
    control_ = &lcm_.at(layout_.control_url(options.lcm_url));
    world_lane_ = &lcm_.at(layout_.world_url(options.lcm_url));
    control_->subscribe(protocol::kHelloChannel, &WorldProcess::on_hello, this);
    for (int id = 0; id < n; ++id) {
      const std::string url = layout_.robot_url(options.lcm_url, id);
      const bool new_lane = std::find(lane_urls_.begin(), lane_urls_.end(), url) == lane_urls_.end();
      robot_lane_.push_back(&lcm_.at(url));
      if (new_lane) {
        lane_urls_.push_back(url);
        robot_lane_.back()->subscribe("FLEET_COMMAND_[0-9]+", &WorldProcess::on_command, this);
      }
    }
    started_us_ = common::monotonic_us();
  }

  int run() {
    std::printf("fleet-sim: run %s, scenario %s, %d robots, %s, lcm %s, %d robot lanes\n", run_id_.c_str(),
                scenario_.name.c_str(), world_.robot_count(), options_.lockstep ? "lockstep" : "realtime",
                options_.lcm_url.c_str(), layout_.lanes);
    std::fflush(stdout);
    if (!wait_for_agents()) return finish("aborted");
    publish_control(fleet::run_control_t::START, -1, 0, "");
    wall_start_us_ = common::monotonic_us();
    for (AgentSlot& agent : agents_) agent.last_heard_us = wall_start_us_;  // silence counts from the start, not the hello
    const int64_t max_ticks = static_cast<int64_t>(std::ceil(scenario_.stepping.max_time_s / world_.dt_s() - 1e-9));
    for (tick_ = 0; tick_ < max_ticks; ++tick_) {
      if (common::stop_requested()) {
        abort_reason_ = "stopped by a signal";
        return finish("aborted");
      }
      if (options_.lockstep) {
        lockstep_exchange();
      } else {
        realtime_exchange();
      }
      advance();
      maybe_heartbeat(common::monotonic_us());
      maybe_print_status(false);
      if (all_reached()) return finish("all_reached");
      if (none_driven() && !wait_for_rejoin()) {
        abort_reason_ = "every robot that has not reached its goal lost its agent";
        return finish("aborted");
      }
    }
    return finish("timeout");
  }

 private:
  // ---- the agents' hello / welcome handshake -------------------------------------------------
  bool wait_for_agents() {
    const int64_t deadline_us = common::monotonic_us() + static_cast<int64_t>(options_.hello_timeout_s * 1e6);
    int64_t next_announce_us = 0;
    while (!std::all_of(agents_.begin(), agents_.end(), [](const AgentSlot& a) { return a.joined; })) {
      const int64_t now = common::monotonic_us();
      if (common::stop_requested()) {
        abort_reason_ = "stopped by a signal while waiting for agents";
        return false;
      }
      if (now > deadline_us) {
        std::ostringstream missing;
        for (size_t i = 0; i < agents_.size(); ++i) {
          if (!agents_[i].joined) missing << (missing.tellp() > 0 ? ", " : "") << i;
        }
        abort_reason_ = "timed out after " + std::to_string(static_cast<int>(options_.hello_timeout_s)) +
                        " s waiting for agents: robots " + missing.str() + " never said hello";
        std::fprintf(stderr, "fleet-sim: %s\n", abort_reason_.c_str());
        return false;
      }
      if (now >= next_announce_us) {
        publish_control(fleet::run_control_t::ANNOUNCE, -1, 0, "");
        next_announce_us = now + static_cast<int64_t>(kAnnounceIntervalS * 1e6);
      }
      lcm_.handle_timeout(20);
    }
    return true;
  }

  // No robot left to drive: hold the world still and give a restarted agent
  // the chance to rejoin before giving up.
  bool wait_for_rejoin() {
    std::fprintf(stderr, "fleet-sim: no agent left to drive a robot; waiting %.0f s for one to rejoin\n",
                 options_.rejoin_timeout_s);
    const int64_t deadline_us = common::monotonic_us() + static_cast<int64_t>(options_.rejoin_timeout_s * 1e6);
    while (none_driven()) {
      const int64_t now = common::monotonic_us();
      if (now > deadline_us || common::stop_requested()) return false;
      maybe_heartbeat(now);
      lcm_.handle_timeout(20);
    }
    return true;
  }

  void on_hello(const lcm::ReceiveBuffer* buffer, const std::string&) {
    fleet::hello_t hello;
    if (hello.decode(buffer->data, 0, buffer->data_size) < 0) {
      rejected_.add(Rejection::kUndecodable);
      return;
    }
    if (hello.run_id != run_id_) {
      rejected_.add(Rejection::kForeignRun);
      return;
    }
    const int id = hello.robot_id;
    if (id < 0 || id >= world_.robot_count()) {
      rejected_.add(Rejection::kUnknownRobot);
      publish_control(fleet::run_control_t::REFUSE, id, hello.pid,
                      "no robot " + std::to_string(id) + " in this run (robots 0.." +
                          std::to_string(world_.robot_count() - 1) + ")");
      return;
    }
    AgentSlot& agent = agents_[static_cast<size_t>(id)];
    const int64_t now = common::monotonic_us();
    const bool same_agent = agent.joined && agent.pid == hello.pid && agent.host == hello.host;
    if (agent.joined && !agent.lost && !same_agent) {
      publish_control(fleet::run_control_t::REFUSE, id, hello.pid,
                      "robot " + std::to_string(id) + " is already driven by pid " + std::to_string(agent.pid) +
                          " on " + agent.host);
      publish_event(fleet::fleet_event_t::AGENT_REFUSED, id, 0, -1,
                    "second agent pid " + std::to_string(hello.pid) + " refused");
      return;
    }
    if (!same_agent || agent.lost) {
      const bool rejoin = agent.joined;
      agent.joined = true;
      agent.lost = false;
      agent.pid = hello.pid;
      agent.host = hello.host;
      agent.controller = hello.controller;
      metrics_[static_cast<size_t>(id)].set_lost(false);
      publish_event(fleet::fleet_event_t::AGENT_JOINED, id, 0, -1,
                    std::string(rejoin ? "rejoined" : "joined") + ": pid " + std::to_string(hello.pid) + " on " +
                        hello.host + ", controller " + hello.controller);
    }
    agent.last_heard_us = now;
    publish_control(fleet::run_control_t::WELCOME, id, hello.pid, "");
  }

  // ---- commands ----------------------------------------------------------------------------
  void on_command(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    fleet::robot_command_t command;
    if (command.decode(buffer->data, 0, buffer->data_size) < 0) {
      rejected_.add(Rejection::kUndecodable);
      return;
    }
    const CommandFields fields{command.run_id,        command.tick,         command.robot_id,
                               command.forward_force_n, command.turn_force_n, command.linear_damping};
    const int channel_id = channel_robot_id(channel);
    const int64_t last_applied =
        channel_id >= 0 && channel_id < world_.robot_count() ? agents_[static_cast<size_t>(channel_id)].last_applied_tick : -1;
    const CommandVerdict verdict = check_command(fields, run_id_, world_.robot_count(), channel_id, tick_,
                                                 last_applied, options_.lockstep, limits_);
    if (verdict.rejection != Rejection::kNone) {
      rejected_.add(verdict.rejection);
      return;
    }
    AgentSlot& agent = agents_[static_cast<size_t>(command.robot_id)];
    if (!agent.joined || agent.lost) return;  // must say hello (again) first
    if (options_.lockstep && agent.answered) return;  // the answer to a re-sent tick: already have it
    if (verdict.clamped) ++rejected_.clamped;
    agent.answered = true;
    agent.input = verdict.input;
    agent.behavior = behavior_or_stop(command.behavior);
    agent.active_rays_mask = command.active_rays_mask;
    agent.last_heard_us = common::monotonic_us();
    agent.last_command_us = agent.last_heard_us;
    agent.last_applied_tick = command.tick;
  }

  // Agents whose robot needs no command (it reached its goal) hear no sensor
  // messages: the heartbeat tells them the world is alive.
  void maybe_heartbeat(int64_t now_us) {
    if (now_us < next_heartbeat_us_) return;
    publish_control(fleet::run_control_t::HEARTBEAT, -1, 0, "");
    next_heartbeat_us_ = now_us + static_cast<int64_t>(kHeartbeatIntervalS * 1e6);
  }

  bool needs_command(int id) const {
    const AgentSlot& agent = agents_[static_cast<size_t>(id)];
    return agent.joined && !agent.lost && !metrics_[static_cast<size_t>(id)].reached();
  }

  void lockstep_exchange() {
    const int64_t start_us = common::monotonic_us();  // sensors out -> every command in
    std::vector<int>& waiting = waiting_;  // reused: no allocation per tick
    waiting.clear();
    for (int id = 0; id < world_.robot_count(); ++id) {
      agents_[static_cast<size_t>(id)].answered = false;
      if (needs_command(id)) {
        publish_sensors(id);
        waiting.push_back(id);
      }
    }
    const bool timed = !waiting.empty();
    const int64_t retry_us = static_cast<int64_t>(options_.retry_ms * 1000.0);
    const int64_t deadline_us = start_us + static_cast<int64_t>(options_.deadline_ms * 1000.0);
    int64_t next_retry_us = start_us + retry_us;
    while (true) {
      waiting.erase(std::remove_if(waiting.begin(), waiting.end(),
                                   [this](int id) { return agents_[static_cast<size_t>(id)].answered; }),
                    waiting.end());
      if (waiting.empty()) break;
      const int64_t now = common::monotonic_us();
      if (now >= deadline_us || common::stop_requested()) {
        for (int id : waiting) miss_deadline(id, now);
        break;
      }
      if (now >= next_retry_us) {
        for (int id : waiting) publish_sensors(id);
        resent_sensors_ += static_cast<int64_t>(waiting.size());
        next_retry_us = now + retry_us;
      }
      maybe_heartbeat(now);
      const int64_t wait_us = std::max<int64_t>(0, std::min(next_retry_us, deadline_us) - now);
      lcm_.handle_timeout(static_cast<int>(std::max<int64_t>(1, wait_us / 1000)));
    }
    if (timed) exchange_ms_.push_back(static_cast<float>(common::monotonic_us() - start_us) * 1e-3f);
    for (int id = 0; id < world_.robot_count(); ++id) {
      AgentSlot& agent = agents_[static_cast<size_t>(id)];
      world_.set_robot_input(id, needs_command(id) && agent.answered ? agent.input : brake_input());
    }
  }

  void miss_deadline(int id, int64_t now_us) {
    AgentSlot& agent = agents_[static_cast<size_t>(id)];
    metrics_[static_cast<size_t>(id)].on_missed_deadline();
    agent.behavior = fleet::robot_command_t::BEHAVIOR_STOP;
    publish_event(fleet::fleet_event_t::MISSED_DEADLINE, id, 0, -1,
                  "no command for tick " + std::to_string(tick_) + " within " +
                      std::to_string(static_cast<int>(options_.deadline_ms)) + " ms");
    if (now_us - agent.last_heard_us > static_cast<int64_t>(options_.lost_timeout_s * 1e6)) declare_lost(id);
  }

  void declare_lost(int id) {
    AgentSlot& agent = agents_[static_cast<size_t>(id)];
    agent.lost = true;
    metrics_[static_cast<size_t>(id)].set_lost(true);
    publish_event(fleet::fleet_event_t::AGENT_LOST, id, 0, -1,
                  "agent pid " + std::to_string(agent.pid) + " silent for more than " +
                      std::to_string(options_.lost_timeout_s) + " s; robot stopped");
    std::fprintf(stderr, "fleet-sim: robot %d lost its agent (pid %d)\n", id, agent.pid);
  }

  void realtime_exchange() {
    const int64_t period_us = static_cast<int64_t>(1e6 / scenario_.stepping.control_rate_hz);
    if (next_period_us_ == 0) next_period_us_ = common::monotonic_us();
    for (int id = 0; id < world_.robot_count(); ++id) {
      if (needs_command(id)) publish_sensors(id);
    }
    next_period_us_ += period_us;
    while (true) {
      const int64_t now = common::monotonic_us();
      if (now >= next_period_us_) break;
      lcm_.handle_timeout(static_cast<int>(std::max<int64_t>(1, (next_period_us_ - now) / 1000)));
    }
    const int64_t now = common::monotonic_us();
    if (now - next_period_us_ > period_us) {
      ++overruns_;
      next_period_us_ = now;  // do not try to catch up
    }
    const int64_t timeout_us = static_cast<int64_t>(options_.command_timeout_s * 1e6);
    for (int id = 0; id < world_.robot_count(); ++id) {
      AgentSlot& agent = agents_[static_cast<size_t>(id)];
      const bool fresh = agent.last_command_us > 0 && now - agent.last_command_us <= timeout_us;
      if (needs_command(id) && !fresh && agent.last_command_us > 0) agent.behavior = fleet::robot_command_t::BEHAVIOR_STOP;
      world_.set_robot_input(id, needs_command(id) && fresh ? agent.input : brake_input());
      if (needs_command(id) && now - agent.last_heard_us > static_cast<int64_t>(options_.lost_timeout_s * 1e6)) {
        declare_lost(id);
      }
    }
  }

  // ---- stepping and accounting ---------------------------------------------------------------
  void advance() {
    const int substeps =
        std::max(1, static_cast<int>(std::lround(1.0 / (scenario_.stepping.control_rate_hz * world_.dt_s()))));
    for (int s = 0; s < substeps; ++s) {
      world_.step();
      for (const Collision& c : world_.collisions()) {
        metrics_[static_cast<size_t>(c.robot_id)].on_collision(c.other.kind, c.at_fault);
        const auto other_kind = protocol_body_kind(c.other.kind);
        publish_event(fleet::fleet_event_t::COLLISION, c.robot_id, other_kind ? protocol::to_wire(*other_kind) : int8_t{0},
                      c.other.id,
                      c.at_fault ? "collision (at fault)" : "collision (struck)");
      }
    }
    for (int id = 0; id < world_.robot_count(); ++id) {
      RobotMetrics& m = metrics_[static_cast<size_t>(id)];
      const RobotPose pose = world_.robot_pose(id);
      if (m.on_moved(pose.position_m, world_.sim_time_s())) {
        publish_event(fleet::fleet_event_t::ROBOT_STUCK, id, 0, -1, "no progress toward the goal");
      }
      m.on_clearance(world_.clearance_m(id));
      if (world_.has_pedestrians()) {
        // The nearest pedestrian within kPedestrianWatch_m counts for the minimum distance.
        world_.pedestrians_near(id, std::max(kPedestrianWatch_m, scenario_.pedestrians.personal_space_m),
                                pedestrian_gaps_);
        m.on_pedestrians(pedestrian_gaps_, substeps * world_.dt_s());
      }
      const RobotSpec& spec = scenario_.robots[static_cast<size_t>(id)];
      if (!m.reached() && (pose.position_m - spec.goal_m).norm() <= scenario_.goal_radius_m) {
        m.on_reached(world_.sim_time_s());
        publish_event(fleet::fleet_event_t::GOAL_REACHED, id, 0, -1, "goal reached");
      }
    }
    publish_world();
  }

  bool all_reached() const {
    return std::all_of(metrics_.begin(), metrics_.end(), [](const RobotMetrics& m) { return m.reached(); });
  }

  bool none_driven() const {
    for (int id = 0; id < world_.robot_count(); ++id) {
      if (!metrics_[static_cast<size_t>(id)].reached() && !agents_[static_cast<size_t>(id)].lost) return false;
    }
    return true;
  }

  int finish(const std::string& outcome) {
    outcome_ = outcome;
    for (int i = 0; i < 3; ++i) publish_control(fleet::run_control_t::STOP, -1, 0, outcome);
    publish_event(fleet::fleet_event_t::RUN_END, -1, 0, -1, outcome);
    maybe_print_status(true);
    write_summary();
    std::printf("fleet-sim: run %s ended: %s after %lld ticks, %.2f s simulated\n", run_id_.c_str(),
                outcome.c_str(), static_cast<long long>(ticks_done()), world_.sim_time_s());
    std::fflush(stdout);
    return outcome == "aborted" ? kExitAborted : kExitCompleted;
  }

  int64_t ticks_done() const { return static_cast<int64_t>(std::llround(world_.sim_time_s() / world_.dt_s())); }

  double wall_time_s() const {
    return wall_start_us_ == 0 ? 0.0 : static_cast<double>(common::monotonic_us() - wall_start_us_) * 1e-6;
  }

  void maybe_print_status(bool force) {
    const int64_t now = common::monotonic_us();
    if (!force && now < next_status_us_) return;
    next_status_us_ = now + static_cast<int64_t>(options_.status_interval_s * 1e6);
    const double wall = wall_time_s();
    const int reached =
        static_cast<int>(std::count_if(metrics_.begin(), metrics_.end(), [](const RobotMetrics& m) { return m.reached(); }));
    std::printf("status tick=%lld sim_time_s=%.2f rtf=%.1f reached=%d/%d\n", static_cast<long long>(ticks_done()),
                world_.sim_time_s(), wall > 0.0 ? world_.sim_time_s() / wall : 0.0, reached, world_.robot_count());
    std::fflush(stdout);
  }

  void write_summary() {
    if (options_.summary_path.empty()) return;
    RunFacts facts;
    facts.scenario = scenario_.name;
    facts.seed = scenario_.seed;
    facts.mode = options_.lockstep ? "lockstep" : "realtime";
    facts.run_id = run_id_;
    facts.controller = options_.controller;
    facts.ticks = ticks_done();
    facts.sim_time_s = world_.sim_time_s();
    facts.wall_time_s = wall_time_s();
    facts.outcome = outcome_;
    facts.abort_reason = abort_reason_;
    facts.overruns = overruns_;
    facts.resent_sensors = resent_sensors_;
    facts.tick_latency_ms = latency_percentiles(exchange_ms_);
    facts.peak_rss_mb = common::peak_rss_mb();
    facts.rejected = rejected_;
    save_summary(options_.summary_path, summary_json(facts, metrics_), stdout, stderr);  // on stdout if not on disk
  }

  // ---- publishing ------------------------------------------------------------------------------
  void publish_sensors(int id) {
    const RobotPose pose = world_.robot_pose(id);
    std::vector<RayHit>& hits = rays_[static_cast<size_t>(id)];
    // Sensing happens once per tick; a re-send repeats the same reading.
    if (sensed_tick_.size() != agents_.size()) sensed_tick_.assign(agents_.size(), -1);
    if (sensed_tick_[static_cast<size_t>(id)] != tick_) {
      world_.cast_rays(id, hits);
      sensed_tick_[static_cast<size_t>(id)] = tick_;
      SensorNoise& noise = noise_[static_cast<size_t>(id)];
      const auto& layout = scenario_.sensors.rays;
      for (size_t i = 0; i < hits.size(); ++i) {
        const NoisyRange reading = noise.apply(hits[i].range_m, hits[i].hit, layout[i].max_range_m);
        hits[i].range_m = reading.range_m;
        if (!reading.hit) hits[i].hit = false;
      }
      sense_neighbours(id);
    }
    const double c = std::cos(pose.yaw_rad);
    const double s = std::sin(pose.yaw_rad);
    fleet::robot_sensors_t& msg = sensors_msg_;  // reused: its ray array keeps its capacity
    msg.utime = sim_utime(world_.sim_time_s());
    msg.run_id = run_id_;
    msg.tick = tick_;
    msg.sim_time_s = world_.sim_time_s();
    msg.robot_id = id;
    msg.x_m = pose.position_m.x();
    msg.y_m = pose.position_m.y();
    msg.z_m = pose.z_m;
    msg.yaw_rad = pose.yaw_rad;
    msg.vx_mps = c * pose.velocity_mps.x() + s * pose.velocity_mps.y();
    msg.vy_mps = -s * pose.velocity_mps.x() + c * pose.velocity_mps.y();
    msg.yaw_rate_radps = pose.yaw_rate_radps;
    const RobotSpec& spec = scenario_.robots[static_cast<size_t>(id)];
    msg.goal_x_m = spec.goal_m.x();
    msg.goal_y_m = spec.goal_m.y();
    fill_rays(hits, msg.rays);
    msg.num_rays = static_cast<int32_t>(msg.rays.size());
    fill_neighbours(neighbours_[static_cast<size_t>(id)], msg.neighbours);
    msg.num_neighbours = static_cast<int32_t>(msg.neighbours.size());
    robot_lane_[static_cast<size_t>(id)]->publish(protocol::sensors_channel(id), &msg);
  }

  // The neighbour sensor's reading of this tick (none without the sensor).
  void sense_neighbours(int id) {
    const NeighbourSensorSpec& spec = scenario_.sensors.neighbours;
    if (!spec.enabled) return;
    if (beacons_tick_ != tick_) {  // every robot's state once per tick
      beacons_.resize(agents_.size());
      for (size_t j = 0; j < beacons_.size(); ++j) {
        const RobotPose p = world_.robot_pose(static_cast<int>(j));
        beacons_[j] = {p.position_m, p.yaw_rad, p.velocity_mps};
      }
      beacons_tick_ = tick_;
    }
    const Eigen::Vector3d& half = scenario_.robot_body.half_extents_m;
    auto& readings = neighbours_[static_cast<size_t>(id)];
    readings = neighbours_within(beacons_, id, spec.radius_m, std::hypot(half.x(), half.y()));
    neighbour_noise_[static_cast<size_t>(id)].apply(readings);
  }

  static void fill_neighbours(const std::vector<NeighbourReading>& readings,
                              std::vector<fleet::neighbour_t>& out) {
    out.resize(readings.size());
    for (size_t i = 0; i < readings.size(); ++i) {
      const NeighbourReading& r = readings[i];
      out[i].robot_id = r.robot_id;
      out[i].rel_x_m = static_cast<float>(r.rel_position_m.x());
      out[i].rel_y_m = static_cast<float>(r.rel_position_m.y());
      out[i].vx_mps = static_cast<float>(r.velocity_mps.x());
      out[i].vy_mps = static_cast<float>(r.velocity_mps.y());
      out[i].radius_m = static_cast<float>(r.radius_m);
    }
  }

  void fill_rays(const std::vector<RayHit>& hits, std::vector<fleet::ray_reading_t>& out) const {
    const auto& layout = scenario_.sensors.rays;
    out.resize(hits.size());
    for (size_t i = 0; i < hits.size(); ++i) {
      out[i].angle_rad = static_cast<float>(layout[i].angle_rad);
      out[i].max_range_m = static_cast<float>(layout[i].max_range_m);
      out[i].range_m = static_cast<float>(hits[i].range_m);
      out[i].hit_kind = protocol::to_wire(hits[i].hit ? protocol_hit_kind(hits[i].what.kind) : protocol::HitKind::kNone);
    }
  }

  void publish_world() {
    world_.snapshot(bodies_);
    fleet::world_state_t& msg = world_msg_;
    msg.utime = sim_utime(world_.sim_time_s());
    msg.run_id = run_id_;
    msg.tick = tick_;
    msg.sim_time_s = world_.sim_time_s();
    msg.scenario = scenario_.name;
    msg.arena_x_m = static_cast<float>(scenario_.arena.size_x_m);
    msg.arena_y_m = static_cast<float>(scenario_.arena.size_y_m);
    msg.bodies.resize(bodies_.size());
    for (size_t i = 0; i < bodies_.size(); ++i) {
      const BodySnapshot& b = bodies_[i];
      fleet::body_t& out = msg.bodies[i];
      out.id = b.tag.id;
      out.kind = protocol::to_wire(protocol_body_kind(b.tag.kind).value_or(protocol::BodyKind::kStatic));
      if (b.tag.kind == BodyKind::kMoving && world_.is_pedestrian(b.tag.id)) {
        out.kind = protocol::to_wire(protocol::BodyKind::kPedestrian);
      }
      out.x_m = static_cast<float>(b.center_m.x());
      out.y_m = static_cast<float>(b.center_m.y());
      out.z_m = static_cast<float>(b.center_m.z());
      out.yaw_rad = static_cast<float>(b.yaw_rad);
      out.half_x_m = static_cast<float>(b.half_extents_m.x());
      out.half_y_m = static_cast<float>(b.half_extents_m.y());
      out.half_z_m = static_cast<float>(b.half_extents_m.z());
    }
    msg.num_bodies = static_cast<int32_t>(msg.bodies.size());
    msg.robots.resize(agents_.size());
    for (size_t i = 0; i < agents_.size(); ++i) {
      const AgentSlot& agent = agents_[i];
      fleet::robot_state_t& out = msg.robots[i];
      const RobotPose pose = world_.robot_pose(static_cast<int>(i));
      out.robot_id = static_cast<int32_t>(i);
      out.status = protocol::to_wire(protocol_status(metrics_[i].status()));
      out.behavior = metrics_[i].reached() ? fleet::robot_command_t::BEHAVIOR_STOP : agent.behavior;
      out.goal_x_m = static_cast<float>(scenario_.robots[i].goal_m.x());
      out.goal_y_m = static_cast<float>(scenario_.robots[i].goal_m.y());
      out.speed_mps = static_cast<float>(std::cos(pose.yaw_rad) * pose.velocity_mps.x() +
                                         std::sin(pose.yaw_rad) * pose.velocity_mps.y());
      out.active_rays_mask = agent.active_rays_mask;
      fill_rays(rays_[i], out.rays);
      out.num_rays = static_cast<int32_t>(out.rays.size());
    }
    msg.num_robots = static_cast<int32_t>(msg.robots.size());
    world_lane_->publish(protocol::kWorldChannel, &msg);
  }

  void publish_event(int8_t kind, int robot_id, int8_t other_kind, int other_id, const std::string& text) {
    fleet::fleet_event_t msg;
    msg.utime = sim_utime(world_.sim_time_s());
    msg.run_id = run_id_;
    msg.tick = tick_;
    msg.sim_time_s = world_.sim_time_s();
    msg.kind = kind;
    msg.robot_id = robot_id;
    msg.other_kind = other_kind;
    msg.other_id = other_id;
    msg.text = text;
    control_->publish(protocol::kEventsChannel, &msg);
  }

  void publish_control(int8_t kind, int robot_id, int32_t pid, const std::string& reason) {
    fleet::run_control_t msg;
    msg.utime = sim_utime(world_.sim_time_s());
    msg.run_id = run_id_;
    msg.tick = tick_;
    msg.kind = kind;
    msg.num_robots = world_.robot_count();
    msg.lanes = layout_.lanes;
    msg.robot_id = robot_id;
    msg.pid = pid;
    msg.reason = reason;
    msg.num_params = 0;
    if (kind == fleet::run_control_t::WELCOME && robot_id >= 0 && robot_id < world_.robot_count()) {
      const RobotSpec& spec = scenario_.robots[static_cast<size_t>(robot_id)];
      msg.controller = spec.controller.empty() ? options_.controller : spec.controller;
      msg.lane_url = layout_.robot_url(options_.lcm_url, robot_id);
      // The world is the authority on the body and the control period; the
      // scenario's per-robot parameters may override them.
      const RobotBodySpec& body = scenario_.robot_body;
      const Eigen::Vector3d& h = body.half_extents_m;
      msg.physics.mass_kg = body.mass_kg;
      msg.physics.yaw_inertia_kgm2 = body.mass_kg * 4.0 * (h.x() * h.x() + h.y() * h.y()) / 12.0;
      msg.physics.lever_arm_m = h.x();
      msg.physics.half_extent_m = std::max(h.x(), h.y());
      msg.physics.radius_m = h.head<2>().norm();
      msg.physics.control_dt_s = 1.0 / scenario_.stepping.control_rate_hz;
      for (const auto& [name, value] : spec.controller_params) {
        msg.param_names.push_back(name);
        msg.param_values.push_back(value);
      }
      msg.num_params = static_cast<int32_t>(msg.param_names.size());
    }
    control_->publish(protocol::kControlChannel, &msg);
  }

  const Scenario& scenario_;
  ProcessOptions options_;
  std::string run_id_;
  World world_;
  protocol::LaneLayout layout_;
  protocol::LcmGroup lcm_;
  lcm::LCM* control_{};                  // hello, control, events
  lcm::LCM* world_lane_{};               // FLEET_WORLD
  std::vector<lcm::LCM*> robot_lane_;    // by robot id: its sensors and commands
  std::vector<std::string> lane_urls_;
  std::vector<AgentSlot> agents_;
  std::vector<RobotMetrics> metrics_;
  std::vector<std::pair<int, double>> pedestrian_gaps_;  // scratch
  std::vector<SensorNoise> noise_;
  std::vector<NeighbourNoise> neighbour_noise_;
  std::vector<std::vector<NeighbourReading>> neighbours_;  // per robot, the tick's reading
  std::vector<BeaconState> beacons_;
  int64_t beacons_tick_{-1};
  std::vector<std::vector<RayHit>> rays_;
  std::vector<int64_t> sensed_tick_;
  std::vector<BodySnapshot> bodies_;
  fleet::world_state_t world_msg_;
  fleet::robot_sensors_t sensors_msg_;
  CommandLimits limits_;
  RejectionCounts rejected_;
  int64_t tick_{0};
  int64_t started_us_{0};
  int64_t wall_start_us_{0};
  int64_t next_status_us_{0};
  int64_t next_heartbeat_us_{0};
  int64_t next_period_us_{0};
  int64_t overruns_{0};
  int64_t resent_sensors_{0};
  std::vector<float> exchange_ms_;
  std::vector<int> waiting_;        // lockstep: robots whose command of this tick is missing  // lockstep: sensors out -> last command in, per tick
  std::string outcome_;
  std::string abort_reason_;
};

}  // namespace

int run_world_process(const Scenario& scenario, const ProcessOptions& options) {
  WorldProcess process(scenario, options);
  return process.run();
}

}  // namespace fleet::sim
