// Every tunable of the thesis and fleet controllers, with its default, and a
// by-name table for `fleet-agent --help` and `--param name=value`.
#pragma once

#include <string>
#include <vector>

namespace fleet::agent {

struct ControllerParams {
  // Robot model: the world's box robot (half-extents 1 m, 10 kg).
  double mass_kg{10.0};
  double yaw_inertia_kgm2{10.0 * (4.0 + 4.0) / 12.0};
  double lever_arm_m{1.0};          // turn force acts this far ahead of the centre
  double angular_damping{1.5};      // [1/s] the world's fixed yaw damping
  double robot_half_extent_m{1.0};  // centre to hull along x or y
  double robot_radius_m{1.41421356237};  // r of equation (1): centre to the farthest hull point
  double control_dt_s{1.0 / 60.0};       // time per step() call

  // Threshold inputs of equations (1) and (2).
  double v_max_mps{2.0};
  double v_safe_mps{1.2};
  double brake_decel_mps2{2.0};  // a_s
  double t1_s{0.4};              // V(max) -> V(safe) at a_s
  double t2_s{0.6};              // V(safe) -> 0 at a_s
  double t3_s{0.1};              // detection and reaction
  double sensor_error_m{0.1};    // epsilon
  double side_factor{1.25};      // side threshold = side_factor * R * cos45, must be > 1
  double dynamic_factor{2.0};    // threshold multiplier for robot and moving hits

  // Obstacle avoidance (Table 3.1) and speed regulation.
  double k_n{20.0};            // weight k of Table 3.1
  bool sum_levels_2_3{false};  // true: the appendix code (levels 2 and 3 add)
  double damping_goal{1.0};    // [1/s] while driving to the goal
  double damping_avoid{5.0};   // [1/s] while avoiding
  double damping_turn{5.0};    // [1/s] while turning on the spot
  double very_close_m{0.25};   // hull clearance under which Very-Close vetoes motion
  double speed_gain{2.0};      // [1/s] forward speed regulator
  double max_force_n{400.0};   // cap on each force component (the world's clamp)

  // Goal seeking.
  double align_tolerance_deg{1.0};
  double goal_tolerance_m{0.5};   // brake and stop this close to the goal
  double turn_kp{16.0};           // [1/s^2] heading regulator
  double turn_kd{8.0};            // [1/s]
  double max_turn_force_n{40.0};  // cap on the goal-seeking turn force

  // Thesis controller only: the appendix' values where the shared ones above differ.
  double thesis_k_n{12.5};              // k of Table 3.1: the appendix' 100 N x 10 kg / 80 kg
  double thesis_dynamic_factor{1.0};    // (1) and (2) already carry the 2 for robots
  double thesis_angular_damping{3.0};   // [1/s] the appendix' dynamic bodies; the thesis
                                        // controller adds what angular_damping lacks

  // Fleet controller only.
  double drive_cone_deg{30.0};      // steer while driving inside this heading error
  bool keep_right{true};            // pass robots and moving obstacles on their left
  double yield_angle_deg{80.0};     // keep-right: aim this far right of the goal
  double yield_hold_s{1.5};         // keep-right lasts this long after the last sighting
  double dynamic_slow_factor{0.5};  // speed near robots / moving hits, fraction of V(safe)
  bool dynamic_front_long{true};    // the front ray sees dynamic hits at the long threshold
  bool front_turn_to_goal{true};    // a front-only hit turns towards the goal side
  double stuck_time_s{4.0};         // no progress this long while avoiding: follow the wall
  double progress_eps_m{0.5};       // progress = best goal distance improved by this much
  double follow_distance_m{2.5};    // wall following: target centre-to-wall distance
  double follow_kp{1.0};            // [1/(m s)] yaw rate per metre of wall distance error
  double leave_margin_m{1.0};       // leave the wall when this much closer than at entry
  double follow_max_s{60.0};        // give up wall following after this long
  double goal_behind_margin_m{0.5};  // static hits this near the goal's distance or beyond
                                     // it along the goal direction do not block the goal
  double turn_room_m{0.3};           // turn on the spot only with this much more than
                                     // robot_radius_m free ahead; back off first otherwise
  double back_off_mps{0.3};          // speed of that back-off
  double tight_turn_radps{0.3};      // yaw rate of a Backward Move without that room
  double guard_memory_s{2.0};        // static hit points are remembered this long
  double guard_margin_m{0.2};        // no turn or push that brings the hull this near one
  double guard_turn_rad{0.3};        // how far ahead a turn is checked
  bool guard_escape{true};           // a turn on the spot the hull guard or Very-Close stops drives forward or back, whichever frees it sooner
  bool moving_avoid{true};           // moving obstacles: yield, back off, clear their lane
  double approach_eps_mps{0.15};     // an obstacle's own radial speed above this approaches
  double yield_time_s{5.0};          // wait while an obstacle ahead reaches the path this soon
  double moving_danger_m{1.2};       // back off from an approaching one ahead this near (hull)
  double moving_back_off_mps{0.8};   // speed of that back-off
  double side_threat_time_s{4.5};    // one approaching a side this soon: leave its lane
  double wait_hold_s{0.5};           // keep waiting this long after the last sighting
  double side_hold_s{1.5};           // keep leaving the lane this long after the last sighting
  double moving_wait_max_s{8.0};     // after waiting this long, moving hits count as obstacles
  // Fleet, with the neighbour sensor's tracked moving bodies: a speed profile
  // that keeps clear of their tracks instead of the rays' moving-obstacle
  // layer (off: on the crowd it touched less and arrived less, docs/controller.md).
  bool track_moving{false};
  double track_horizon_s{4.0};       // how far ahead their tracks are followed
  double track_margin_m{0.3};        // kept between the hull and a tracked body's disc
  double track_reverse_mps{0.5};     // fastest reverse the profile may take
  double track_turn_gap_m{0.8};      // no turning with a tracked body this near the hull
  bool neighbour_orca{true};         // with the beacons' robots near (in the open), ORCA's half-planes decide
  double neighbour_orca_range_m{8.0};  // robots this near count
  double neighbour_orca_open_m{6.0};   // only with no static hit this near on any ray
  // Fleet: a map of the static hits seen so far and a shortest way on it (obstacle_map.h).
  bool plan{true};                   // plan ways on the map; 0: the reactive fleet controller alone
  double plan_cell_m{0.3};           // map cell size
  double plan_clearance_m{1.3};      // ways this near (centre to cell) a static hit are a last resort
  double plan_min_clearance_m{1.0};  // no way passes nearer than this
  double plan_soft_m{2.6};           // ways this near a static hit cost more ...
  double plan_near_cost{2.0};        // ... by this factor per metre
  double plan_lookahead_m{3.0};      // steer for the way's point this far ahead
  bool plan_in_sight{true};          // ... or nearer, where the line to it would cut a bend's corner
  double plan_replan_s{0.5};         // plan again at least this often while the map changes
  double plan_emergency_m{0.6};      // on a way, static hits count for Table 3.1 only this near the hull
  double plan_stuck_s{6.0};          // no progress on the way this long: what is ahead counts as blocked
  double lane_offset_m{1.6};         // keep right: shift this far right of the way for robots ahead
  double lane_hold_s{3.0};
  bool side_pass{true};              // robots only on the side rays this long: seek on, turning away from them only ...
  double side_pass_after_s{3.0};     // ... instead of Table 3.1's Follow-Wall along them
  bool diagonal_pass{true};          // a robot held on one short diagonal this long: turn away and pass it ...
  double diagonal_pass_after_s{2.0}; // ... instead of Backward Move and goal seeking taking turns at its threshold
  bool knot_break{true};             // stalled among robots: draw to stand aside or to go on at single thresholds ...
  double knot_go_s{8.0};             // ... how long a robot that drew "go" counts robots at the thesis' single thresholds
  double knot_yield_s{4.0};          // ... a robot that drew "yield" stands 0.5-1.5 times this long
  double knot_seed{0.0};             // ... the draws' stream; fleet-agent sets the robot id unless it is given
  bool parked_guess{true};           // a stall among robots after three in a row files them on the map as guesses ...
  double parked_forget_s{30.0};      // ... forgotten (with every guess) this long after
  bool edge_past{false};             // on a way, a corner on one short diagonal: edge past it, no Backward Move
  bool map_turn_guard{false};        // on a way, turns on the spot are checked against the map's hits
  double map_guard_margin_m{0.2};    // ... with this margin: no turn on the spot brings the hull this near a hit on the map
  bool way_arcs{false};              // follow a way with footprint-checked arcs; 0: the rules towards its point
  double arc_max_turn_radps{1.2};    // the fan of arcs that follows a way turns at most this fast
  double arc_margin_m{0.1};          // an arc keeps the footprint this far from known obstacle points
  double arc_reach_m{6.0};           // obstacle points this near the robot are checked

  // ORCA controller only (orca_controller.h).
  double orca_time_horizon_s{3.0};      // tau: avoid robot collisions this far ahead
  double orca_v_pref_mps{1.5};          // preferred speed towards the goal
  double orca_safety_margin_m{0.5};     // added to the two discs' radii
  double orca_neighbour_range_m{15.0};  // neighbours farther than this are ignored
  double orca_max_neighbours{10.0};     // the nearest this many count
  double orca_ray_margin_m{0.3};        // ray caps brake this far from the disc
  double orca_reverse_mps{0.3};         // fastest reverse
  double orca_slide_hold_s{2.0};        // keep sliding along an obstacle this long after

  // Bug2 baseline (Lumelsky and Stepanov 1987), see bug2_controller.h.
  double bug2_hit_clearance_m{1.2};    // hull clearance ahead that makes a hit point
  double bug2_follow_distance_m{1.8};  // boundary following: centre to nearest hit point
  double bug2_follow_speed_mps{1.5};   // speed along the boundary
  double bug2_follow_gain{1.0};        // [rad/m] heading correction per metre of distance error
  double bug2_mline_tolerance_m{0.3};  // on the m-line: this near the start-goal segment
  double bug2_leave_margin_m{0.5};     // leave only this much closer to the goal than the hit point
  double bug2_return_radius_m{1.0};    // back this near the hit point: the goal is unreachable
  double bug2_memory_s{4.0};           // static hit points remembered this long
  bool bug2_wall_on_left{false};       // false: turn left at a hit and keep the boundary on the right

  // DWA baseline (Fox, Burgard and Thrun 1997), see dwa_controller.h.
  double dwa_heading_weight{2.0};      // alpha
  double dwa_clearance_weight{0.2};    // beta
  double dwa_velocity_weight{0.2};     // gamma
  double dwa_max_yaw_rate_radps{1.0};  // velocity space |w| limit
  double dwa_window_s{1.0 / 60.0};     // the window: velocities reachable in this time
  double dwa_v_samples{11.0};          // samples over v in the window (>= 2)
  double dwa_w_samples{21.0};          // samples over w in the window (>= 2)
  double dwa_horizon_s{2.0};           // arcs are predicted this far ahead
  double dwa_max_clearance_m{4.0};     // dist() is capped (and normalized) at this arc length
  double dwa_safety_margin_m{0.3};     // the hull is grown by this for the collision check
  double dwa_memory_s{1.0};            // static hit points remembered this long (blind sectors)
  double dwa_speed_gain{6.0};          // [1/s] regulator gain realizing the chosen v
  double dwa_stuck_time_s{4.0};        // no progress this long: escape with bug2 boundary following
};

struct ParamInfo {
  std::string name;
  double default_value;
  std::string unit;
  std::string help;
};

// Every parameter, in declaration order; flags have the values 0 and 1.
const std::vector<ParamInfo>& param_table();

// Sets one parameter by name; throws std::invalid_argument for an unknown name
// or a value outside the parameter's range.
void set_param(ControllerParams& params, const std::string& name, double value);

// Reads one parameter by name (flags give 0 or 1); throws like set_param.
double get_param(const ControllerParams& params, const std::string& name);

// Checks the parameters together (ranges and relations such as V(safe) <
// V(max)); throws std::invalid_argument naming the offending parameter.
void validate_params(const ControllerParams& params);

}  // namespace fleet::agent
