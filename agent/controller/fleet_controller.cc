#include "agent/controller/fleet_controller.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>

#include "agent/controller/way_arcs.h"
#include "agent/controller/control_math.h"
#include "agent/controller/orca_controller.h"
#include "agent/controller/speed_profile.h"
#include "agent/controller/goal_geometry.h"
#include "agent/controller/grid_path.h"
#include "agent/controller/ray_activation.h"
#include "agent/controller/rule_table.h"
#include "agent/controller/thresholds.h"
#include "agent/controller/thesis_controller.h"
#include "agent/controller/very_close.h"

namespace fleet::agent {
namespace {

constexpr double kDegToRad = kPi / 180.0;
// diagonal_pass: the yaw rate of the turn away (with room to turn), and how long
// that side's rays may see no robot before the count starts again.
constexpr double kDiagonalPassTurnRadps = 0.5;
constexpr double kDiagonalForget_s = 1.0;
// parked_guess: robots are filed on the map at a stall among them after this many in a row.
constexpr int kParkedAfterStalls = 3;
// knot_break: a robot that goes on past others keeps its hull this long clear
// of where the rays last saw them (they stand or move slowly in a knot).
constexpr double kKnotRobotMemory_s = 1.0;

// Range of a ray, or its full reach when it saw nothing.
double seen_m(const RayReading& ray) {
  return ray.hit == HitKind::kNone ? ray.max_range_m : ray.range_m;
}

// Robots (or moving obstacles) on the side rays, and nothing else in range.
bool beside_only(uint32_t mask, uint32_t dynamic) {
  return mask != 0 && (mask & ~kLevel3Mask) == 0 && (mask & ~dynamic) == 0;
}

// The short and long diagonal and the side ray of one side (-1 right, +1 left).
uint32_t side_rays(int side) {
  return side < 0 ? bit(kFrontRightShort) | bit(kFrontRightLong) | bit(kRight)
                  : bit(kFrontLeftShort) | bit(kFrontLeftLong) | bit(kLeft);
}

// The same parameters with robots and moving hits at the static thresholds.
ControllerParams single_dynamic(ControllerParams params) {
  params.dynamic_factor = 1.0;
  return params;
}

}  // namespace

double knot_draw(double seed, int64_t n) {
  // splitmix64 of the pair: cheap, and no state to carry between draws.
  uint64_t z = static_cast<uint64_t>(seed) * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(n) + 1;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
}

FleetController::FleetController(const ControllerParams& params)
    : params_(params),
      thresholds_(compute_thresholds(params)),
      single_thresholds_(compute_thresholds(single_dynamic(params))),
      tracker_(params.control_dt_s, 0.3, 6.0),
      memory_(std::max<int64_t>(
          1, static_cast<int64_t>(std::lround(params.guard_memory_s / params.control_dt_s)))),
      robot_memory_(std::max<int64_t>(1, static_cast<int64_t>(std::lround(kKnotRobotMemory_s / params.control_dt_s))),
                    HitKind::kRobot) {}

MovingAction FleetController::assess_moving(const Observation& o) const {
  const ControllerParams& p = params_;
  const auto& motion = tracker_.motion();
  bool wait = false;
  bool back_off = false;
  bool side_threat = false;
  for (int i = 0; i < kSensorCount; ++i) {
    const RayReading& ray = o.rays[static_cast<size_t>(i)];
    if (ray.hit != HitKind::kMoving) continue;
    const RayMotion& m = motion[static_cast<size_t>(i)];
    const double clearance_m = ray.range_m - hull_offset_m(p.robot_half_extent_m, ray.angle_rad);
    const bool in_range = ray.range_m < ray_threshold_m(thresholds_, i, ray.hit);
    const bool approaching = m.valid && m.approach_mps > p.approach_eps_mps;
    const double reach_s = approaching ? clearance_m / m.approach_mps : 1e9;
    if (i == kLeft || i == kRight) {
      side_threat = side_threat || (approaching && reach_s < p.side_threat_time_s);
      continue;
    }
    if (approaching && clearance_m < p.moving_danger_m) {
      back_off = true;
    } else if (in_range && (i == kFront || reach_s < p.yield_time_s ||
                            (!m.valid && clearance_m < p.dynamic_factor * thresholds_.short_m))) {
      // In the path, reaching it soon, or near and not yet measured: don't drive into it.
      wait = true;
    }
  }
  if (back_off) return MovingAction::kBackOff;
  if (side_threat) return wait ? MovingAction::kBackOff : MovingAction::kClearLane;
  return wait ? MovingAction::kWait : MovingAction::kNone;
}

std::optional<Command> FleetController::respond_to_moving(const Observation& o, uint32_t mask) {
  const ControllerParams& p = params_;
  MovingAction action = assess_moving(o);
  // The side rays lose an obstacle the robot is driving past: keep clearing
  // its lane for a while, heading held so the rear does not swing into it.
  if (action == MovingAction::kClearLane) {
    clear_ticks_left_ = static_cast<int64_t>(std::ceil(p.side_hold_s / p.control_dt_s));
  } else if (clear_ticks_left_ > 0) {
    --clear_ticks_left_;
    if (action == MovingAction::kNone) action = MovingAction::kClearLane;
  }
  // Rays flicker on and off a passing obstacle: a wait lasts wait_hold_s.
  if (action == MovingAction::kWait) {
    wait_hold_left_ = static_cast<int64_t>(std::ceil(p.wait_hold_s / p.control_dt_s));
  } else if (wait_hold_left_ > 0) {
    --wait_hold_left_;
    if (action == MovingAction::kNone) action = MovingAction::kWait;
  }
  wait_ticks_ = action == MovingAction::kWait ? wait_ticks_ + 1 : 0;
  // Something that stays in the way is an obstacle, not traffic to wait for.
  if (action == MovingAction::kWait &&
      static_cast<double>(wait_ticks_) * p.control_dt_s > p.moving_wait_max_s) {
    action = MovingAction::kNone;
  }
  // Something close on a side a moment ago may be behind the robot now,
  // where no ray looks: don't back into it.
  bool side_close = false;
  for (int i : {kLeft, kRight}) {
    const RayReading& ray = o.rays[static_cast<size_t>(i)];
    side_close = side_close || (ray.hit == HitKind::kMoving &&
                                ray.range_m - p.robot_half_extent_m < p.moving_danger_m + 1.0);
  }
  if (side_close) {
    behind_ticks_left_ = static_cast<int64_t>(std::ceil(p.side_hold_s / p.control_dt_s));
  } else if (behind_ticks_left_ > 0) {
    --behind_ticks_left_;
  }
  if (action == MovingAction::kBackOff && behind_ticks_left_ > 0 && !side_close) {
    action = MovingAction::kWait;
  }
  // Leaving a lane forward needs the way ahead free of static hits.
  if (action == MovingAction::kClearLane && (mask & kLevel1Mask) != 0) {
    action = MovingAction::kBackOff;
  }
  moving_action_ = action;
  if (action == MovingAction::kNone) return std::nullopt;
  Command command;
  command.linear_damping = p.damping_avoid;
  const double error_rad = heading_error_rad(o);
  switch (action) {
    case MovingAction::kWait:
      command.behavior = Behavior::kStop;
      command.turn_force_n = heading_turn_force_n(error_rad, o.yaw_rate_radps, p);
      command.forward_force_n = speed_force_n(0.0, o.forward_speed_mps, p.damping_avoid, p);
      break;
    case MovingAction::kBackOff:
      command.behavior = Behavior::kBackwardMove;
      command.turn_force_n = yaw_rate_turn_force_n(0.0, o.yaw_rate_radps, p);
      command.forward_force_n =
          speed_force_n(-p.moving_back_off_mps, o.forward_speed_mps, p.damping_avoid, p);
      break;
    default:
      command.behavior = Behavior::kForwardMove;
      command.linear_damping = p.damping_goal;
      command.turn_force_n = yaw_rate_turn_force_n(0.0, o.yaw_rate_radps, p);
      command.forward_force_n = speed_force_n(p.v_max_mps, o.forward_speed_mps, p.damping_goal, p);
      break;
  }
  return command;
}

Command fleet_goal_seeking(const ControllerParams& p, const Observation& o) {
  const double error_rad = heading_error_rad(o);
  const double cone_rad = p.drive_cone_deg * kDegToRad;
  if (std::abs(error_rad) > cone_rad) {
    Command command = thesis_goal_seeking(p, o);
    // A square robot's corners sweep r around the centre: back off first when
    // something ahead is nearer than that.
    if (!room_to_turn(p, o)) {
      command.forward_force_n = speed_force_n(-p.back_off_mps, o.forward_speed_mps,
                                              command.linear_damping, p);
    }
    return command;
  }
  Command command;
  command.behavior = Behavior::kGoalSeeking;
  command.linear_damping = p.damping_goal;
  command.turn_force_n = heading_turn_force_n(error_rad, o.yaw_rate_radps, p);
  const double braking_room_m = std::max(0.0, distance_to_goal_m(o) - p.goal_tolerance_m);
  // Brake for the goal and for whatever the front ray sees (a goal on a face).
  const double free_m = std::max(0.0, front_clearance_m(p, o) - p.very_close_m);
  const double target_mps = std::min({p.v_max_mps * (1.0 - std::abs(error_rad) / cone_rad),
                                      std::sqrt(2.0 * p.brake_decel_mps2 * braking_room_m),
                                      std::sqrt(2.0 * p.brake_decel_mps2 * free_m)});
  command.forward_force_n = speed_force_n(target_mps, o.forward_speed_mps, p.damping_goal, p);
  return command;
}

void FleetController::reset_progress(double distance_m) {
  best_distance_m_ = distance_m;
  ticks_without_progress_ = 0;
  avoided_since_progress_ = false;
}

void FleetController::track_progress(double distance_m, uint32_t static_mask) {
  if (best_distance_m_ < 0.0 || distance_m < best_distance_m_ - params_.progress_eps_m) {
    reset_progress(distance_m);
    return;
  }
  ++ticks_without_progress_;
  if (static_mask != 0) avoided_since_progress_ = true;
}

void FleetController::maybe_start_following(const Observation& o, double distance_m,
                                            uint32_t static_mask) {
  const double stuck_s = static_cast<double>(ticks_without_progress_) * params_.control_dt_s;
  if (stuck_s < params_.stuck_time_s || !avoided_since_progress_ || static_mask == 0) return;
  if (next_side_ != 0) {
    follow_side_ = next_side_;
  } else {
    // Turn towards the more open side; the wall stays on the other one.
    const double open_left = seen_m(o.rays[kFrontLeftLong]) + seen_m(o.rays[kLeft]);
    const double open_right = seen_m(o.rays[kFrontRightLong]) + seen_m(o.rays[kRight]);
    follow_side_ = open_right >= open_left ? 1 : -1;
  }
  mode_ = FleetMode::kFollow;
  entry_distance_m_ = std::min(distance_m, best_distance_m_);
  follow_ticks_ = 0;
}

bool FleetController::goal_way_clear(const Observation& o, uint32_t mask) const {
  const double bearing_rad = heading_error_rad(o);
  if (std::abs(bearing_rad) > 100.0 * kDegToRad) return false;
  for (int i = 0; i < kSensorCount; ++i) {
    const double off = std::abs(wrap_angle(kSensorLayout[i].angle_rad - bearing_rad));
    if (off < 50.0 * kDegToRad && (mask & bit(i))) return false;
  }
  return true;
}

void FleetController::maybe_stop_following(const Observation& o, double distance_m, uint32_t mask) {
  ++follow_ticks_;
  const bool closer = distance_m < entry_distance_m_ - params_.leave_margin_m;
  const bool timed_out =
      static_cast<double>(follow_ticks_) * params_.control_dt_s > params_.follow_max_s;
  if (!(closer && goal_way_clear(o, mask)) && !timed_out) return;
  // A timed-out episode tries the other side next time; a good one lets the next choose.
  next_side_ = timed_out ? -follow_side_ : 0;
  mode_ = FleetMode::kSeek;
  reset_progress(distance_m);
}

bool FleetController::dynamic_ahead(const Observation& o) const {
  const RayReading& front = o.rays[kFront];
  if (params_.dynamic_front_long && is_dynamic(front.hit) &&
      front.range_m < params_.dynamic_factor * thresholds_.long_m) {
    return true;
  }
  const RayReading& fl = o.rays[kFrontLeftLong];
  const RayReading& fr = o.rays[kFrontRightLong];
  return is_dynamic(fl.hit) && is_dynamic(fr.hit) &&
         fl.range_m < ray_threshold_m(thresholds_, kFrontLeftLong, fl.hit) &&
         fr.range_m < ray_threshold_m(thresholds_, kFrontRightLong, fr.hit);
}

Command FleetController::seek(const Observation& o, uint32_t mask, uint32_t dynamic) {
  const ControllerParams& p = params_;
  const double slow_mps = p.v_safe_mps * p.dynamic_slow_factor;
  const uint32_t right_blocked = (mask & ~dynamic) & (bit(kFrontRightLong) | bit(kRight));

  // Only robots on that side, nothing static close: in a knot of robots turning
  // away turns into the next one.
  if (diagonal_passing() && (mask & ~side_rays(diagonal_side_)) == 0 && (mask & ~dynamic & kLevel1Mask) == 0) {
    return pass_diagonal_robot(o, mask);
  }

  const uint32_t both_short = bit(kFrontLeftShort) | bit(kFrontRightShort);
  if ((mask & kLevel1Mask) == both_short && (dynamic & both_short) == 0) {
    return squeeze_through(o);
  }
  if (mask & kLevel1Mask) {
    Command command = thesis_avoidance(p, o, mask);
    // A fast turn with a hit this close sweeps a corner into it: turn slowly
    // until the back-off has made room.
    if (!room_to_turn(p, o) && command.turn_force_n != 0.0) {
      const double rate_radps = std::copysign(p.tight_turn_radps, command.turn_force_n);
      command.turn_force_n = yaw_rate_turn_force_n(rate_radps, o.yaw_rate_radps, p);
    }
    // Nothing watches the back: reverse no faster than back_off_mps.
    if (command.forward_force_n < 0.0) {
      command.forward_force_n = std::max(
          command.forward_force_n,
          speed_force_n(-p.back_off_mps, o.forward_speed_mps, command.linear_damping, p));
    }
    if ((mask & kLevel1Mask) == bit(kFront)) {
      double side = 1.0;  // the thesis always turns left
      if ((dynamic & bit(kFront)) && p.keep_right && !right_blocked) {
        side = -1.0;
      } else if (!(dynamic & bit(kFront)) && p.front_turn_to_goal && heading_error_rad(o) < 0.0) {
        side = -1.0;
      }
      command.turn_force_n = side * std::abs(command.turn_force_n);
    }
    return command;
  }
  if (p.keep_right && dynamic_ahead(o)) {
    yield_ticks_left_ = static_cast<int64_t>(std::ceil(p.yield_hold_s / p.control_dt_s));
  }
  if (p.keep_right && !right_blocked && yield_ticks_left_ > 0 && (mask & ~dynamic) == 0) {
    --yield_ticks_left_;
    // Aim right of the goal at a walking pace: robots that all do this pass
    // each other on the left, like a roundabout.
    Observation aside = o;
    const double bearing = heading_to_goal_rad(o) - p.yield_angle_deg * kDegToRad;
    const double reach = std::max(distance_to_goal_m(o), 1.0);
    aside.goal_x_m = o.x_m + reach * std::cos(bearing);
    aside.goal_y_m = o.y_m + reach * std::sin(bearing);
    Command command = fleet_goal_seeking(p, aside);
    const double hold_n = p.mass_kg * p.damping_goal * slow_mps;
    if (o.forward_speed_mps > slow_mps)
      command.forward_force_n = std::min(command.forward_force_n, hold_n);
    command.behavior = Behavior::kForwardMove;
    return command;
  }
  if (yield_ticks_left_ > 0) --yield_ticks_left_;
  // Follow-Wall along robots beside is harmless while it heads for the aim
  // (a queue at a door); for long and away from it, the robots beside drive
  // the robot off its way.
  if (p.side_pass && beside_only(mask, dynamic) && std::abs(heading_error_rad(o)) > kQuarterPi &&
      static_cast<double>(beside_ticks_) * p.control_dt_s > p.side_pass_after_s) {
    return pass_alongside(o, mask);
  }
  if (mask != 0) {
    Command command = thesis_avoidance(p, o, mask);
    const double hold_n = p.mass_kg * p.damping_avoid * slow_mps;
    if (dynamic != 0 && o.forward_speed_mps > slow_mps) {
      command.forward_force_n = std::min(command.forward_force_n, hold_n);
    }
    return command;
  }
  return fleet_goal_seeking(p, o);
}

Command FleetController::squeeze_through(const Observation& o) const {
  // Both short diagonals see something and the front is clear: a passage, not
  // a wall ahead. Creep on towards its more open side instead of backing out
  // blind (the thesis' Backward Move with F(0, -6k)).
  const ControllerParams& p = params_;
  // Room on each side, sideways from the centre: the side ray and the short
  // diagonal projected; steer towards the middle of the passage.
  const double left_m =
      std::min(seen_m(o.rays[kLeft]), seen_m(o.rays[kFrontLeftShort]) * std::cos(kQuarterPi));
  const double right_m =
      std::min(seen_m(o.rays[kRight]), seen_m(o.rays[kFrontRightShort]) * std::cos(kQuarterPi));
  const double rate_radps = clamp_abs(p.follow_kp * (left_m - right_m), 0.6);
  Command command;
  command.behavior = Behavior::kForwardMove;
  command.linear_damping = p.damping_avoid;
  command.turn_force_n = yaw_rate_turn_force_n(rate_radps, o.yaw_rate_radps, p);
  command.forward_force_n =
      speed_force_n(p.dynamic_slow_factor * p.v_safe_mps, o.forward_speed_mps, p.damping_avoid, p);
  return command;
}

Command FleetController::pass_alongside(const Observation& o, uint32_t mask) const {
  // Only robots beside: traffic, not a wall. Table 3.1's Follow-Wall drives
  // straight on, and two robots side by side that each follow the other drive
  // on together, away from both goals. Seek on instead, slowly, turning away
  // from them only. One that must turn towards a robot on its right lets it
  // draw ahead; towards one on its left it holds its speed and draws ahead.
  const ControllerParams& p = params_;
  const double slow_mps = p.v_safe_mps * p.dynamic_slow_factor;
  Command command = fleet_goal_seeking(p, o);
  const double error_rad = heading_error_rad(o);
  const uint32_t towards = error_rad > 0.0 ? bit(kLeft) : bit(kRight);
  double target_mps = slow_mps;
  if ((mask & towards) != 0) {
    command.turn_force_n = yaw_rate_turn_force_n(0.0, o.yaw_rate_radps, p);
    if (towards == bit(kRight)) target_mps = 0.5 * slow_mps;
    command.forward_force_n = speed_force_n(target_mps, o.forward_speed_mps, p.damping_avoid, p);
    command.linear_damping = p.damping_avoid;
  } else if (o.forward_speed_mps > slow_mps) {
    command.forward_force_n = std::min(command.forward_force_n, p.mass_kg * command.linear_damping * slow_mps);
  }
  command.behavior = Behavior::kForwardMove;
  return command;
}

void FleetController::track_diagonal_robot(uint32_t mask, uint32_t dynamic) {
  const uint32_t robots = mask & dynamic;
  const bool right = (robots & bit(kFrontRightShort)) != 0;
  const bool left = (robots & bit(kFrontLeftShort)) != 0;
  if (right != left) {
    const int side = right ? -1 : 1;
    if (side != diagonal_side_) diagonal_ticks_ = 0;
    diagonal_side_ = side;
    ++diagonal_ticks_;
    diagonal_gap_ticks_ = 0;
    return;
  }
  if (diagonal_side_ == 0) return;
  // Backing off moves it to the long diagonal or the side ray: it is still there.
  if ((robots & side_rays(diagonal_side_)) != 0) {
    diagonal_gap_ticks_ = 0;
  } else if (static_cast<double>(++diagonal_gap_ticks_) * params_.control_dt_s > kDiagonalForget_s) {
    diagonal_side_ = 0;
    diagonal_ticks_ = 0;
  }
}

bool FleetController::diagonal_passing() const {
  return params_.diagonal_pass && diagonal_side_ != 0 &&
         static_cast<double>(diagonal_ticks_) * params_.control_dt_s > params_.diagonal_pass_after_s;
}

Command FleetController::pass_diagonal_robot(const Observation& o, uint32_t mask) const {
  // A robot that stays off one front corner (parked at its goal, or queued) is
  // where Backward Move and goal seeking take turns: one backs out of the
  // doubled threshold, the other turns back into it, for as long as it stays.
  // Turn away until the short diagonal is clear, then seek on past it without
  // turning towards it.
  const ControllerParams& p = params_;
  const uint32_t near_short = diagonal_side_ < 0 ? bit(kFrontRightShort) : bit(kFrontLeftShort);
  if ((mask & near_short) != 0) {
    const double rate_radps = room_to_turn(p, o) ? kDiagonalPassTurnRadps : p.tight_turn_radps;
    Command command;
    command.behavior = Behavior::kForwardMove;
    command.linear_damping = p.damping_avoid;
    command.turn_force_n = yaw_rate_turn_force_n(-diagonal_side_ * rate_radps, o.yaw_rate_radps, p);
    command.forward_force_n = speed_force_n(0.0, o.forward_speed_mps, p.damping_avoid, p);
    return command;
  }
  return pass_alongside(o, diagonal_side_ < 0 ? bit(kRight) : bit(kLeft));
}

Command FleetController::follow_wall(const Observation& o) const {
  const ControllerParams& p = params_;
  const int s = follow_side_;
  const RayReading& side = o.rays[s > 0 ? kLeft : kRight];
  const RayReading& diag_long = o.rays[s > 0 ? kFrontLeftLong : kFrontRightLong];
  const RayReading& diag_short = o.rays[s > 0 ? kFrontLeftShort : kFrontRightShort];
  const RayReading& front = o.rays[kFront];
  const RayReading& other_side = o.rays[s > 0 ? kRight : kLeft];
  const RayReading& other_diag = o.rays[s > 0 ? kFrontRightLong : kFrontLeftLong];

  const double wall_m = std::min(seen_m(side), seen_m(diag_long) * std::cos(kQuarterPi));
  // In a passage narrower than two follow distances keep to its middle, or
  // the follower swings into the other side.
  const double other_m = std::min(seen_m(other_side), seen_m(other_diag) * std::cos(kQuarterPi));
  const double target_m = std::min(p.follow_distance_m, 0.5 * (wall_m + other_m));
  const bool blocked =
      (front.hit != HitKind::kNone &&
       front.range_m < p.follow_distance_m + p.robot_half_extent_m) ||
      (diag_short.hit != HitKind::kNone && diag_short.range_m < p.follow_distance_m);
  const double max_rate = 1.0;  // rad/s, a gentle sweep
  double rate = 0.0;
  double speed = p.v_safe_mps;
  if (blocked) {
    rate = -s * max_rate;
    speed = room_to_turn(p, o) ? 0.0 : -p.back_off_mps;
  } else if (wall_m > 2.0 * p.follow_distance_m) {
    speed = 0.8 * p.v_safe_mps;
    rate = s * speed / p.follow_distance_m;  // round the corner
  } else {
    rate = s * clamp_abs(p.follow_kp * (wall_m - target_m), max_rate);
  }
  Command command;
  command.behavior = Behavior::kFollowWall;
  command.linear_damping = p.damping_avoid;
  command.turn_force_n = yaw_rate_turn_force_n(rate, o.yaw_rate_radps, p);
  command.forward_force_n = speed_force_n(speed, o.forward_speed_mps, p.damping_avoid, p);
  return command;
}

// ---- the way on the map -------------------------------------------------------------------

Eigen::Vector2d FleetController::way_point_ahead(const Eigen::Vector2d& position_m) {
  const Eigen::Vector2d far = carrot_on_path(path_, position_m, params_.plan_lookahead_m, &path_index_);
  if (!params_.plan_in_sight) return far;
  // Towards the point in sight, as far off as the look-ahead's: goal seeking
  // brakes for its aim, and the way goes on beyond it.
  const Eigen::Vector2d near = carrot_in_sight(*map_, path_, position_m, far, params_.plan_lookahead_m, path_index_);
  const Eigen::Vector2d towards = near - position_m;
  if (near == far || towards.norm() < 1e-6) return far;
  return position_m + towards.normalized() * (far - position_m).norm();
}

double FleetController::way_remaining_m(const Eigen::Vector2d& position_m) const {
  if (path_.empty()) return 0.0;
  const size_t i = std::min(path_index_, path_.size() - 1);
  return path_length_to_.back() - path_length_to_[i] + (path_[i] - position_m).norm();
}

void FleetController::replan(const Observation& o) {
  const ControllerParams& p = params_;
  PathQuery query;
  query.start_m = {o.x_m, o.y_m};
  query.goal_m = {o.goal_x_m, o.goal_y_m};
  query.goal_slack_m = std::max(0.5, p.goal_tolerance_m + 1.0);
  query.near_cost = p.plan_near_cost;
  path_ = plan_path(*map_, query);
  if (path_.empty() && map_->guessed_cells() > 0) {
    // The cells a stall guessed blocked may be what closed the last way (a
    // robot wedged in a gap marks the gap): forget the guesses, keep what the
    // rays saw.
    map_->clear_guesses();
    path_ = plan_path(*map_, query);
  }
  path_index_ = 0;
  path_length_to_.assign(path_.size(), 0.0);
  for (size_t i = 1; i < path_.size(); ++i) {
    path_length_to_[i] = path_length_to_[i - 1] + (path_[i] - path_[i - 1]).norm();
  }
  map_changed_ = false;
  replan_ticks_left_ = std::max<int64_t>(1, std::lround(p.plan_replan_s / p.control_dt_s));
  // No way on the map: the reactive controller drives; look again a little later.
  retry_ticks_left_ = path_.empty() ? std::max<int64_t>(1, std::lround(5.0 / p.control_dt_s)) : 0;
  // A new way starts a new record of progress along it, but not a new stall
  // clock: re-planned every plan_replan_s while the rays file new hits of what
  // the robot is wedged against, it would otherwise never count as stalled.
  way_best_remaining_m_ = -1.0;
}

Eigen::Vector2d FleetController::lane_shift(const Eigen::Vector2d& carrot_m, const Observation& o) const {
  // Keep right: move the aim point to the right of the way, as far as the map
  // leaves the robot its full clearance (plan_clearance_m).
  const Eigen::Vector2d along = carrot_m - Eigen::Vector2d(o.x_m, o.y_m);
  if (along.norm() < 1e-6) return carrot_m;
  const Eigen::Vector2d right = Eigen::Vector2d(along.y(), -along.x()).normalized();
  double shift_m = 0.0;
  const double step_m = 0.5 * map_->cell_m();
  for (double s = step_m; s <= params_.lane_offset_m + 1e-9; s += step_m) {
    const Eigen::Vector2i cell = map_->cell_of(carrot_m + s * right);
    if (map_->blocked(cell.x(), cell.y()) || map_->close_to_obstacle(cell.x(), cell.y())) break;
    shift_m = s;
  }
  return carrot_m + shift_m * right;
}

void FleetController::draw_knot_role() {
  // Robots that hold each other up all apply the same rules, and the same
  // rules meet the same way again (nose to nose at the doubled threshold, each
  // backing off and driving on in turn, for minutes). A draw of each robot's
  // own stream makes them differ: one stands, the other goes on with robots at
  // the thesis' single thresholds (Very-Close and the hull guard still act).
  const ControllerParams& p = params_;
  const bool go = knot_draw(p.knot_seed, knot_draws_++) >= 0.5;
  const double hold_s = go ? p.knot_go_s : p.knot_yield_s * (0.5 + knot_draw(p.knot_seed, knot_draws_++));
  knot_role_ = go ? KnotRole::kGo : KnotRole::kYield;
  knot_ticks_left_ = std::max<int64_t>(1, static_cast<int64_t>(std::ceil(hold_s / p.control_dt_s)));
}

void FleetController::guess_parked_robots(const Observation& o) {
  // File the robots the rays see near as guesses, from each hit to a half
  // extent beyond it, away from walls: among walls (a door, its queues) they
  // would close the way the robots are waiting for. Forgotten parked_forget_s
  // later, with every other guess (robots that were only queued move on).
  const ControllerParams& p = params_;
  const Eigen::Vector2d position(o.x_m, o.y_m);
  std::vector<Eigen::Vector2d> filed;  // which cells is decided before any is filed: a guess makes its neighbours near
  for (const RayReading& ray : o.rays) {
    const double clearance_m = ray.range_m - hull_offset_m(p.robot_half_extent_m, ray.angle_rad);
    if (ray.hit != HitKind::kRobot || clearance_m >= p.plan_lookahead_m) continue;
    const Eigen::Vector2d direction(std::cos(o.yaw_rad + ray.angle_rad), std::sin(o.yaw_rad + ray.angle_rad));
    for (double beyond_m = 0.0; beyond_m <= p.robot_half_extent_m + 1e-9; beyond_m += 0.5 * p.plan_cell_m) {
      const Eigen::Vector2d point = position + (ray.range_m + beyond_m) * direction;
      const Eigen::Vector2i cell = map_->cell_of(point);
      if (map_->inside(cell.x(), cell.y()) && !map_->near_obstacle(cell.x(), cell.y())) filed.push_back(point);
    }
  }
  for (const Eigen::Vector2d& point : filed) map_->mark_guessed(point);
  parked_ticks_left_ = std::max<int64_t>(1, static_cast<int64_t>(std::ceil(p.parked_forget_s / p.control_dt_s)));
}

bool FleetController::update_way(const Observation& o) {
  const ControllerParams& p = params_;
  const Eigen::Vector2d position(o.x_m, o.y_m);
  const Eigen::Vector2d goal(o.goal_x_m, o.goal_y_m);
  if (!map_) {
    ObstacleMapSpec spec;
    spec.cell_m = p.plan_cell_m;
    spec.hard_radius_m = p.plan_min_clearance_m;
    spec.close_radius_m = p.plan_clearance_m;
    spec.soft_radius_m = p.plan_soft_m;
    map_ = std::make_unique<ObstacleMap>(position, goal, spec);
    replan(o);
  }
  if (map_->add_static_hits(o)) map_changed_ = true;
  if (parked_ticks_left_ > 0 && --parked_ticks_left_ == 0 && map_->clear_guesses() > 0) map_changed_ = true;
  if (replan_ticks_left_ > 0) --replan_ticks_left_;
  if (retry_ticks_left_ > 0) --retry_ticks_left_;
  const bool blocked_ahead = !path_.empty() && path_blocked_ahead(*map_, path_, path_index_, 10.0);
  if ((path_.empty() && retry_ticks_left_ == 0) || blocked_ahead || (map_changed_ && replan_ticks_left_ == 0)) {
    replan(o);
  }
  if (path_.empty()) return false;
  // The last stretch aims at the goal itself (it may lie on a face, inside the clearance).
  Eigen::Vector2d carrot = (goal - position).norm() < p.plan_lookahead_m + 1.0
                               ? goal
                               : way_point_ahead(position);
  if (lane_ticks_left_ > 0) {
    --lane_ticks_left_;
    carrot = lane_shift(carrot, o);
  }
  // No progress along the way (a corner between the rays, a jam): what lies
  // just ahead of the front face counts as blocked, and the way is planned anew.
  const double remaining_m = way_remaining_m(position);
  if (way_best_remaining_m_ < 0.0 || remaining_m < way_best_remaining_m_ - p.progress_eps_m) {
    if (way_best_remaining_m_ >= 0.0) {  // real progress, not a fresh way
      stalls_ = 0;
      way_stall_ticks_ = 0;
    }
    way_best_remaining_m_ = remaining_m;
  } else if (moving_action_ == MovingAction::kNone && knot_role_ != KnotRole::kYield &&
             ++way_stall_ticks_ * p.control_dt_s > p.plan_stuck_s) {
    // Held up with no static hit near enough to explain it, or held up again
    // after a new way: something lies between the rays, just ahead (a corner
    // the front ray and a diagonal both miss). A hit the rays see is on the map.
    bool seen_near = false;
    bool traffic = false;  // held up by robots or moving obstacles: they will move, the map stays
    bool robots = false;
    for (const RayReading& ray : o.rays) {
      const double clearance_m = ray.range_m - hull_offset_m(p.robot_half_extent_m, ray.angle_rad);
      seen_near = seen_near || (ray.hit != HitKind::kNone && clearance_m < p.plan_emergency_m + 0.5);
      traffic = traffic || (is_dynamic(ray.hit) && clearance_m < 2.0 * p.plan_lookahead_m);
      robots = robots || (ray.hit == HitKind::kRobot && clearance_m < 2.0 * p.plan_lookahead_m);
    }
    if (robots && p.knot_break) draw_knot_role();
    // Held up by robots stall after stall: the way may lead past one parked
    // at its goal, closer than the rules let the robot drive.
    if (robots && p.parked_guess && stalls_ >= kParkedAfterStalls) guess_parked_robots(o);
    if (++stalls_ >= 2) seen_near = false;
    if (traffic) seen_near = true;
    const double c = std::cos(o.yaw_rad);
    const double s = std::sin(o.yaw_rad);
    const double ahead_m = p.robot_half_extent_m + 0.5 * p.plan_cell_m;
    for (double y = -p.robot_half_extent_m; !seen_near && y <= p.robot_half_extent_m + 1e-9;
         y += 0.5 * p.plan_cell_m) {
      map_->mark_guessed(position + Eigen::Vector2d(c * ahead_m - s * y, s * ahead_m + c * y));
    }
    const int stalls = stalls_;
    way_stall_ticks_ = 0;
    replan(o);
    stalls_ = stalls;  // replan() resets the progress record, not the count of stalls
    if (path_.empty()) return false;
    carrot = way_point_ahead(position);
  }
  guided_ = o;
  guided_.goal_x_m = carrot.x();
  guided_.goal_y_m = carrot.y();
  return true;
}

uint32_t FleetController::way_mask(const Observation& o, uint32_t mask, uint32_t dynamic) const {
  // The way keeps clear of what the map holds: of the static hits only those
  // that come this close to the hull still count (a corner between the rays).
  // Robots and moving obstacles ahead count at their doubled thresholds; on a
  // diagonal, where keep-right passes them, only when they come as close.
  uint32_t out = mask & dynamic & bit(kFront);
  for (int i : {kFront, kFrontLeftShort, kFrontRightShort}) {
    const RayReading& ray = o.rays[static_cast<size_t>(i)];
    if ((mask & bit(i)) == 0) continue;
    const double clearance_m = ray.range_m - hull_offset_m(params_.robot_half_extent_m, ray.angle_rad);
    const double near_m = (dynamic & bit(i)) != 0 ? params_.plan_emergency_m + 0.2 : params_.plan_emergency_m;
    if (clearance_m < near_m) out |= bit(i);
  }
  return out;
}

void FleetController::collect_arc_points(const Observation& o) {
  // Every static hit the map holds near the robot and this tick's hits of
  // robots and moving obstacles, in the robot frame.
  const Eigen::Vector2d position(o.x_m, o.y_m);
  map_points_.clear();
  map_->hits_near(position, params_.arc_reach_m, map_points_);
  const double c = std::cos(o.yaw_rad);
  const double s = std::sin(o.yaw_rad);
  arc_points_.clear();
  for (const Eigen::Vector2d& point : map_points_) {
    const Eigen::Vector2d d = point - position;
    arc_points_.emplace_back(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  }
  for (const RayReading& ray : o.rays) {
    if (!is_dynamic(ray.hit)) continue;
    arc_points_.emplace_back(ray.range_m * std::cos(ray.angle_rad), ray.range_m * std::sin(ray.angle_rad));
  }
}

std::optional<Command> FleetController::follow_way(const Observation& o, const Observation& g, const RayMasks& rays,
                                                   uint32_t dynamic) {
  const ControllerParams& p = params_;
  // Keep right while a robot is in view ahead or beside (passing it), and a while after.
  bool robot_near = false;
  for (int i = 0; i < kSensorCount; ++i) {
    const RayReading& ray = o.rays[static_cast<size_t>(i)];
    robot_near = robot_near || (ray.hit == HitKind::kRobot && ray.range_m < p.dynamic_factor * thresholds_.long_m);
  }
  // In a corridor (static walls on both sides) keep right too: whoever comes
  // the other way meets a free lane, not a robot in the middle.
  const RayReading& left = o.rays[kLeft];
  const RayReading& right = o.rays[kRight];
  const bool corridor = left.hit == HitKind::kStatic && right.hit == HitKind::kStatic &&
                        left.range_m + right.range_m < 2.0 * p.robot_half_extent_m + 2.0 * p.lane_offset_m + 2.0;
  // Near walls (a door, a passage) robots pass keeping right as in a corridor.
  const Eigen::Vector2i here = map_->cell_of({o.x_m, o.y_m});
  const Eigen::Vector2i there = map_->cell_of({g.goal_x_m, g.goal_y_m});
  const bool confined = (map_->inside(here.x(), here.y()) && map_->near_obstacle(here.x(), here.y())) ||
                        (map_->inside(there.x(), there.y()) && map_->near_obstacle(there.x(), there.y()));
  if (p.keep_right && (corridor || (robot_near && confined))) {
    lane_ticks_left_ = static_cast<int64_t>(std::ceil(p.lane_hold_s / p.control_dt_s));
  }
  if (robot_near && lane_ticks_left_ == 0) {
    // In the open, robots get the reactive fleet rules (keep right by turning
    // aside, Table 3.1 at doubled thresholds) towards the way's point.
    return seek(g, (rays.active & rays.dynamic) | way_mask(o, rays.active, dynamic), rays.dynamic);
  }
  if (!p.way_arcs) {
    // Table 3.1 and goal seeking towards the way's point, static hits only when close.
    const uint32_t mask = way_mask(o, rays.active, dynamic);
    const uint32_t one_side = mask & kLevel1Mask & ~dynamic;
    if (p.edge_past && (one_side == bit(kFrontLeftShort) || one_side == bit(kFrontRightShort))) {
      // A corner close by on one diagonal, the front clear: edge past it,
      // turning away, instead of the thesis' Backward Move (which the way
      // would only lead back into).
      Command command;
      command.behavior = Behavior::kForwardMove;
      command.linear_damping = p.damping_avoid;
      const double away = one_side == bit(kFrontLeftShort) ? -1.0 : 1.0;
      command.turn_force_n = yaw_rate_turn_force_n(away * p.tight_turn_radps, o.yaw_rate_radps, p);
      command.forward_force_n = speed_force_n(p.back_off_mps, o.forward_speed_mps, p.damping_avoid, p);
      return command;
    }
    // Passing a robot held off one front corner, the short diagonal just
    // clear: goal seeking would turn back into it (and the short diagonal
    // turn away again, tick after tick, for good); seek passes it.
    if ((mask & kLevel1Mask) || diagonal_passing()) return seek(g, mask, dynamic & mask);
    Command command = fleet_goal_seeking(p, g);
    const double slow_mps = lane_ticks_left_ > 0 && (dynamic & kLevel1Mask) == 0 ? p.v_safe_mps
                                                                                  : p.v_safe_mps * p.dynamic_slow_factor;
    if ((dynamic != 0 || lane_ticks_left_ > 0) && g.forward_speed_mps > slow_mps) {
      command.forward_force_n = std::min(command.forward_force_n, p.mass_kg * p.damping_goal * slow_mps);
    }
    return command;
  }
  collect_arc_points(o);
  const double c = std::cos(o.yaw_rad);
  const double s = std::sin(o.yaw_rad);
  const Eigen::Vector2d aim_world = Eigen::Vector2d(g.goal_x_m - o.x_m, g.goal_y_m - o.y_m);
  WayArcQuery query;
  query.points = &arc_points_;
  query.aim_m = {c * aim_world.x() + s * aim_world.y(), -s * aim_world.x() + c * aim_world.y()};
  query.margin_m = p.arc_margin_m;
  query.brake_decel_mps2 = p.brake_decel_mps2;
  query.speed_limit_mps = p.v_max_mps;
  if (dynamic != 0 || lane_ticks_left_ > 0) query.speed_limit_mps = p.v_safe_mps * p.dynamic_slow_factor;
  // What the forward rays see now limits the speed to what can brake before it
  // along the ray: the face beyond a seen point is not on the map yet.
  for (int i : {kFront, kFrontLeftShort, kFrontRightShort, kFrontLeftLong, kFrontRightLong}) {
    const RayReading& ray = o.rays[static_cast<size_t>(i)];
    if (ray.hit == HitKind::kNone) continue;
    const double room_m = ray.range_m - hull_offset_m(p.robot_half_extent_m, ray.angle_rad) - p.very_close_m;
    const double along = std::max(0.3, std::cos(ray.angle_rad));
    query.speed_limit_mps =
        std::min(query.speed_limit_mps, std::sqrt(2.0 * p.brake_decel_mps2 * std::max(0.0, room_m)) / along);
  }
  // A square's corners sweep robot_radius_m round the centre: without that
  // room the fan turns no faster than a Backward Move's tight turn.
  if (!room_to_turn(p, o)) query.max_turn_radps = p.tight_turn_radps;
  const WayArc arc = choose_way_arc(p, query);
  if (!arc.found) return std::nullopt;
  Command command;
  command.behavior = lane_ticks_left_ > 0 ? Behavior::kForwardMove : Behavior::kGoalSeeking;
  command.linear_damping = p.damping_goal;
  command.turn_force_n = yaw_rate_turn_force_n(arc.w_radps, o.yaw_rate_radps, p);
  command.forward_force_n = speed_force_n(arc.v_mps, o.forward_speed_mps, p.damping_goal, p);
  return command;
}

void FleetController::keep_clear_of_tracks(const Observation& o, uint32_t mask, Command& command) {
  const ControllerParams& p = params_;
  std::vector<TrackedDisc> bodies;
  for (const Neighbour& n : o.neighbours) {
    if (n.kind == protocol::BodyKind::kRobot) continue;
    bodies.push_back({{n.rel_x_m, n.rel_y_m}, {n.vx_mps, n.vy_mps}, n.radius_m});
  }
  if (bodies.empty()) return;
  const double wanted_mps =
      speed_of_force_mps(command.forward_force_n, o.forward_speed_mps, command.linear_damping, p);
  SpeedProfileQuery query;
  query.half_extent_m = p.robot_half_extent_m;
  query.margin_m = p.track_margin_m;
  query.horizon_s = p.track_horizon_s;
  query.speed_mps = o.forward_speed_mps;
  query.min_speed_mps = -p.track_reverse_mps;
  // Faster than the rules want only to clear a lane: heading for the aim,
  // nothing static close ahead.
  const bool may_dash = (mask & kLevel1Mask) == 0 && std::abs(heading_error_rad(o)) < p.drive_cone_deg * kDegToRad;
  query.max_speed_mps = may_dash ? p.v_max_mps : std::max(0.0, wanted_mps);
  const SpeedProfile profile = plan_speed_profile(query, bodies);
  // A turn swings the corners sideways: none with a tracked body beside the hull.
  for (const TrackedDisc& b : bodies) {
    if (distance_to_square(b.position_m, p.robot_half_extent_m) - b.radius_m < p.track_turn_gap_m) {
      command.turn_force_n = yaw_rate_turn_force_n(0.0, o.yaw_rate_radps, p);
      break;
    }
  }
  if (std::abs(profile.speed_mps - wanted_mps) < 1e-3 * p.v_max_mps) return;
  command.linear_damping = p.damping_goal;
  command.forward_force_n = speed_force_n(profile.speed_mps, o.forward_speed_mps, p.damping_goal, p);
  // Slowed or stopped for traffic: not stuck (the progress rules read this next tick).
  if (std::abs(profile.speed_mps) < std::abs(wanted_mps)) moving_action_ = MovingAction::kWait;
}

void FleetController::escape_vetoed_turn(const Observation& o, int direction, Command& command) const {
  // Very-Close stopped a turn on the spot: with nothing else moving the robot
  // it would stand there for good (thesis_arena seed 6: 490 s beside a cube
  // face 0.24 m off its side). Drive to where the turn is free, as the hull
  // guard does (guard_escape), with Very-Close's margin.
  const ControllerParams& p = params_;
  if (!p.guard_escape || std::abs(command.forward_force_n) > p.mass_kg * command.linear_damping * 0.05) return;
  // Among robots and moving obstacles waiting is the better part: they move on.
  for (const RayReading& ray : o.rays) {
    const double clearance_m = ray.range_m - hull_offset_m(p.robot_half_extent_m, ray.angle_rad);
    if (is_dynamic(ray.hit) && clearance_m < p.moving_danger_m) return;
  }
  if (drive_to_free_turn(p, memory_.local_points(o), p.very_close_m, direction, o.forward_speed_mps, command)) {
    apply_very_close(p, o.rays, command);  // nothing close ahead when driving on
  }
}

std::optional<Command> FleetController::avoid_robots(const Observation& o) const {
  const ControllerParams& p = params_;
  // In the open only: among walls (corridors, doors) the lanes of the way keep
  // robots apart, and ORCA's caps on the rays would stall it there. Nor among
  // moving obstacles: they are the moving-obstacle layer's (ORCA would take
  // them for walls).
  if (lane_ticks_left_ > 0) return std::nullopt;
  for (const RayReading& ray : o.rays) {
    if (ray.hit == HitKind::kStatic && ray.range_m < p.neighbour_orca_open_m) return std::nullopt;
    if (ray.hit == HitKind::kMoving) return std::nullopt;
  }
  const auto near_robot = [&](const Neighbour& n) {
    return n.kind == protocol::BodyKind::kRobot && std::hypot(n.rel_x_m, n.rel_y_m) <= p.neighbour_orca_range_m;
  };
  if (std::none_of(o.neighbours.begin(), o.neighbours.end(), near_robot)) return std::nullopt;
  // ORCA (orca_controller.h) against those robots, with the rays' caps for
  // everything else, towards the way's point.
  Observation robots = o;
  robots.neighbours.clear();
  std::copy_if(o.neighbours.begin(), o.neighbours.end(), std::back_inserter(robots.neighbours), near_robot);
  size_t hard = 0;
  const std::vector<OrcaLine> lines = orca_lines(p, robots, &hard);
  const Eigen::Vector2d chosen = solve_orca(lines, hard, p.v_max_mps, orca_preferred_velocity(p, robots));
  Command command = orca_drive(p, o, chosen);
  command.behavior = Behavior::kForwardMove;
  return command;
}

Command FleetController::step(const Observation& o) {
  check_observation(o);
  for (const Neighbour& n : o.neighbours) tracks_seen_ = tracks_seen_ || n.kind != protocol::BodyKind::kRobot;
  const bool tracked = params_.moving_avoid && params_.track_moving && tracks_seen_;
  tracker_.update(o);
  memory_.update(o);
  robot_memory_.update(o);
  if (knot_ticks_left_ > 0 && --knot_ticks_left_ == 0) knot_role_ = KnotRole::kNone;
  const Thresholds& thresholds = knot_role_ == KnotRole::kGo ? single_thresholds_ : thresholds_;
  // Static hits behind the goal do not count: the goal may touch a face.
  const RayMasks rays{active_mask(thresholds, o.rays) & ~behind_goal_mask(o, params_.goal_behind_margin_m),
                      dynamic_mask(thresholds, o.rays)};
  uint32_t mask = rays.active;
  uint32_t dynamic = rays.dynamic;
  if (params_.moving_avoid) {
    // Moving hits are handled by respond_to_moving, not by Table 3.1.
    uint32_t moving = 0;
    for (int i = 0; i < kSensorCount; ++i) {
      if (o.rays[static_cast<size_t>(i)].hit == HitKind::kMoving) moving |= bit(i);
    }
    if (wait_ticks_ * params_.control_dt_s <= params_.moving_wait_max_s) {
      mask &= ~moving;
      dynamic &= ~moving;
    }
  }
  beside_ticks_ = beside_only(mask, dynamic) ? beside_ticks_ + 1 : 0;
  track_diagonal_robot(mask, dynamic);
  on_way_ = params_.plan && update_way(o);
  const Observation& aim = on_way_ ? guided_ : o;
  if (on_way_) mask = way_mask(o, mask, dynamic);
  const uint32_t static_mask = mask & ~dynamic;
  const double distance_m = distance_to_goal_m(o);

  Command command;
  bool arc_chosen = false;
  if (distance_m <= params_.goal_tolerance_m) {
    command = stop_at_goal(params_, o);
  } else {
    if (on_way_) {
      mode_ = FleetMode::kSeek;  // the way leads out of traps; wall following is for no way
      reset_progress(distance_m);
    } else if (moving_action_ != MovingAction::kNone) {
      // Waiting for traffic is not being stuck.
      reset_progress(std::min(distance_m, best_distance_m_ < 0.0 ? distance_m : best_distance_m_));
    } else if (mode_ == FleetMode::kSeek) {
      track_progress(distance_m, static_mask);
      maybe_start_following(o, distance_m, static_mask);
    } else {
      maybe_stop_following(o, distance_m, mask);
    }
    const bool dynamic_close = (dynamic & kLevel1Mask) != 0;
    if (tracked) moving_action_ = MovingAction::kNone;
    std::optional<Command> yielded =
        params_.moving_avoid && !tracked ? respond_to_moving(aim, mask) : std::nullopt;
    if (!yielded && params_.neighbour_orca) yielded = avoid_robots(aim);
    if (yielded) {
      command = *yielded;
    } else if (knot_role_ == KnotRole::kYield && on_way_) {
      command = stop_at_goal(params_, o);  // brake to a stand, heading held, as at the goal
    } else if (const std::optional<Command> arc = on_way_ ? follow_way(o, aim, rays, dynamic) : std::nullopt) {
      command = *arc;
      arc_chosen = params_.way_arcs;
    } else {
      command =
          mode_ == FleetMode::kFollow && !dynamic_close ? follow_wall(o) : seek(o, mask, dynamic);
    }
  }
  if (knot_role_ == KnotRole::kGo && command.behavior == Behavior::kBackwardMove) {
    // Backing off a robot it goes on past, a turn swings the corners into it.
    command.turn_force_n = yaw_rate_turn_force_n(0.0, o.yaw_rate_radps, params_);
  }
  // An arc has checked the whole footprint against every known hit already.
  if (!arc_chosen) {
    guard_points_.clear();
    memory_.append_local_points(o, guard_points_);
    if (knot_role_ == KnotRole::kGo) robot_memory_.append_local_points(o, guard_points_);
    apply_hull_guard(params_, guard_points_, o.yaw_rate_radps, o.forward_speed_mps, command);
    if (on_way_ && params_.map_turn_guard && std::abs(o.forward_speed_mps) < params_.back_off_mps) {
      // Turning on the spot, the corners sweep where no ray looks now: check
      // such turns against every hit the map holds.
      // A tighter margin than for the recent hits: the map's hits are many, and
      // a passage the way leads through leaves little room either side.
      collect_arc_points(o);
      ControllerParams tight = params_;
      tight.guard_margin_m = params_.map_guard_margin_m;
      apply_turn_guard(tight, arc_points_, o.yaw_rate_radps, o.forward_speed_mps, command);
    }
  }
  if (tracked && distance_m > params_.goal_tolerance_m) {
    keep_clear_of_tracks(aim, mask, command);
    // The tracker tells where the moving bodies go: the profile's, not Very-Close's.
    std::vector<RayReading> unmoving = o.rays;
    for (RayReading& ray : unmoving) {
      if (ray.hit == HitKind::kMoving) ray.hit = HitKind::kNone;
    }
    apply_very_close(params_, unmoving, command);
  } else {
    const double turn_n = command.turn_force_n;
    apply_very_close(params_, o.rays, command);
    if (turn_n != 0.0 && command.turn_force_n == 0.0) escape_vetoed_turn(o, turn_n > 0.0 ? 1 : -1, command);
  }
  clamp_command(params_, command);
  command.active_rays_mask = mask;
  return command;
}

}  // namespace fleet::agent
