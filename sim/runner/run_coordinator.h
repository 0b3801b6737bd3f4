// The run's protocol as a class with its bus, clock and console injected: the
// hello / welcome handshake, lockstep deadlines and re-sends, realtime periods,
// lost agents and rejoins, and what each tick publishes. It holds the closed
// loop (closed_loop.h) and knows no LCM and no wall clock, so its unit tests
// drive every case of docs/reliability.md with a fake bus and a fake clock.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "protocol/lanes.h"
#include "sim/runner/closed_loop.h"
#include "sim/runner/command_check.h"
#include "sim/runner/run_bus.h"
#include "sim/runner/run_summary.h"
#include "sim/scenario/scenario.h"

namespace fleet::sim {

struct ProcessOptions {
  std::string lcm_url;
  int lanes{0};                // robot lanes on ports after lcm_url's (protocol/lanes.h)
  std::string run_id;          // empty: fleet-sim draws a random one
  std::vector<uint8_t> auth_secret;  // --auth-key: sign and verify every message (empty: none)
  std::string controller{"fleet"};
  bool lockstep{true};
  std::string summary_path;    // empty: no summary file
  double hello_timeout_s{30.0};  // waiting for every agent's first hello
  double retry_ms{20.0};         // lockstep: re-send a tick's sensors to a late agent
  double deadline_ms{250.0};     // lockstep: then the robot brakes for this tick
  double lost_timeout_s{2.0};    // an agent silent this long is lost
  double rejoin_timeout_s{10.0}; // every agent lost: wait this long for one to come back
  double command_timeout_s{0.25};  // realtime: an older command brakes the robot
  double status_interval_s{0.5};   // status lines on stdout
  int threads{1};                  // the World's workers for rays, clearances, contacts, forces (same results for any count)
  // Recorded in FLEET_SCENE so a log can be re-simulated: the scenario file's
  // name and text, and the fleet-sim flags that changed the scenario.
  std::string scenario_file;
  std::string scenario_text;
  std::vector<std::string> world_args;
};

// Lockstep: a silent agent is lost at this many missed deadlines in a row,
// ceil(lost_timeout_s / deadline_ms) (8 by default: a robot whose agent dies
// before tick A is lost at tick A + 7).
int lost_after_missed_deadlines(const ProcessOptions& options);

// FLEET_SCENE is published before the first tick and again every this many ticks.
inline constexpr int64_t kSceneEveryTicks = 300;

// Exit codes of fleet-sim.
inline constexpr int kExitCompleted = 0;  // all_reached or timeout
inline constexpr int kExitAborted = 1;
inline constexpr int kExitBadInput = 2;

class RunCoordinator : private RunInbox {
 public:
  // `options.run_id` must be set.
  RunCoordinator(const Scenario& scenario, const ProcessOptions& options, RunBus& bus, RunClock& clock,
                 RunConsole& console);

  // The whole run, from waiting for agents to STOP; returns the exit code.
  int run();

  // After run(): what summary.json says (peak RSS is the caller's to fill).
  RunFacts facts() const;
  const std::vector<RobotMetrics>& metrics() const { return loop_.all_metrics(); }
  const ClosedLoop& loop() const { return loop_; }
  const std::string& run_id() const { return options_.run_id; }
  int64_t tick() const { return tick_; }
  // The closing line ("fleet-sim: run ... ended: ..."), for the caller to print after the summary.
  const std::string& ended_line() const { return ended_line_; }

 private:
  // The agent side of one robot, as the world sees it.
  struct AgentSlot {
    bool joined{};        // welcomed at least once
    bool lost{};
    int32_t pid{};
    std::string host;
    std::string controller;
    int64_t last_heard_us{};
    bool answered{};      // lockstep: the command of the current tick came
    bool silent{};        // lockstep: the bus said none will come this tick
    RobotInput input{brake_input()};
    int8_t behavior{fleet::robot_command_t::BEHAVIOR_STOP};
    int32_t active_rays_mask{};
    int64_t last_command_us{};  // realtime: when the latest command came
    int64_t last_applied_tick{-1};
    int missed_in_row{};  // lockstep: deadlines missed since the last command
  };

  void on_hello(const fleet::hello_t& hello) override;
  void on_command(const fleet::robot_command_t& command, int channel_robot_id) override;
  void on_undecodable() override { rejected_.add(Rejection::kUndecodable); }
  void on_silent(int robot_id) override;
  void on_bad_signature() override { rejected_.add(Rejection::kBadSignature); }

  bool wait_for_agents();
  bool wait_for_rejoin();
  void maybe_heartbeat(int64_t now_us);
  bool needs_command(int id) const;
  void lockstep_exchange();
  void miss_deadline(int id, int64_t now_us);
  void declare_lost(int id);
  void realtime_exchange();
  void advance();
  bool none_driven() const;
  int finish(const std::string& outcome);
  int64_t ticks_done() const;
  double wall_time_s() const;
  void maybe_print_status(bool force);

  void publish_sensors(int id);
  void fill_rays(const std::vector<RayHit>& hits, std::vector<fleet::ray_reading_t>& out) const;
  void publish_world();
  void publish_scene();
  void publish_event(int8_t kind, int robot_id, int8_t other_kind, int other_id, const std::string& text);
  void publish_control(int8_t kind, int robot_id, int32_t pid, const std::string& reason);

  const Scenario& scenario_;
  ProcessOptions options_;
  RunBus& bus_;
  RunClock& clock_;
  RunConsole& console_;
  ClosedLoop loop_;
  protocol::LaneLayout layout_;
  std::vector<AgentSlot> agents_;
  std::vector<BodySnapshot> bodies_;
  fleet::world_state_t world_msg_;      // reused: its arrays keep their capacity
  fleet::scene_t scene_msg_;            // built once: statics do not move
  fleet::robot_sensors_t sensors_msg_;
  CommandLimits limits_;
  RejectionCounts rejected_;
  int64_t tick_{0};
  int64_t wall_start_us_{0};
  int64_t next_status_us_{0};
  int64_t next_heartbeat_us_{0};
  int64_t next_period_us_{0};
  int64_t overruns_{0};
  int64_t resent_sensors_{0};
  std::vector<float> exchange_ms_;  // lockstep: sensors out -> last command in, per tick
  double smoothed_exchange_us_{0.0};  // lockstep: exchange time of ticks without re-sends, gain 1/8
  int64_t retry_base_us_{0};          // lockstep: the re-send gap a tick starts with (0: --retry-ms)
  std::vector<int> waiting_;        // lockstep: robots whose command of this tick is missing
  std::string outcome_;
  std::string abort_reason_;
  std::string ended_line_;
  double final_wall_s_{0.0};
};

}  // namespace fleet::sim
