#include "sim/runner/run_coordinator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "protocol/wire_codes.h"
#include "sim/world/protocol_kinds.h"

namespace fleet::sim {
namespace {

constexpr double kAnnounceIntervalS = 0.2;
constexpr double kHeartbeatIntervalS = 0.5;
// Lockstep re-sends to a stalled exchange back off to this many retry intervals apart.
constexpr int64_t kMaxRetryGaps = 16;

int64_t sim_utime(double sim_time_s) { return static_cast<int64_t>(std::llround(sim_time_s * 1e6)); }

int8_t behavior_or_stop(int8_t behavior) {
  return protocol::to_wire(protocol::behavior_from_wire(behavior).value_or(protocol::Behavior::kStop));
}

void fill_neighbours(const std::vector<NeighbourReading>& readings, std::vector<fleet::neighbour_t>& out) {
  out.resize(readings.size());
  for (size_t i = 0; i < readings.size(); ++i) {
    const NeighbourReading& r = readings[i];
    out[i].robot_id = r.robot_id;
    out[i].kind = protocol::to_wire(r.kind);
    out[i].rel_x_m = static_cast<float>(r.rel_position_m.x());
    out[i].rel_y_m = static_cast<float>(r.rel_position_m.y());
    out[i].vx_mps = static_cast<float>(r.velocity_mps.x());
    out[i].vy_mps = static_cast<float>(r.velocity_mps.y());
    out[i].radius_m = static_cast<float>(r.radius_m);
  }
}

fleet::body_t to_wire_body(const BodySnapshot& b, const World& world) {
  fleet::body_t out;
  out.id = b.tag.id;
  out.kind = protocol::to_wire(protocol_body_kind(b.tag.kind).value_or(protocol::BodyKind::kStatic));
  if (b.tag.kind == BodyKind::kMoving && world.is_pedestrian(b.tag.id)) {
    out.kind = protocol::to_wire(protocol::BodyKind::kPedestrian);
  }
  out.x_m = static_cast<float>(b.center_m.x());
  out.y_m = static_cast<float>(b.center_m.y());
  out.z_m = static_cast<float>(b.center_m.z());
  out.yaw_rad = static_cast<float>(b.yaw_rad);
  out.half_x_m = static_cast<float>(b.half_extents_m.x());
  out.half_y_m = static_cast<float>(b.half_extents_m.y());
  out.half_z_m = static_cast<float>(b.half_extents_m.z());
  return out;
}

}  // namespace

int lost_after_missed_deadlines(const ProcessOptions& options) {
  return std::max(1, static_cast<int>(std::ceil(options.lost_timeout_s * 1e3 / options.deadline_ms - 1e-9)));
}

RunCoordinator::RunCoordinator(const Scenario& scenario, const ProcessOptions& options, RunBus& bus, RunClock& clock,
                               RunConsole& console)
    : scenario_(scenario),
      options_(options),
      bus_(bus),
      clock_(clock),
      console_(console),
      loop_(scenario, options.threads),
      layout_{options.lanes} {
  if (options_.run_id.empty()) throw std::invalid_argument("RunCoordinator: no run id");
  agents_.resize(static_cast<size_t>(loop_.robot_count()));
  exchange_ms_.reserve(static_cast<size_t>(scenario.stepping.max_time_s / scenario.stepping.dt_s) + 1);
}

RunFacts RunCoordinator::facts() const {
  RunFacts facts;
  facts.scenario = scenario_.name;
  facts.seed = scenario_.seed;
  facts.mode = options_.lockstep ? "lockstep" : "realtime";
  facts.run_id = options_.run_id;
  facts.controller = options_.controller;
  facts.ticks = ticks_done();
  facts.sim_time_s = loop_.world().sim_time_s();
  facts.wall_time_s = outcome_.empty() ? wall_time_s() : final_wall_s_;
  facts.outcome = outcome_;
  facts.abort_reason = abort_reason_;
  facts.overruns = overruns_;
  facts.resent_sensors = resent_sensors_;
  facts.tick_latency_ms = latency_percentiles(exchange_ms_);
  facts.rejected = rejected_;
  return facts;
}

int RunCoordinator::run() {
  console_.say("fleet-sim: run " + options_.run_id + ", scenario " + scenario_.name + ", " +
               std::to_string(loop_.robot_count()) + " robots, " + (options_.lockstep ? "lockstep" : "realtime") +
               ", lcm " + options_.lcm_url + ", " + std::to_string(layout_.lanes) + " robot lanes");
  publish_scene();  // a viewer or recorder started before the world has it at once
  if (!wait_for_agents()) return finish("aborted");
  publish_control(fleet::run_control_t::START, -1, 0, "");
  wall_start_us_ = clock_.now_us();
  // An agent's silence counts from the start, not from its hello: the first agents
  // may have waited seconds for the last one (200 agents: 122 were lost at tick 0).
  for (AgentSlot& agent : agents_) agent.last_heard_us = wall_start_us_;
  const int64_t max_ticks = static_cast<int64_t>(std::ceil(scenario_.stepping.max_time_s / loop_.world().dt_s() - 1e-9));
  for (tick_ = 0; tick_ < max_ticks; ++tick_) {
    if (tick_ % kSceneEveryTicks == 0) publish_scene();  // for late listeners, deterministic in ticks
    if (clock_.stop_requested()) {
      abort_reason_ = "stopped by a signal";
      return finish("aborted");
    }
    if (options_.lockstep) {
      lockstep_exchange();
    } else {
      realtime_exchange();
    }
    advance();
    maybe_heartbeat(clock_.now_us());
    maybe_print_status(false);
    if (loop_.all_reached()) return finish("all_reached");
    if (none_driven() && !wait_for_rejoin()) {
      abort_reason_ = "every robot that has not reached its goal lost its agent";
      return finish("aborted");
    }
  }
  return finish("timeout");
}

// ---- the agents' hello / welcome handshake -------------------------------------------------
bool RunCoordinator::wait_for_agents() {
  const int64_t deadline_us = clock_.now_us() + static_cast<int64_t>(options_.hello_timeout_s * 1e6);
  int64_t next_announce_us = 0;
  while (!std::all_of(agents_.begin(), agents_.end(), [](const AgentSlot& a) { return a.joined; })) {
    const int64_t now = clock_.now_us();
    if (clock_.stop_requested()) {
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
      console_.warn("fleet-sim: " + abort_reason_);
      return false;
    }
    if (now >= next_announce_us) {
      publish_control(fleet::run_control_t::ANNOUNCE, -1, 0, "");
      next_announce_us = now + static_cast<int64_t>(kAnnounceIntervalS * 1e6);
    }
    bus_.wait(20, *this);
  }
  return true;
}

// No robot left to drive: hold the world still and give a restarted agent
// the chance to rejoin before giving up.
bool RunCoordinator::wait_for_rejoin() {
  console_.warn("fleet-sim: no agent left to drive a robot; waiting " +
                std::to_string(static_cast<int>(std::lround(options_.rejoin_timeout_s))) + " s for one to rejoin");
  const int64_t deadline_us = clock_.now_us() + static_cast<int64_t>(options_.rejoin_timeout_s * 1e6);
  while (none_driven()) {
    const int64_t now = clock_.now_us();
    if (now > deadline_us || clock_.stop_requested()) return false;
    maybe_heartbeat(now);
    bus_.wait(20, *this);
  }
  return true;
}

void RunCoordinator::on_hello(const fleet::hello_t& hello) {
  if (hello.run_id != options_.run_id) {
    rejected_.add(Rejection::kForeignRun);
    return;
  }
  const int id = hello.robot_id;
  if (id < 0 || id >= loop_.robot_count()) {
    rejected_.add(Rejection::kUnknownRobot);
    publish_control(fleet::run_control_t::REFUSE, id, hello.pid,
                    "no robot " + std::to_string(id) + " in this run (robots 0.." +
                        std::to_string(loop_.robot_count() - 1) + ")");
    return;
  }
  AgentSlot& agent = agents_[static_cast<size_t>(id)];
  const int64_t now = clock_.now_us();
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
    agent.missed_in_row = 0;
    agent.pid = hello.pid;
    agent.host = hello.host;
    agent.controller = hello.controller;
    loop_.metrics(id).set_lost(false);
    publish_event(fleet::fleet_event_t::AGENT_JOINED, id, 0, -1,
                  std::string(rejoin ? "rejoined" : "joined") + ": pid " + std::to_string(hello.pid) + " on " +
                      hello.host + ", controller " + hello.controller);
  }
  agent.last_heard_us = now;
  publish_control(fleet::run_control_t::WELCOME, id, hello.pid, "");
}

// ---- commands ----------------------------------------------------------------------------
void RunCoordinator::on_command(const fleet::robot_command_t& command, int channel_id) {
  const CommandFields fields{command.run_id,        command.tick,         command.robot_id,
                             command.forward_force_n, command.turn_force_n, command.linear_damping,
                             command.mode,          command.v_mps,        command.w_radps};
  const int64_t last_applied =
      channel_id >= 0 && channel_id < loop_.robot_count() ? agents_[static_cast<size_t>(channel_id)].last_applied_tick : -1;
  const CommandVerdict verdict = check_command(fields, options_.run_id, loop_.robot_count(), channel_id, tick_,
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
  agent.last_heard_us = clock_.now_us();
  agent.last_command_us = agent.last_heard_us;
  agent.last_applied_tick = command.tick;
  agent.missed_in_row = 0;
}

void RunCoordinator::on_silent(int robot_id) {
  if (robot_id >= 0 && robot_id < loop_.robot_count()) agents_[static_cast<size_t>(robot_id)].silent = true;
}

// Agents whose robot needs no command (it reached its goal) hear no sensor
// messages: the heartbeat tells them the world is alive.
void RunCoordinator::maybe_heartbeat(int64_t now_us) {
  if (now_us < next_heartbeat_us_) return;
  publish_control(fleet::run_control_t::HEARTBEAT, -1, 0, "");
  next_heartbeat_us_ = now_us + static_cast<int64_t>(kHeartbeatIntervalS * 1e6);
}

bool RunCoordinator::needs_command(int id) const {
  const AgentSlot& agent = agents_[static_cast<size_t>(id)];
  return agent.joined && !agent.lost && !loop_.metrics(id).reached();
}

void RunCoordinator::lockstep_exchange() {
  const int64_t start_us = clock_.now_us();  // sensors out -> every command in
  std::vector<int>& waiting = waiting_;  // reused: no allocation per tick
  waiting.clear();
  for (int id = 0; id < loop_.robot_count(); ++id) {
    agents_[static_cast<size_t>(id)].answered = false;
    agents_[static_cast<size_t>(id)].silent = false;
    if (needs_command(id)) waiting.push_back(id);
  }
  loop_.sense_all(waiting, tick_);  // every ray of the tick at once, on the World's threads
  for (int id : waiting) publish_sensors(id);
  const bool timed = !waiting.empty();
  // Re-sends go out only when the exchange has stalled: no command for the retry
  // gap since the sensors went out, the last command or the last re-send; each
  // re-send doubles the gap (up to kMaxRetryGaps times --retry-ms, or four times
  // the start when that is longer). The gap a tick starts with adapts like TCP's
  // retransmission timeout: after a tick that needed no re-send, twice the
  // smoothed exchange time of such ticks (SRTT: the first sample, then gain 1/8);
  // after a tick that did, the gap of its last re-send (Karn's rule: a re-sent
  // tick's time is no sample); never below --retry-ms, never above a quarter of
  // the deadline. At 1000 agent processes on 2 cores a tick takes seconds however
  // prompt the agents are, and re-sending every 20 ms to everyone still waiting
  // multiplied the tick's traffic (each re-send also wakes the robot's lane-mates
  // and draws a cached answer) until the agents fell behind for good. A re-send
  // never changes what is computed: the agent answers a repeated tick with the
  // same command.
  const int64_t retry_us = static_cast<int64_t>(options_.retry_ms * 1000.0);
  const int64_t deadline_us = start_us + static_cast<int64_t>(options_.deadline_ms * 1000.0);
  if (retry_base_us_ == 0) retry_base_us_ = retry_us;
  int64_t retry_gap_us = retry_base_us_;
  int64_t last_resend_gap_us = 0;  // the gap that elapsed before the latest re-send
  // The gap runs from when the last sensor message went out (at 1000 robots
  // sending them takes longer than a gap), and a re-send needs a wait for
  // commands in between: what queued meanwhile is read before anything goes again.
  int64_t next_retry_us = clock_.now_us() + retry_gap_us;
  bool waited = false;
  size_t still_waiting = waiting.size();
  while (true) {
    waiting.erase(std::remove_if(waiting.begin(), waiting.end(),
                                 [this](int id) { return agents_[static_cast<size_t>(id)].answered; }),
                  waiting.end());
    if (waiting.empty()) break;
    const int64_t now = clock_.now_us();
    if (waiting.size() < still_waiting) {  // progress: the agents are getting through
      still_waiting = waiting.size();
      next_retry_us = now + retry_gap_us;
    }
    if (std::all_of(waiting.begin(), waiting.end(), [this](int id) { return agents_[static_cast<size_t>(id)].silent; })) {
      for (int id : waiting) miss_deadline(id, now);
      break;
    }
    if (now >= deadline_us || clock_.stop_requested()) {
      for (int id : waiting) miss_deadline(id, now);
      break;
    }
    if (now >= next_retry_us && waited) {
      waited = false;
      for (int id : waiting) publish_sensors(id);
      resent_sensors_ += static_cast<int64_t>(waiting.size());
      last_resend_gap_us = retry_gap_us;
      retry_gap_us = std::min(retry_gap_us * 2, std::max(retry_us * kMaxRetryGaps, 4 * retry_base_us_));
      next_retry_us = now + retry_gap_us;
    }
    maybe_heartbeat(now);
    const int64_t wait_us = std::max<int64_t>(0, std::min(next_retry_us, deadline_us) - now);
    bus_.wait(static_cast<int>(std::max<int64_t>(1, wait_us / 1000)), *this);
    waited = true;
  }
  if (timed) {
    const int64_t exchange_us = clock_.now_us() - start_us;
    exchange_ms_.push_back(static_cast<float>(exchange_us) * 1e-3f);
    if (last_resend_gap_us == 0) {
      const double sample = static_cast<double>(exchange_us);
      smoothed_exchange_us_ = smoothed_exchange_us_ == 0.0 ? sample : smoothed_exchange_us_ + (sample - smoothed_exchange_us_) / 8.0;
      retry_base_us_ = static_cast<int64_t>(2.0 * smoothed_exchange_us_);
    } else {
      retry_base_us_ = last_resend_gap_us;
    }
    retry_base_us_ = std::max(retry_us, std::min(retry_base_us_, (deadline_us - start_us) / 4));
  }
  for (int id = 0; id < loop_.robot_count(); ++id) {
    AgentSlot& agent = agents_[static_cast<size_t>(id)];
    loop_.set_input(id, needs_command(id) && agent.answered ? agent.input : brake_input());
  }
}

void RunCoordinator::miss_deadline(int id, int64_t /*now_us*/) {
  AgentSlot& agent = agents_[static_cast<size_t>(id)];
  loop_.metrics(id).on_missed_deadline();
  agent.behavior = fleet::robot_command_t::BEHAVIOR_STOP;
  publish_event(fleet::fleet_event_t::MISSED_DEADLINE, id, 0, -1,
                "no command for tick " + std::to_string(tick_) + " within " +
                    std::to_string(static_cast<int>(options_.deadline_ms)) + " ms");
  // Lockstep counts the lost timeout in deadlines, so a silent agent is lost at an
  // exact tick: its ceil(lost_timeout / deadline)-th missed deadline in a row.
  if (++agent.missed_in_row >= lost_after_missed_deadlines(options_)) declare_lost(id);
}

void RunCoordinator::declare_lost(int id) {
  AgentSlot& agent = agents_[static_cast<size_t>(id)];
  agent.lost = true;
  loop_.metrics(id).set_lost(true);
  publish_event(fleet::fleet_event_t::AGENT_LOST, id, 0, -1,
                "agent pid " + std::to_string(agent.pid) + " silent for more than " +
                    std::to_string(options_.lost_timeout_s) + " s; robot stopped");
  console_.warn("fleet-sim: robot " + std::to_string(id) + " lost its agent (pid " + std::to_string(agent.pid) + ")");
}

void RunCoordinator::realtime_exchange() {
  const int64_t period_us = static_cast<int64_t>(1e6 / scenario_.stepping.control_rate_hz);
  if (next_period_us_ == 0) next_period_us_ = clock_.now_us();
  waiting_.clear();
  for (int id = 0; id < loop_.robot_count(); ++id) {
    if (needs_command(id)) waiting_.push_back(id);
  }
  loop_.sense_all(waiting_, tick_);
  for (int id : waiting_) publish_sensors(id);
  next_period_us_ += period_us;
  while (true) {
    const int64_t now = clock_.now_us();
    if (now >= next_period_us_) break;
    bus_.wait(static_cast<int>(std::max<int64_t>(1, (next_period_us_ - now) / 1000)), *this);
  }
  const int64_t now = clock_.now_us();
  if (now - next_period_us_ > period_us) {
    ++overruns_;
    next_period_us_ = now;  // do not try to catch up
  }
  const int64_t timeout_us = static_cast<int64_t>(options_.command_timeout_s * 1e6);
  for (int id = 0; id < loop_.robot_count(); ++id) {
    AgentSlot& agent = agents_[static_cast<size_t>(id)];
    const bool fresh = agent.last_command_us > 0 && now - agent.last_command_us <= timeout_us;
    if (needs_command(id) && !fresh && agent.last_command_us > 0) agent.behavior = fleet::robot_command_t::BEHAVIOR_STOP;
    loop_.set_input(id, needs_command(id) && fresh ? agent.input : brake_input());
    if (needs_command(id) && now - agent.last_heard_us > static_cast<int64_t>(options_.lost_timeout_s * 1e6)) {
      declare_lost(id);
    }
  }
}

// ---- stepping and accounting ---------------------------------------------------------------
void RunCoordinator::advance() {
  for (const LoopEvent& event : loop_.advance()) {
    switch (event.kind) {
      case LoopEvent::Kind::kCollision: {
        const Collision& c = event.collision;
        const auto other_kind = protocol_body_kind(c.other.kind);
        publish_event(fleet::fleet_event_t::COLLISION, c.robot_id,
                      other_kind ? protocol::to_wire(*other_kind) : int8_t{0}, c.other.id,
                      c.at_fault ? "collision (at fault)" : "collision (struck)");
        break;
      }
      case LoopEvent::Kind::kStuck:
        publish_event(fleet::fleet_event_t::ROBOT_STUCK, event.robot_id, 0, -1, "no progress toward the goal");
        break;
      case LoopEvent::Kind::kReached:
        publish_event(fleet::fleet_event_t::GOAL_REACHED, event.robot_id, 0, -1, "goal reached");
        break;
    }
  }
  publish_world();
}

bool RunCoordinator::none_driven() const {
  for (int id = 0; id < loop_.robot_count(); ++id) {
    if (!loop_.metrics(id).reached() && !agents_[static_cast<size_t>(id)].lost) return false;
  }
  return true;
}

int RunCoordinator::finish(const std::string& outcome) {
  outcome_ = outcome;
  for (int i = 0; i < 3; ++i) publish_control(fleet::run_control_t::STOP, -1, 0, outcome);
  publish_event(fleet::fleet_event_t::RUN_END, -1, 0, -1, outcome);
  maybe_print_status(true);
  char line[160];
  std::snprintf(line, sizeof(line), "fleet-sim: run %s ended: %s after %lld ticks, %.2f s simulated",
                options_.run_id.c_str(), outcome.c_str(), static_cast<long long>(ticks_done()),
                loop_.world().sim_time_s());
  ended_line_ = line;
  final_wall_s_ = wall_time_s();
  return outcome == "aborted" ? kExitAborted : kExitCompleted;
}

int64_t RunCoordinator::ticks_done() const {
  return static_cast<int64_t>(std::llround(loop_.world().sim_time_s() / loop_.world().dt_s()));
}

double RunCoordinator::wall_time_s() const {
  return wall_start_us_ == 0 ? 0.0 : static_cast<double>(clock_.now_us() - wall_start_us_) * 1e-6;
}

void RunCoordinator::maybe_print_status(bool force) {
  const int64_t now = clock_.now_us();
  if (!force && now < next_status_us_) return;
  next_status_us_ = now + static_cast<int64_t>(options_.status_interval_s * 1e6);
  const double wall = wall_time_s();
  char line[160];
  std::snprintf(line, sizeof(line), "status tick=%lld sim_time_s=%.2f rtf=%.1f reached=%d/%d",
                static_cast<long long>(ticks_done()), loop_.world().sim_time_s(),
                wall > 0.0 ? loop_.world().sim_time_s() / wall : 0.0, loop_.reached_count(), loop_.robot_count());
  console_.say(line);
}

void RunCoordinator::publish_sensors(int id) {
  const RobotPose pose = loop_.world().robot_pose(id);
  loop_.sense(id, tick_);  // once per tick: a re-send repeats the same reading
  const double c = std::cos(pose.yaw_rad);
  const double s = std::sin(pose.yaw_rad);
  fleet::robot_sensors_t& msg = sensors_msg_;  // reused: its ray array keeps its capacity
  msg.utime = sim_utime(loop_.world().sim_time_s());
  msg.run_id = options_.run_id;
  msg.tick = tick_;
  msg.sim_time_s = loop_.world().sim_time_s();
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
  fill_rays(loop_.rays(id), msg.rays);
  msg.num_rays = static_cast<int32_t>(msg.rays.size());
  fill_neighbours(loop_.neighbours(id), msg.neighbours);
  msg.num_neighbours = static_cast<int32_t>(msg.neighbours.size());
  bus_.publish_sensors(msg);
}

void RunCoordinator::fill_rays(const std::vector<RayHit>& hits, std::vector<fleet::ray_reading_t>& out) const {
  const auto& layout = scenario_.sensors.rays;
  out.resize(hits.size());
  for (size_t i = 0; i < hits.size(); ++i) {
    out[i].angle_rad = static_cast<float>(layout[i].angle_rad);
    out[i].max_range_m = static_cast<float>(layout[i].max_range_m);
    out[i].range_m = static_cast<float>(hits[i].range_m);
    out[i].hit_kind = protocol::to_wire(hits[i].hit ? protocol_hit_kind(hits[i].what.kind) : protocol::HitKind::kNone);
  }
}

void RunCoordinator::publish_world() {
  loop_.world().snapshot_moving(bodies_);  // the statics are in FLEET_SCENE
  fleet::world_state_t& msg = world_msg_;
  msg.utime = sim_utime(loop_.world().sim_time_s());
  msg.run_id = options_.run_id;
  msg.tick = tick_;
  msg.sim_time_s = loop_.world().sim_time_s();
  msg.scenario = scenario_.name;
  msg.arena_x_m = static_cast<float>(scenario_.arena.size_x_m);
  msg.arena_y_m = static_cast<float>(scenario_.arena.size_y_m);
  msg.bodies.clear();
  for (const BodySnapshot& b : bodies_) msg.bodies.push_back(to_wire_body(b, loop_.world()));
  msg.num_bodies = static_cast<int32_t>(msg.bodies.size());
  msg.robots.resize(agents_.size());
  for (size_t i = 0; i < agents_.size(); ++i) {
    const AgentSlot& agent = agents_[i];
    fleet::robot_state_t& out = msg.robots[i];
    const RobotPose pose = loop_.world().robot_pose(static_cast<int>(i));
    out.robot_id = static_cast<int32_t>(i);
    out.status = protocol::to_wire(protocol_status(loop_.metrics(static_cast<int>(i)).status()));
    out.behavior = loop_.metrics(static_cast<int>(i)).reached() ? fleet::robot_command_t::BEHAVIOR_STOP : agent.behavior;
    out.goal_x_m = static_cast<float>(scenario_.robots[i].goal_m.x());
    out.goal_y_m = static_cast<float>(scenario_.robots[i].goal_m.y());
    out.speed_mps = static_cast<float>(std::cos(pose.yaw_rad) * pose.velocity_mps.x() +
                                       std::sin(pose.yaw_rad) * pose.velocity_mps.y());
    out.active_rays_mask = agent.active_rays_mask;
    fill_rays(loop_.rays(static_cast<int>(i)), out.rays);
    out.num_rays = static_cast<int32_t>(out.rays.size());
  }
  msg.num_robots = static_cast<int32_t>(msg.robots.size());
  bus_.publish_world(msg);
}

void RunCoordinator::publish_scene() {
  fleet::scene_t& msg = scene_msg_;
  if (msg.scenario.empty()) {  // the first time: everything but the clock
    msg.run_id = options_.run_id;
    msg.scenario = scenario_.name;
    msg.seed = static_cast<int64_t>(scenario_.seed);
    msg.arena_x_m = static_cast<float>(scenario_.arena.size_x_m);
    msg.arena_y_m = static_cast<float>(scenario_.arena.size_y_m);
    for (const BodySnapshot& b : loop_.world().statics()) msg.statics.push_back(to_wire_body(b, loop_.world()));
    msg.num_statics = static_cast<int32_t>(msg.statics.size());
    msg.scenario_file = options_.scenario_file;
    msg.scenario_text = options_.scenario_text;
    msg.world_args = options_.world_args;
    msg.num_world_args = static_cast<int32_t>(msg.world_args.size());
    msg.mode = options_.lockstep ? "lockstep" : "realtime";
  }
  msg.utime = sim_utime(loop_.world().sim_time_s());
  msg.tick = tick_;
  bus_.publish_scene(msg);
}

void RunCoordinator::publish_event(int8_t kind, int robot_id, int8_t other_kind, int other_id, const std::string& text) {
  fleet::fleet_event_t msg;
  msg.utime = sim_utime(loop_.world().sim_time_s());
  msg.run_id = options_.run_id;
  msg.tick = tick_;
  msg.sim_time_s = loop_.world().sim_time_s();
  msg.kind = kind;
  msg.robot_id = robot_id;
  msg.other_kind = other_kind;
  msg.other_id = other_id;
  msg.text = text;
  bus_.publish_event(msg);
}

void RunCoordinator::publish_control(int8_t kind, int robot_id, int32_t pid, const std::string& reason) {
  fleet::run_control_t msg;
  msg.utime = sim_utime(loop_.world().sim_time_s());
  msg.run_id = options_.run_id;
  msg.tick = tick_;
  msg.kind = kind;
  msg.num_robots = loop_.robot_count();
  msg.lanes = layout_.lanes;
  msg.robot_id = robot_id;
  msg.pid = pid;
  msg.reason = reason;
  msg.num_params = 0;
  if (kind == fleet::run_control_t::WELCOME && robot_id >= 0 && robot_id < loop_.robot_count()) {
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
  bus_.publish_control(msg);
}


}  // namespace fleet::sim
