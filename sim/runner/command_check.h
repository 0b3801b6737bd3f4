// Deciding what to do with an incoming robot command: accept it (clamped to
// the robot's limits) or reject it with a reason that summary.json counts.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "sim/world/velocity_motor.h"
#include "sim/world/world.h"

namespace fleet::sim {

enum class Rejection : int {
  kNone = 0,
  kForeignRun,    // another run_id: a stale agent or another fleet on the URL
  kUnknownRobot,  // robot id outside this run, or channel and id disagree
  kStaleTick,     // answers a tick already applied
  kFutureTick,    // answers a tick not yet published
  kNonFinite,     // NaN or infinite force or damping, or velocity in velocity mode
  kUndecodable,   // not a robot_command_t (a foreign type on our channel)
  kUnknownMode,   // mode is neither MODE_FORCE nor MODE_VELOCITY
  kBadSignature,  // keyed run: a hello or command whose signature is missing or wrong
  kCount,
};

const char* rejection_name(Rejection reason);

// robot_command_t.mode (the wire's numbers).
enum class CommandMode : int { kForce = 0, kVelocity = 1 };

struct CommandLimits {
  double max_force_n{kRobotMaxForce_n};           // per component
  double max_damping{20.0};                       // [1/s]
  double max_speed_mps{kRobotMaxSpeed_mps};       // |v| of a velocity command
  double max_yaw_rate_radps{kRobotMaxYawRate_radps};  // |w| of a velocity command
};

struct CommandFields {
  std::string run_id;
  int64_t tick{};
  int robot_id{};
  double forward_force_n{};
  double turn_force_n{};
  double linear_damping{};
  int mode{static_cast<int>(CommandMode::kForce)};  // robot_command_t.mode
  double v_mps{};
  double w_radps{};
};

struct CommandVerdict {
  Rejection rejection{Rejection::kNone};
  bool clamped{};        // accepted, but a value was outside the limits
  RobotInput input;      // valid when accepted
};

// `channel_robot_id`: the id in the channel name (FLEET_COMMAND_<id>).
// `expected_tick`: the tick whose commands are awaited (lockstep) or the latest published (realtime).
// `lockstep`: ticks other than expected are rejected; otherwise older ticks than
// `last_applied_tick` are stale and newer than expected are future.
CommandVerdict check_command(const CommandFields& command, const std::string& run_id, int robot_count,
                             int channel_robot_id, int64_t expected_tick, int64_t last_applied_tick,
                             bool lockstep, const CommandLimits& limits);

// Counts of rejected messages by reason, plus clamped (accepted) ones.
struct RejectionCounts {
  std::array<int64_t, static_cast<size_t>(Rejection::kCount)> by_reason{};
  int64_t clamped{};
  void add(Rejection reason) { ++by_reason[static_cast<size_t>(reason)]; }
};

}  // namespace fleet::sim
