#include "sim/runner/command_check.h"

#include <algorithm>
#include <cmath>

namespace fleet::sim {

const char* rejection_name(Rejection reason) {
  switch (reason) {
    case Rejection::kNone: return "none";
    case Rejection::kForeignRun: return "foreign_run";
    case Rejection::kUnknownRobot: return "unknown_robot";
    case Rejection::kStaleTick: return "stale_tick";
    case Rejection::kFutureTick: return "future_tick";
    case Rejection::kNonFinite: return "non_finite";
    case Rejection::kUndecodable: return "undecodable";
    case Rejection::kUnknownMode: return "unknown_mode";
    case Rejection::kBadSignature: return "bad_signature";
    case Rejection::kCount: break;
  }
  return "unknown";
}

CommandVerdict check_command(const CommandFields& command, const std::string& run_id, int robot_count,
                             int channel_robot_id, int64_t expected_tick, int64_t last_applied_tick,
                             bool lockstep, const CommandLimits& limits) {
  CommandVerdict verdict;
  if (command.run_id != run_id) {
    verdict.rejection = Rejection::kForeignRun;
  } else if (command.robot_id < 0 || command.robot_id >= robot_count || command.robot_id != channel_robot_id) {
    verdict.rejection = Rejection::kUnknownRobot;
  } else if (command.tick > expected_tick) {
    verdict.rejection = Rejection::kFutureTick;
  } else if (lockstep ? command.tick < expected_tick : command.tick <= last_applied_tick) {
    verdict.rejection = Rejection::kStaleTick;
  } else if (command.mode != static_cast<int>(CommandMode::kForce) &&
             command.mode != static_cast<int>(CommandMode::kVelocity)) {
    verdict.rejection = Rejection::kUnknownMode;
  } else if (command.mode == static_cast<int>(CommandMode::kVelocity)
                 ? !std::isfinite(command.v_mps) || !std::isfinite(command.w_radps)
                 : !std::isfinite(command.forward_force_n) || !std::isfinite(command.turn_force_n) ||
                       !std::isfinite(command.linear_damping)) {
    verdict.rejection = Rejection::kNonFinite;
  }
  if (verdict.rejection != Rejection::kNone) return verdict;

  if (command.mode == static_cast<int>(CommandMode::kVelocity)) {
    verdict.input.velocity = true;
    verdict.input.v_mps = std::clamp(command.v_mps, -limits.max_speed_mps, limits.max_speed_mps);
    verdict.input.w_radps = std::clamp(command.w_radps, -limits.max_yaw_rate_radps, limits.max_yaw_rate_radps);
    verdict.clamped = verdict.input.v_mps != command.v_mps || verdict.input.w_radps != command.w_radps;
    return verdict;
  }

  const double f = limits.max_force_n;
  verdict.input.forward_force_n = std::clamp(command.forward_force_n, -f, f);
  verdict.input.turn_force_n = std::clamp(command.turn_force_n, -f, f);
  verdict.input.linear_damping = std::clamp(command.linear_damping, 0.0, limits.max_damping);
  verdict.clamped = verdict.input.forward_force_n != command.forward_force_n ||
                    verdict.input.turn_force_n != command.turn_force_n ||
                    verdict.input.linear_damping != command.linear_damping;
  return verdict;
}

}  // namespace fleet::sim
