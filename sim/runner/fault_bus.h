// Fault injection as a bus decorator (docs/reliability.md "Fault injection"):
// wraps the run's real bus and, by the run's fault specs (fault_spec.h), drops,
// delays, duplicates or reorders sensor messages on their way out and commands
// on their way in, and freezes, kills and restarts agents at tick boundaries.
// Each decision is drawn from a seeded stream of its own (derive_seed of the
// scenario seed, the spec, the robot, the direction and the tick) and strikes
// only the first message of a (channel, tick): lockstep's re-sends and an
// agent's repeated answer go through. So the same seed gives the same faults
// whatever the machine's load, and lockstep recovers every message fault.
// A tick boundary is the START of the run (into tick 0) and each FLEET_WORLD
// frame of tick T (into tick T + 1). Every applied fault is a FAULT event on
// FLEET_EVENTS and counted (counts()). No I/O: signals go through AgentControl.
// An agent still frozen when the run ends is thawed with the STOP, so it can leave.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "sim/runner/run_bus.h"
#include "sim/runner/run_summary.h"
#include "sim/scenario/fault_spec.h"

namespace fleet::sim {

enum class AgentAction { kStop, kContinue, kKill, kRestart };

// What the fault bus does to agent processes. fleet-sim signals local agents
// and asks the launcher for restarts (fault_signals.h); tests record.
class AgentControl {
 public:
  virtual ~AgentControl() = default;
  // `pid` and `host` from the agent's hello (pid 0: none known). Returns false
  // with `why` set when it could not (another host, no such process).
  virtual bool act(AgentAction action, int robot_id, int32_t pid, const std::string& host, int64_t tick,
                   std::string* why) = 0;
};

struct FaultBusOptions {
  uint64_t seed{1};            // the scenario's
  std::string run_id;
  int robot_count{0};
  double restart_wait_s{3.0};  // at a restart, hold the tick boundary this long for the new hello
};

class FaultBus : public RunBus {
 public:
  FaultBus(RunBus& inner, std::vector<FaultSpec> faults, FaultBusOptions options, AgentControl& agents,
           RunClock& clock);

  void publish_sensors(const fleet::robot_sensors_t& msg) override;
  void publish_world(const fleet::world_state_t& msg) override;
  void publish_scene(const fleet::scene_t& msg) override { inner_.publish_scene(msg); }
  void publish_event(const fleet::fleet_event_t& msg) override { inner_.publish_event(msg); }
  void publish_control(const fleet::run_control_t& msg) override;
  void wait(int timeout_ms, RunInbox& inbox) override;

  const FaultCounts& counts() const { return counts_; }

 private:
  class Filter;
  enum class Direction { kSensors = 0, kCommands = 1 };
  struct HeldSensors {
    fleet::robot_sensors_t msg;
    int64_t due_tick;  // delivered at the boundary into this tick; reorder: after the next message too
    bool reorder;
  };
  struct HeldCommand {
    fleet::robot_command_t msg;
    int channel_id;
    int64_t due_tick;
    bool reorder;
  };
  struct Buffered {  // received while a restart held the boundary
    bool is_hello;
    fleet::hello_t hello;
    fleet::robot_command_t command;
    int channel_id;
  };
  struct Known {  // what the hellos and welcomes told about an agent
    int32_t pid{};
    std::string host;
  };

  // The fault (index into faults_) for the first message of (robot, tick) in
  // `direction`, -1 for none.
  int decide(Direction direction, int robot_id, int64_t tick) const;
  void boundary(int64_t next_tick);
  void act(const FaultSpec& spec, AgentAction action, int64_t tick);
  void await_rejoin(int robot_id, int32_t old_pid);
  void on_hello_seen(const fleet::hello_t& hello);
  void on_command_in(const fleet::robot_command_t& command, int channel_id, RunInbox& inbox);
  void release_reordered_commands(RunInbox& inbox);
  void release_reordered_sensors();
  void fault_event(FaultKind kind, int robot_id, const std::string& text);
  void count(FaultKind kind);

  RunBus& inner_;
  std::vector<FaultSpec> faults_;
  FaultBusOptions options_;
  AgentControl& agents_;
  RunClock& clock_;
  std::vector<std::vector<bool>> matches_[2];  // [direction][robot][fault]: the glob matches the channel
  std::vector<int64_t> last_tick_[2];          // [direction][robot]: the newest tick seen
  std::vector<Known> known_;                   // by robot id
  std::vector<HeldSensors> held_sensors_;
  std::vector<HeldCommand> held_commands_;
  std::deque<Buffered> buffered_;
  int64_t held_bad_signatures_{0};  // forged messages that came while a restart held the boundary
  std::vector<std::vector<Known>> hellos_;    // by robot id: the agents that said hello
  std::vector<int> frozen_;                    // robots whose agent is stopped: thawed at STOP at the latest
  std::vector<int> killed_;                    // robots whose agent was killed: only they are restarted
  fleet::run_control_t heartbeat_;             // the world's last HEARTBEAT, repeated while a restart waits
  bool have_heartbeat_{false};
  int64_t tick_{0};        // the tick the world is in
  int64_t utime_{0};       // its simulated time [us]
  double sim_time_s_{0.0};
  FaultCounts counts_;
};

}  // namespace fleet::sim
