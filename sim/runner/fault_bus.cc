#include "sim/runner/fault_bus.h"

#include <algorithm>
#include <utility>

#include "sim/scenario/seeded_random.h"

namespace fleet::sim {
namespace {

constexpr uint64_t kFaultSalt = 0xFA17'0000'0000ULL;  // fault streams: derive_seed(seed, kFaultSalt + spec)

int8_t wire_kind(FaultKind kind) {
  switch (kind) {
    case FaultKind::kDrop: return fleet::fleet_event_t::FAULT_DROP;
    case FaultKind::kDelay: return fleet::fleet_event_t::FAULT_DELAY;
    case FaultKind::kDuplicate: return fleet::fleet_event_t::FAULT_DUPLICATE;
    case FaultKind::kReorder: return fleet::fleet_event_t::FAULT_REORDER;
    case FaultKind::kFreeze: return fleet::fleet_event_t::FAULT_FREEZE;
    case FaultKind::kKill: return fleet::fleet_event_t::FAULT_KILL;
  }
  return 0;
}

// The channel names of docs/architecture.md (protocol/lcm_connection.h has them, with LCM).
std::string sensors_channel(int id) { return "FLEET_SENSORS_" + std::to_string(id); }
std::string command_channel(int id) { return "FLEET_COMMAND_" + std::to_string(id); }

}  // namespace

// The coordinator's inbox as the inner bus sees it: commands pass the faults.
class FaultBus::Filter : public RunInbox {
 public:
  Filter(FaultBus& bus, RunInbox& inbox) : bus_(bus), inbox_(inbox) {}
  void on_hello(const fleet::hello_t& hello) override {
    bus_.on_hello_seen(hello);
    inbox_.on_hello(hello);
  }
  void on_command(const fleet::robot_command_t& command, int channel_id) override {
    bus_.on_command_in(command, channel_id, inbox_);
  }
  void on_undecodable() override { inbox_.on_undecodable(); }
  void on_silent(int robot_id) override { inbox_.on_silent(robot_id); }
  void on_bad_signature() override { inbox_.on_bad_signature(); }

 private:
  FaultBus& bus_;
  RunInbox& inbox_;
};

FaultBus::FaultBus(RunBus& inner, std::vector<FaultSpec> faults, FaultBusOptions options, AgentControl& agents,
                   RunClock& clock)
    : inner_(inner), faults_(std::move(faults)), options_(std::move(options)), agents_(agents), clock_(clock) {
  const auto robots = static_cast<size_t>(options_.robot_count);
  for (int d = 0; d < 2; ++d) {
    matches_[d].assign(robots, std::vector<bool>(faults_.size(), false));
    last_tick_[d].assign(robots, -1);
  }
  for (size_t r = 0; r < robots; ++r) {
    for (size_t f = 0; f < faults_.size(); ++f) {
      if (!faults_[f].is_message_fault()) continue;
      const int id = static_cast<int>(r);
      matches_[0][r][f] = glob_matches(faults_[f].channel_glob, sensors_channel(id));
      matches_[1][r][f] = glob_matches(faults_[f].channel_glob, command_channel(id));
    }
  }
  known_.resize(robots);
  hellos_.resize(robots);
}

int FaultBus::decide(Direction direction, int robot_id, int64_t tick) const {
  const auto d = static_cast<size_t>(direction);
  for (size_t f = 0; f < faults_.size(); ++f) {
    if (!matches_[d][static_cast<size_t>(robot_id)][f]) continue;
    // A stream per (spec, robot, direction, tick): no decision shifts another.
    uint64_t seed = derive_seed(options_.seed, kFaultSalt + f);
    seed = derive_seed(seed, static_cast<uint64_t>(robot_id) * 2 + d);
    seed = derive_seed(seed, static_cast<uint64_t>(tick));
    SeededRandom random(seed);
    if (random.uniform(0.0, 1.0) < faults_[f].probability) return static_cast<int>(f);
  }
  return -1;
}

// ---- sensors, on their way out -------------------------------------------------------------
void FaultBus::publish_sensors(const fleet::robot_sensors_t& msg) {
  tick_ = msg.tick;
  utime_ = msg.utime;
  sim_time_s_ = msg.sim_time_s;
  const int id = msg.robot_id;
  if (id < 0 || id >= options_.robot_count) {
    inner_.publish_sensors(msg);
    return;
  }
  int64_t& last = last_tick_[0][static_cast<size_t>(id)];
  const int f = msg.tick > last ? decide(Direction::kSensors, id, msg.tick) : -1;
  last = std::max(last, msg.tick);
  if (f < 0) {
    inner_.publish_sensors(msg);
    release_reordered_sensors();
    return;
  }
  const FaultSpec& spec = faults_[static_cast<size_t>(f)];
  const std::string where = sensors_channel(id) + " tick " + std::to_string(msg.tick) + " (" + spec.text + ")";
  switch (spec.kind) {
    case FaultKind::kDrop:
      break;
    case FaultKind::kDelay:
      held_sensors_.push_back({msg, msg.tick + spec.delay_ticks, false});
      break;
    case FaultKind::kDuplicate:
      inner_.publish_sensors(msg);
      inner_.publish_sensors(msg);
      release_reordered_sensors();
      break;
    case FaultKind::kReorder:
      held_sensors_.push_back({msg, msg.tick + 1, true});
      break;
    default:
      break;
  }
  fault_event(spec.kind, id, std::string(fault_kind_name(spec.kind)) + " " + where);
}

void FaultBus::release_reordered_sensors() {
  for (auto it = held_sensors_.begin(); it != held_sensors_.end();) {
    if (!it->reorder) {
      ++it;
      continue;
    }
    const fleet::robot_sensors_t msg = it->msg;
    it = held_sensors_.erase(it);
    inner_.publish_sensors(msg);
  }
}

// ---- commands, on their way in -------------------------------------------------------------
void FaultBus::wait(int timeout_ms, RunInbox& inbox) {
  bool delivered = false;
  for (; held_bad_signatures_ > 0; --held_bad_signatures_) inbox.on_bad_signature();
  while (!buffered_.empty()) {  // what came while a restart held the boundary
    const Buffered b = buffered_.front();
    buffered_.pop_front();
    if (b.is_hello) {
      inbox.on_hello(b.hello);
    } else {
      on_command_in(b.command, b.channel_id, inbox);
    }
    delivered = true;
  }
  for (auto it = held_commands_.begin(); it != held_commands_.end();) {
    if (it->due_tick > tick_) {
      ++it;
      continue;
    }
    const HeldCommand held = *it;
    it = held_commands_.erase(it);
    inbox.on_command(held.msg, held.channel_id);
    delivered = true;
  }
  if (delivered) return;
  Filter filter(*this, inbox);
  inner_.wait(timeout_ms, filter);
}

void FaultBus::on_command_in(const fleet::robot_command_t& command, int channel_id, RunInbox& inbox) {
  if (channel_id < 0 || channel_id >= options_.robot_count || command.run_id != options_.run_id) {
    inbox.on_command(command, channel_id);  // not ours to fault: the coordinator rejects it
    return;
  }
  int64_t& last = last_tick_[1][static_cast<size_t>(channel_id)];
  const int f = command.tick > last ? decide(Direction::kCommands, channel_id, command.tick) : -1;
  last = std::max(last, command.tick);
  if (f < 0) {
    inbox.on_command(command, channel_id);
    release_reordered_commands(inbox);
    return;
  }
  const FaultSpec& spec = faults_[static_cast<size_t>(f)];
  switch (spec.kind) {
    case FaultKind::kDrop:
      break;
    case FaultKind::kDelay:
      held_commands_.push_back({command, channel_id, tick_ + spec.delay_ticks, false});
      break;
    case FaultKind::kDuplicate:
      inbox.on_command(command, channel_id);
      inbox.on_command(command, channel_id);
      release_reordered_commands(inbox);
      break;
    case FaultKind::kReorder:
      held_commands_.push_back({command, channel_id, tick_ + 1, true});
      break;
    default:
      break;
  }
  fault_event(spec.kind, channel_id,
              std::string(fault_kind_name(spec.kind)) + " " + command_channel(channel_id) + " tick " +
                  std::to_string(command.tick) + " (" + spec.text + ")");
}

void FaultBus::release_reordered_commands(RunInbox& inbox) {
  for (auto it = held_commands_.begin(); it != held_commands_.end();) {
    if (!it->reorder) {
      ++it;
      continue;
    }
    const HeldCommand held = *it;
    it = held_commands_.erase(it);
    inbox.on_command(held.msg, held.channel_id);
  }
}

// ---- tick boundaries: held messages and the agents' processes ------------------------------
void FaultBus::publish_world(const fleet::world_state_t& msg) {
  utime_ = msg.utime;
  sim_time_s_ = msg.sim_time_s;
  inner_.publish_world(msg);
  boundary(msg.tick + 1);
}

void FaultBus::publish_control(const fleet::run_control_t& msg) {
  if (msg.kind == fleet::run_control_t::WELCOME && msg.robot_id >= 0 && msg.robot_id < options_.robot_count) {
    Known& known = known_[static_cast<size_t>(msg.robot_id)];
    known.pid = msg.pid;
    known.host.clear();
    for (const Known& hello : hellos_[static_cast<size_t>(msg.robot_id)]) {
      if (hello.pid == msg.pid) known.host = hello.host;
    }
  }
  if (msg.kind == fleet::run_control_t::STOP) {
    for (int robot : std::vector<int>(frozen_)) {
      std::string why;
      const Known& known = known_[static_cast<size_t>(robot)];
      agents_.act(AgentAction::kContinue, robot, known.pid, known.host, tick_, &why);
    }
    frozen_.clear();
  }
  if (msg.kind == fleet::run_control_t::HEARTBEAT) {
    heartbeat_ = msg;
    have_heartbeat_ = true;
  }
  inner_.publish_control(msg);
  if (msg.kind == fleet::run_control_t::START) boundary(0);
}

void FaultBus::on_hello_seen(const fleet::hello_t& hello) {
  if (hello.run_id != options_.run_id || hello.robot_id < 0 || hello.robot_id >= options_.robot_count) return;
  std::vector<Known>& seen = hellos_[static_cast<size_t>(hello.robot_id)];
  for (const Known& k : seen) {
    if (k.pid == hello.pid && k.host == hello.host) return;
  }
  if (seen.size() >= 8) seen.erase(seen.begin());
  seen.push_back({hello.pid, hello.host});
}

void FaultBus::boundary(int64_t next_tick) {
  tick_ = next_tick;
  for (auto it = held_sensors_.begin(); it != held_sensors_.end();) {
    if (it->due_tick > next_tick) {
      ++it;
      continue;
    }
    const fleet::robot_sensors_t msg = it->msg;
    it = held_sensors_.erase(it);
    inner_.publish_sensors(msg);  // an old tick by now: the agent ignores it
  }
  for (const FaultSpec& spec : faults_) {
    if (spec.kind == FaultKind::kFreeze) {
      if (spec.from_tick == next_tick) act(spec, AgentAction::kStop, next_tick);
      if (spec.to_tick == next_tick) act(spec, AgentAction::kContinue, next_tick);
    } else if (spec.kind == FaultKind::kKill) {
      if (spec.from_tick == next_tick) act(spec, AgentAction::kKill, next_tick);
      if (spec.to_tick == next_tick) act(spec, AgentAction::kRestart, next_tick);
    }
  }
}

void FaultBus::act(const FaultSpec& spec, AgentAction action, int64_t tick) {
  static const char* kNames[] = {"freeze", "thaw", "kill", "restart"};
  const char* name = kNames[static_cast<int>(action)];
  const Known known = known_[static_cast<size_t>(spec.robot_id)];
  std::string why;
  const bool was_killed = std::find(killed_.begin(), killed_.end(), spec.robot_id) != killed_.end();
  std::string text = std::string(name) + " robot " + std::to_string(spec.robot_id) + "'s agent (pid " +
                     std::to_string(known.pid) + ") at tick " + std::to_string(tick) + " (" + spec.text + ")";
  bool done = false;
  if (action == AgentAction::kRestart && !was_killed) {
    why = "the kill was not done";
  } else {
    done = agents_.act(action, spec.robot_id, known.pid, known.host, tick, &why);
  }
  if (done && action == AgentAction::kKill) killed_.push_back(spec.robot_id);
  if (action == AgentAction::kRestart) killed_.erase(std::remove(killed_.begin(), killed_.end(), spec.robot_id), killed_.end());
  if (!done) text += ": not done: " + why;
  if (done && action == AgentAction::kStop) {
    ++counts_.freeze;
    frozen_.push_back(spec.robot_id);
  }
  if (action == AgentAction::kContinue) frozen_.erase(std::remove(frozen_.begin(), frozen_.end(), spec.robot_id), frozen_.end());
  if (done && action == AgentAction::kKill) ++counts_.kill;
  if (done && action == AgentAction::kRestart) ++counts_.restart;
  fleet::fleet_event_t event;
  event.utime = utime_;
  event.run_id = options_.run_id;
  event.tick = tick;
  event.sim_time_s = sim_time_s_;
  event.kind = fleet::fleet_event_t::FAULT;
  event.robot_id = spec.robot_id;
  event.other_kind = action == AgentAction::kRestart ? fleet::fleet_event_t::FAULT_RESTART : wire_kind(spec.kind);
  event.other_id = -1;
  event.text = text;
  inner_.publish_event(event);
  if (done && action == AgentAction::kRestart) await_rejoin(spec.robot_id, known.pid);
}

// Holds the boundary until the restarted agent's hello came (or restart_wait_s
// passed), so it rejoins at this exact tick; what else comes meanwhile is
// delivered at the next wait; the world's heartbeat goes on meanwhile.
void FaultBus::await_rejoin(int robot_id, int32_t old_pid) {
  class Buffer : public RunInbox {
   public:
    Buffer(FaultBus& bus, int robot, int32_t old) : bus_(bus), robot_(robot), old_(old) {}
    void on_hello(const fleet::hello_t& hello) override {
      bus_.on_hello_seen(hello);
      bus_.buffered_.push_back({true, hello, {}, -1});
      if (hello.run_id == bus_.options_.run_id && hello.robot_id == robot_ && hello.pid != old_) came = true;
    }
    void on_command(const fleet::robot_command_t& command, int channel_id) override {
      bus_.buffered_.push_back({false, {}, command, channel_id});
    }
    void on_undecodable() override {}
    void on_silent(int) override {}  // only a replay says so, and a replay injects no faults
    void on_bad_signature() override { ++bus_.held_bad_signatures_; }  // counted at the next wait
    bool came{false};

   private:
    FaultBus& bus_;
    int robot_;
    int32_t old_;
  };
  Buffer buffer(*this, robot_id, old_pid);
  const int64_t deadline_us = clock_.now_us() + static_cast<int64_t>(options_.restart_wait_s * 1e6);
  int64_t next_heartbeat_us = 0;
  while (!buffer.came && clock_.now_us() < deadline_us && !clock_.stop_requested()) {
    if (have_heartbeat_ && clock_.now_us() >= next_heartbeat_us) {  // the other agents must not fall silent
      inner_.publish_control(heartbeat_);
      next_heartbeat_us = clock_.now_us() + 500 * 1000;
    }
    inner_.wait(20, buffer);
  }
}

void FaultBus::fault_event(FaultKind kind, int robot_id, const std::string& text) {
  count(kind);
  fleet::fleet_event_t event;
  event.utime = utime_;
  event.run_id = options_.run_id;
  event.tick = tick_;
  event.sim_time_s = sim_time_s_;
  event.kind = fleet::fleet_event_t::FAULT;
  event.robot_id = robot_id;
  event.other_kind = wire_kind(kind);
  event.other_id = -1;
  event.text = text;
  inner_.publish_event(event);
}

void FaultBus::count(FaultKind kind) {
  switch (kind) {
    case FaultKind::kDrop: ++counts_.drop; break;
    case FaultKind::kDelay: ++counts_.delay; break;
    case FaultKind::kDuplicate: ++counts_.duplicate; break;
    case FaultKind::kReorder: ++counts_.reorder; break;
    case FaultKind::kFreeze: ++counts_.freeze; break;
    case FaultKind::kKill: ++counts_.kill; break;
  }
}

}  // namespace fleet::sim
