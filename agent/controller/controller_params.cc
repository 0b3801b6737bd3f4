#include "agent/controller/controller_params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "agent/controller/thresholds.h"

namespace fleet::agent {
namespace {

enum class Bound { kPositive, kNonNegative, kAtLeastOne, kAboveOne, kFlag, kDamping, kAngle };

// One row: where the value lives and what it may be. Exactly one member is set.
struct Spec {
  const char* name;
  double ControllerParams::*number;
  bool ControllerParams::*flag;
  Bound bound;
  const char* unit;
  const char* help;
};

Spec num(const char* name, double ControllerParams::*m, Bound b, const char* unit,
         const char* help) {
  return Spec{name, m, nullptr, b, unit, help};
}

Spec flag(const char* name, bool ControllerParams::*m, const char* help) {
  return Spec{name, nullptr, m, Bound::kFlag, "0/1", help};
}

using P = ControllerParams;
using B = Bound;

const std::vector<Spec>& specs() {
  static const std::vector<Spec> table{
      num("mass_kg", &P::mass_kg, B::kPositive, "kg", "robot mass"),
      num("yaw_inertia_kgm2", &P::yaw_inertia_kgm2, B::kPositive, "kg m^2", "robot yaw inertia"),
      num("lever_arm_m", &P::lever_arm_m, B::kPositive, "m",
          "distance ahead of the centre where the turn force acts"),
      num("angular_damping", &P::angular_damping, B::kNonNegative, "1/s",
          "the world's yaw damping coefficient"),
      num("robot_half_extent_m", &P::robot_half_extent_m, B::kPositive, "m",
          "centre to hull along x or y; short thresholds are counted from the hull"),
      num("robot_radius_m", &P::robot_radius_m, B::kPositive, "m",
          "r of equation (1): centre to the farthest hull point"),
      num("control_dt_s", &P::control_dt_s, B::kPositive, "s", "time between two control ticks"),
      num("v_max_mps", &P::v_max_mps, B::kPositive, "m/s", "V(max): goal-seeking speed"),
      num("v_safe_mps", &P::v_safe_mps, B::kPositive, "m/s", "V(safe): speed while avoiding"),
      num("brake_decel_mps2", &P::brake_decel_mps2, B::kPositive, "m/s^2",
          "a_s: braking deceleration of equations (1) and (2)"),
      num("t1_s", &P::t1_s, B::kNonNegative, "s", "t1: deceleration time V(max) -> V(safe)"),
      num("t2_s", &P::t2_s, B::kNonNegative, "s", "t2: deceleration time V(safe) -> 0"),
      num("t3_s", &P::t3_s, B::kNonNegative, "s", "t3: detection and reaction time"),
      num("sensor_error_m", &P::sensor_error_m, B::kNonNegative, "m", "epsilon: sensor error"),
      num("side_factor", &P::side_factor, B::kAboveOne, "",
          "side threshold = side_factor * R * cos45 (the thesis asks for more than R*cos45)"),
      num("dynamic_factor", &P::dynamic_factor, B::kAtLeastOne, "",
          "threshold multiplier for robot and moving-obstacle hits (thesis: 2)"),
      num("k_n", &P::k_n, B::kPositive, "N", "force weight k of Table 3.1"),
      flag("sum_levels_2_3", &P::sum_levels_2_3,
           "1: levels 2 and 3 add (appendix code); 0: level 2 silences level 3 (text)"),
      num("damping_goal", &P::damping_goal, B::kDamping, "1/s",
          "linear damping while goal seeking"),
      num("damping_avoid", &P::damping_avoid, B::kDamping, "1/s", "linear damping while avoiding"),
      num("damping_turn", &P::damping_turn, B::kDamping, "1/s",
          "linear damping while turning on the spot"),
      num("very_close_m", &P::very_close_m, B::kNonNegative, "m",
          "hull clearance under which Very-Close vetoes motion towards the hit"),
      num("speed_gain", &P::speed_gain, B::kNonNegative, "1/s", "forward speed regulator gain"),
      num("max_force_n", &P::max_force_n, B::kPositive, "N", "cap on each force component"),
      num("align_tolerance_deg", &P::align_tolerance_deg, B::kAngle, "deg",
          "heading error under which goal seeking drives forward (thesis 1)"),
      num("goal_tolerance_m", &P::goal_tolerance_m, B::kNonNegative, "m",
          "brake and stop this close to the goal"),
      num("turn_kp", &P::turn_kp, B::kNonNegative, "1/s^2", "heading regulator stiffness"),
      num("turn_kd", &P::turn_kd, B::kNonNegative, "1/s", "heading regulator yaw-rate damping"),
      num("max_turn_force_n", &P::max_turn_force_n, B::kPositive, "N",
          "cap on the goal-seeking turn force"),
      num("thesis_k_n", &P::thesis_k_n, B::kPositive, "N",
          "thesis: force weight k of Table 3.1 (the appendix' 100 N scaled to 10 of its 80 kg)"),
      num("thesis_dynamic_factor", &P::thesis_dynamic_factor, B::kAtLeastOne, "",
          "thesis: threshold multiplier for robot and moving hits (1: the 2 of equations (1) and "
          "(2) is already the thesis' doubling for robots)"),
      num("thesis_angular_damping", &P::thesis_angular_damping, B::kNonNegative, "1/s",
          "thesis: yaw damping of the appendix' robot (3); while avoiding the controller adds "
          "the part the world's angular_damping lacks through its turn force"),
      num("drive_cone_deg", &P::drive_cone_deg, B::kAngle, "deg",
          "fleet: steer while driving when the heading error is inside this cone"),
      flag("keep_right", &P::keep_right,
           "fleet: turn right for robots and moving obstacles ahead (pass on their left)"),
      num("yield_angle_deg", &P::yield_angle_deg, B::kAngle, "deg",
          "fleet: keep-right aims this far right of the goal direction"),
      num("yield_hold_s", &P::yield_hold_s, B::kNonNegative, "s",
          "fleet: keep-right lasts this long after the robot or moving obstacle left the view"),
      num("dynamic_slow_factor", &P::dynamic_slow_factor, B::kPositive, "",
          "fleet: speed near robots and moving obstacles, as a fraction of V(safe)"),
      flag("dynamic_front_long", &P::dynamic_front_long,
           "fleet: the front ray reacts to robots and moving obstacles at the long threshold"),
      flag("front_turn_to_goal", &P::front_turn_to_goal,
           "fleet: a front-only hit turns towards the goal's side instead of always left"),
      num("stuck_time_s", &P::stuck_time_s, B::kPositive, "s",
          "fleet: avoiding without progress this long starts wall following"),
      num("progress_eps_m", &P::progress_eps_m, B::kPositive, "m",
          "fleet: improvement of the best goal distance that counts as progress"),
      num("follow_distance_m", &P::follow_distance_m, B::kPositive, "m",
          "fleet: wall following target distance, centre to wall"),
      num("follow_kp", &P::follow_kp, B::kNonNegative, "1/(m s)",
          "fleet: wall following yaw rate per metre of distance error"),
      num("leave_margin_m", &P::leave_margin_m, B::kNonNegative, "m",
          "fleet: leave the wall once this much closer to the goal than at entry"),
      num("follow_max_s", &P::follow_max_s, B::kPositive, "s",
          "fleet: give up one wall following episode after this long"),
      num("goal_behind_margin_m", &P::goal_behind_margin_m, B::kNonNegative, "m",
          "fleet: a static hit at the goal's distance minus this or beyond, along the goal "
          "direction, does not stand between robot and goal"),
      num("turn_room_m", &P::turn_room_m, B::kNonNegative, "m",
          "fleet: turning on the spot needs robot_radius_m plus this free ahead"),
      num("back_off_mps", &P::back_off_mps, B::kPositive, "m/s",
          "fleet: backing speed when there is no room to turn on the spot"),
      num("tight_turn_radps", &P::tight_turn_radps, B::kPositive, "rad/s",
          "fleet: yaw rate of a Backward Move while there is no room to turn"),
      num("guard_memory_s", &P::guard_memory_s, B::kPositive, "s",
          "fleet: static hit points are remembered this long for the hull guard"),
      num("guard_margin_m", &P::guard_margin_m, B::kNonNegative, "m",
          "fleet: no turn or forward push brings the hull this near a remembered hit"),
      num("guard_turn_rad", &P::guard_turn_rad, B::kPositive, "rad",
          "fleet: how far ahead the hull guard checks a turn"),
      flag("guard_escape", &P::guard_escape,
           "fleet: a turn on the spot the hull guard blocks or Very-Close vetoes drives forward or back, whichever frees it sooner (0: the guard backs off, Very-Close stands)"),
      flag("moving_avoid", &P::moving_avoid,
           "fleet: moving obstacles are yielded to, backed off from and their lane cleared, "
           "using the change of range between ticks"),
      num("approach_eps_mps", &P::approach_eps_mps, B::kNonNegative, "m/s",
          "fleet: a moving obstacle whose own radial speed exceeds this approaches"),
      num("yield_time_s", &P::yield_time_s, B::kPositive, "s",
          "fleet: wait while a moving obstacle ahead would reach the robot this soon"),
      num("moving_danger_m", &P::moving_danger_m, B::kNonNegative, "m",
          "fleet: back off from an approaching moving obstacle ahead this near (from the hull)"),
      num("moving_back_off_mps", &P::moving_back_off_mps, B::kPositive, "m/s",
          "fleet: speed of that back-off"),
      num("side_threat_time_s", &P::side_threat_time_s, B::kPositive, "s",
          "fleet: a moving obstacle reaching a side this soon makes the robot leave its lane"),
      num("wait_hold_s", &P::wait_hold_s, B::kNonNegative, "s",
          "fleet: keep waiting this long after the moving obstacle ahead left the rays"),
      num("side_hold_s", &P::side_hold_s, B::kNonNegative, "s",
          "fleet: keep leaving a moving obstacle's lane this long after a side ray lost it"),
      num("moving_wait_max_s", &P::moving_wait_max_s, B::kPositive, "s",
          "fleet: after waiting this long for moving obstacles, treat them as obstacles"),
      flag("track_moving", &P::track_moving,
           "fleet: with the neighbour sensor's moving bodies (sensors.neighbours.moving), drive the speed "
           "profile along the heading that keeps clear of their tracks instead of the rays' moving-obstacle layer"),
      num("track_horizon_s", &P::track_horizon_s, B::kPositive, "s",
          "fleet: how far ahead the tracked bodies' paths are followed"),
      num("track_margin_m", &P::track_margin_m, B::kNonNegative, "m",
          "fleet: kept between the hull and a tracked body's disc"),
      num("track_reverse_mps", &P::track_reverse_mps, B::kNonNegative, "m/s",
          "fleet: fastest reverse of that profile"),
      num("track_turn_gap_m", &P::track_turn_gap_m, B::kNonNegative, "m",
          "fleet: no turning while a tracked body is this near the hull"),
      flag("neighbour_orca", &P::neighbour_orca,
           "fleet: with the neighbour sensor's robots near, ORCA's half-planes choose the velocity"),
      num("neighbour_orca_range_m", &P::neighbour_orca_range_m, B::kPositive, "m",
          "fleet: robots this near count for neighbour_orca"),
      num("neighbour_orca_open_m", &P::neighbour_orca_open_m, B::kPositive, "m",
          "fleet: neighbour_orca only with no static hit this near on any ray (in the open)"),
      flag("plan", &P::plan, "fleet: map the static hits and follow shortest ways on the map"),
      num("plan_cell_m", &P::plan_cell_m, B::kPositive, "m", "fleet: map cell size"),
      num("plan_clearance_m", &P::plan_clearance_m, B::kPositive, "m",
          "fleet: ways nearer static hits than this are a last resort"),
      num("plan_min_clearance_m", &P::plan_min_clearance_m, B::kPositive, "m",
          "fleet: no way passes nearer a static hit (robot centre to cell)"),
      num("plan_soft_m", &P::plan_soft_m, B::kPositive, "m",
          "fleet: ways this near static hits cost more"),
      num("plan_near_cost", &P::plan_near_cost, B::kNonNegative, "",
          "fleet: extra cost per metre of way near static hits"),
      num("plan_lookahead_m", &P::plan_lookahead_m, B::kPositive, "m",
          "fleet: steer for the way's point this far ahead"),
      flag("plan_in_sight", &P::plan_in_sight,
           "fleet: steer for a nearer point of the way where the line to plan_lookahead_m's would cut a bend's corner"),
      num("plan_replan_s", &P::plan_replan_s, B::kPositive, "s",
          "fleet: plan again at least this often while the map changes"),
      num("plan_emergency_m", &P::plan_emergency_m, B::kNonNegative, "m",
          "fleet: on a way, static hits count for Table 3.1 only this near the hull"),
      num("plan_stuck_s", &P::plan_stuck_s, B::kPositive, "s",
          "fleet: no progress on a way this long marks what is ahead blocked"),
      num("lane_offset_m", &P::lane_offset_m, B::kNonNegative, "m",
          "fleet: keep right, shift this far right of the way for robots ahead"),
      flag("side_pass", &P::side_pass,
           "fleet: robots only on the side rays for side_pass_after_s: seek on, no turn towards them (not Follow-Wall)"),
      num("side_pass_after_s", &P::side_pass_after_s, B::kNonNegative, "s",
          "fleet: Follow-Wall along robots beside lasts at most this long before side_pass"),
      flag("diagonal_pass", &P::diagonal_pass,
           "fleet: a robot held on one short diagonal for diagonal_pass_after_s: turn away, pass it on the other side"),
      num("diagonal_pass_after_s", &P::diagonal_pass_after_s, B::kNonNegative, "s",
          "fleet: time a robot must be seen on one short diagonal before diagonal_pass"),
      flag("knot_break", &P::knot_break,
           "fleet: stalled on a way among robots, draw: stand still (yield) or go on with robots at single thresholds"),
      num("knot_go_s", &P::knot_go_s, B::kPositive, "s",
          "fleet: how long a robot that drew go counts robots at the single thresholds"),
      num("knot_yield_s", &P::knot_yield_s, B::kPositive, "s",
          "fleet: a robot that drew yield stands 0.5 to 1.5 times this long"),
      num("knot_seed", &P::knot_seed, B::kNonNegative, "",
          "fleet: the knot draws' stream (fleet-agent sets the robot id unless given)"),
      flag("parked_guess", &P::parked_guess,
           "fleet: stalled among robots after three stalls in a row, file them on the map as guesses (away from walls)"),
      num("parked_forget_s", &P::parked_forget_s, B::kPositive, "s",
          "fleet: the map forgets those guesses (and every other) this long after"),
      flag("edge_past", &P::edge_past,
           "fleet: on a way, edge past a corner on one short diagonal instead of backing off"),
      flag("map_turn_guard", &P::map_turn_guard,
           "fleet: on a way, check turns on the spot against every hit the map holds"),
      num("map_guard_margin_m", &P::map_guard_margin_m, B::kNonNegative, "m",
          "fleet: on a way, no turn brings the hull this near a hit on the map"),
      num("lane_hold_s", &P::lane_hold_s, B::kPositive, "s",
          "fleet: keep right until this long after the last robot in view"),
      flag("way_arcs", &P::way_arcs,
           "fleet: follow a way with footprint-checked arcs (0: Table 3.1 towards the way's point)"),
      num("arc_max_turn_radps", &P::arc_max_turn_radps, B::kPositive, "rad/s",
          "fleet: the arcs that follow a way turn at most this fast"),
      num("arc_margin_m", &P::arc_margin_m, B::kNonNegative, "m",
          "fleet: arcs keep the footprint this far from known obstacle points"),
      num("arc_reach_m", &P::arc_reach_m, B::kPositive, "m",
          "fleet: obstacle points this near the robot are checked by the arcs"),
      num("orca_time_horizon_s", &P::orca_time_horizon_s, B::kPositive, "s",
          "orca: tau, robot collisions within this time are avoided"),
      num("orca_v_pref_mps", &P::orca_v_pref_mps, B::kPositive, "m/s",
          "orca: preferred speed towards the goal (the chosen speed stays <= v_max_mps)"),
      num("orca_safety_margin_m", &P::orca_safety_margin_m, B::kNonNegative, "m",
          "orca: added to robot_radius_m plus the neighbour's radius"),
      num("orca_neighbour_range_m", &P::orca_neighbour_range_m, B::kPositive, "m",
          "orca: reported neighbours farther than this are ignored"),
      num("orca_max_neighbours", &P::orca_max_neighbours, B::kAtLeastOne, "",
          "orca: only the nearest this many neighbours count (whole number)"),
      num("orca_ray_margin_m", &P::orca_ray_margin_m, B::kNonNegative, "m",
          "orca: the velocity towards a ray hit must brake at brake_decel_mps2 this far from the "
          "robot's disc (robot_radius_m)"),
      num("orca_reverse_mps", &P::orca_reverse_mps, B::kNonNegative, "m/s",
          "orca: fastest reverse when the chosen velocity points backwards"),
      num("orca_slide_hold_s", &P::orca_slide_hold_s, B::kNonNegative, "s",
          "orca: stalled by the rays, slide along the obstacle until no ray cap binds for this "
          "long"),
      num("bug2_hit_clearance_m", &P::bug2_hit_clearance_m, B::kPositive, "m",
          "bug2: a hit point is where a hit comes this near the front face"),
      num("bug2_follow_distance_m", &P::bug2_follow_distance_m, B::kPositive, "m",
          "bug2: boundary following keeps the nearest hit point this far from the centre "
          "(> robot_radius_m)"),
      num("bug2_follow_speed_mps", &P::bug2_follow_speed_mps, B::kPositive, "m/s",
          "bug2: speed along the boundary"),
      num("bug2_follow_gain", &P::bug2_follow_gain, B::kNonNegative, "rad/m",
          "bug2: heading correction per metre of boundary distance error"),
      num("bug2_mline_tolerance_m", &P::bug2_mline_tolerance_m, B::kPositive, "m",
          "bug2: the robot is on the m-line this near the start-goal segment"),
      num("bug2_leave_margin_m", &P::bug2_leave_margin_m, B::kNonNegative, "m",
          "bug2: leave the boundary only this much closer to the goal than the hit point"),
      num("bug2_return_radius_m", &P::bug2_return_radius_m, B::kPositive, "m",
          "bug2: back this near the hit point without leaving: the goal is unreachable"),
      num("bug2_memory_s", &P::bug2_memory_s, B::kPositive, "s",
          "bug2: static hit points are remembered this long (the rays' blind sectors)"),
      flag("bug2_wall_on_left", &P::bug2_wall_on_left,
           "bug2: 0 turns left at a hit (boundary on the right), 1 turns right"),
      num("dwa_heading_weight", &P::dwa_heading_weight, B::kNonNegative, "",
          "dwa: alpha, weight of heading() in G"),
      num("dwa_clearance_weight", &P::dwa_clearance_weight, B::kNonNegative, "",
          "dwa: beta, weight of dist() in G"),
      num("dwa_velocity_weight", &P::dwa_velocity_weight, B::kNonNegative, "",
          "dwa: gamma, weight of velocity() in G"),
      num("dwa_max_yaw_rate_radps", &P::dwa_max_yaw_rate_radps, B::kPositive, "rad/s",
          "dwa: largest |w| of the velocity space"),
      num("dwa_window_s", &P::dwa_window_s, B::kPositive, "s",
          "dwa: the dynamic window holds the velocities reachable in this time at the force "
          "limits"),
      num("dwa_v_samples", &P::dwa_v_samples, B::kPositive, "",
          "dwa: samples over v in the window (an integer >= 2)"),
      num("dwa_w_samples", &P::dwa_w_samples, B::kPositive, "",
          "dwa: samples over w in the window (an integer >= 2)"),
      num("dwa_horizon_s", &P::dwa_horizon_s, B::kPositive, "s",
          "dwa: each (v, w) arc is predicted this far ahead"),
      num("dwa_max_clearance_m", &P::dwa_max_clearance_m, B::kPositive, "m",
          "dwa: dist() is capped at this arc length and divided by it"),
      num("dwa_safety_margin_m", &P::dwa_safety_margin_m, B::kNonNegative, "m",
          "dwa: the hull is grown by this for the collision check along an arc"),
      num("dwa_memory_s", &P::dwa_memory_s, B::kPositive, "s",
          "dwa: static hit points are remembered this long (the rays' blind sectors)"),
      num("dwa_speed_gain", &P::dwa_speed_gain, B::kNonNegative, "1/s",
          "dwa: gain of the speed regulator that realizes the chosen v"),
      num("dwa_stuck_time_s", &P::dwa_stuck_time_s, B::kPositive, "s",
          "dwa: no progress to the goal this long starts a bug2 boundary-following escape"),
  };
  return table;
}

const Spec& find_spec(const std::string& name) {
  for (const Spec& spec : specs()) {
    if (name == spec.name) return spec;
  }
  throw std::invalid_argument("unknown controller parameter '" + name +
                              "' (see fleet-agent --help)");
}

std::string format(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

[[noreturn]] void reject(const Spec& spec, const std::string& rule, double value) {
  throw std::invalid_argument("controller parameter '" + std::string(spec.name) + "' must be " +
                              rule + ", got " + format(value));
}

void check_bound(const Spec& spec, double value) {
  if (!std::isfinite(value)) reject(spec, "a finite number", value);
  switch (spec.bound) {
    case Bound::kPositive:
      if (!(value > 0.0)) reject(spec, "> 0", value);
      break;
    case Bound::kNonNegative:
      if (!(value >= 0.0)) reject(spec, ">= 0", value);
      break;
    case Bound::kAtLeastOne:
      if (!(value >= 1.0)) reject(spec, ">= 1", value);
      break;
    case Bound::kAboveOne:
      if (!(value > 1.0)) reject(spec, "> 1", value);
      break;
    case Bound::kFlag:
      if (value != 0.0 && value != 1.0) reject(spec, "0 or 1", value);
      break;
    case Bound::kDamping:
      if (!(value >= 0.0 && value <= 20.0)) reject(spec, "in [0, 20] (the world's clamp)", value);
      break;
    case Bound::kAngle:
      if (!(value > 0.0 && value < 180.0)) reject(spec, "in (0, 180)", value);
      break;
  }
}

double read(const ControllerParams& params, const Spec& spec) {
  if (spec.number) return params.*spec.number;
  return params.*spec.flag ? 1.0 : 0.0;
}

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

}  // namespace

const std::vector<ParamInfo>& param_table() {
  static const std::vector<ParamInfo> table = [] {
    const ControllerParams defaults{};
    std::vector<ParamInfo> rows;
    for (const Spec& spec : specs()) {
      rows.push_back(ParamInfo{spec.name, read(defaults, spec), spec.unit, spec.help});
    }
    return rows;
  }();
  return table;
}

void set_param(ControllerParams& params, const std::string& name, double value) {
  const Spec& spec = find_spec(name);
  check_bound(spec, value);
  if (spec.number) {
    params.*spec.number = value;
  } else {
    params.*spec.flag = value == 1.0;
  }
}

double get_param(const ControllerParams& params, const std::string& name) {
  return read(params, find_spec(name));
}

void validate_params(const ControllerParams& params) {
  for (const Spec& spec : specs()) check_bound(spec, read(params, spec));
  require(params.v_safe_mps < params.v_max_mps,
          "controller parameter 'v_safe_mps' must be < v_max_mps (" + format(params.v_max_mps) +
              "), got " + format(params.v_safe_mps));
  require(params.robot_radius_m >= params.robot_half_extent_m,
          "controller parameter 'robot_radius_m' must be >= robot_half_extent_m (" +
              format(params.robot_half_extent_m) + "), got " + format(params.robot_radius_m));
  compute_thresholds(params);  // throws when (1) and (2) give unusable thresholds
}

}  // namespace fleet::agent
