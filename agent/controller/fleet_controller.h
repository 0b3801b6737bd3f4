// The improved controller (`--controller fleet`): the thesis' Table 3.1 and
// thresholds, plus
//  - goal seeking that steers while driving and slows down on arrival;
//  - keep-right for robots and moving obstacles ahead (the front ray sees
//    them at the long threshold), slower speed near them;
//  - a front-only static hit turns towards the goal's side;
//  - moving obstacles: the change of range between ticks tells an approaching
//    one from a receding one; wait for one crossing ahead, back off from one
//    approaching ahead, leave the lane of one approaching a side;
//  - a hull guard: remembered static hits veto turns and pushes into them;
//  - a map of every static hit seen (obstacle_map.h) and a shortest way on it
//    to the goal, unknown space counted free: the robot steers for a point
//    plan_lookahead_m along the way, re-plans when a newly seen obstacle
//    blocks it, and so leaves rooms, pockets and U shapes by the way it has
//    not yet seen closed. On a way, static hits count for Table 3.1 only when
//    they come within plan_emergency_m of the hull; robots ahead shift the
//    robot right of the way (keep right, lane_offset_m);
//  - robots that hold each other up on their ways (a knot): at a stall each
//    draws from its own stream (knot_seed) to stand for a while or to go on
//    with robots at the thesis' single thresholds (knot_break); after three
//    stalls in a row the robots in view, away from walls, go on the map as
//    guesses for a while (parked_guess: a robot parked at its goal on the way);
//  - without a way (outside the map, or every way seen closed), escape from
//    traps: avoiding without progress for stuck_time_s starts a bug-style wall
//    following that remembers the goal distance at entry and leaves only once
//    it is leave_margin_m closer with the goal way clear.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "agent/controller/controller.h"
#include "agent/controller/hull_guard.h"
#include "agent/controller/obstacle_map.h"
#include "agent/controller/range_rate.h"

namespace fleet::agent {

enum class FleetMode { kSeek, kFollow };

// What the moving-obstacle layer decided this tick.
enum class MovingAction { kNone, kWait, kBackOff, kClearLane };

// The knot breaker's draw for a robot stalled among robots (knot_break).
enum class KnotRole { kNone, kYield, kGo };

// The n-th draw of stream `seed`, uniform in [0, 1): the same for the same pair.
double knot_draw(double seed, int64_t n);

class FleetController : public Controller {
 public:
  explicit FleetController(const ControllerParams& params);
  Command step(const Observation& observation) override;
  std::string name() const override { return "fleet"; }

  // For tests and logs.
  FleetMode mode() const { return mode_; }
  int follow_side() const { return follow_side_; }  // +1: wall on the left, -1: on the right
  MovingAction moving_action() const { return moving_action_; }
  bool on_way() const { return on_way_; }
  KnotRole knot_role() const { return knot_role_; }
  const std::vector<Eigen::Vector2d>& way() const { return path_; }
  const ObstacleMap* map() const { return map_.get(); }

 private:
  void track_progress(double distance_m, uint32_t static_mask);
  void maybe_start_following(const Observation& observation, double distance_m,
                             uint32_t static_mask);
  void maybe_stop_following(const Observation& observation, double distance_m, uint32_t mask);
  Command seek(const Observation& observation, uint32_t mask, uint32_t dynamic);
  Command follow_wall(const Observation& observation) const;
  Command squeeze_through(const Observation& observation) const;
  Command pass_alongside(const Observation& observation, uint32_t mask) const;
  // Counts how long a robot has been on one short diagonal (diagonal_pass).
  void track_diagonal_robot(uint32_t mask, uint32_t dynamic);
  // A robot has been on one short diagonal for diagonal_pass_after_s (diagonal_pass).
  bool diagonal_passing() const;
  Command pass_diagonal_robot(const Observation& observation, uint32_t mask) const;
  bool dynamic_ahead(const Observation& observation) const;
  // A turn on the spot Very-Close vetoed: drive forward or back to where it is free.
  void escape_vetoed_turn(const Observation& observation, int direction, Command& command) const;
  bool goal_way_clear(const Observation& observation, uint32_t mask) const;
  void reset_progress(double distance_m);
  // Stalled among robots: draw to yield (stand) or to go (robots at single thresholds).
  void draw_knot_role();
  // Files the robots the rays see near as guesses on the map (parked_guess).
  void guess_parked_robots(const Observation& observation);
  MovingAction assess_moving(const Observation& observation) const;
  std::optional<Command> respond_to_moving(const Observation& observation, uint32_t mask);
  // With tracked moving bodies: the command's speed changed to the first of a
  // profile along the heading that keeps clear of them (speed_profile.h).
  void keep_clear_of_tracks(const Observation& observation, uint32_t mask, Command& command);
  // With the beacons' robots near: ORCA's half-planes towards the way's point (none when none is near).
  std::optional<Command> avoid_robots(const Observation& observation) const;
  // Updates the map and the way; true when the robot follows a way (guided_ then
  // holds the observation with the way's point as its goal).
  bool update_way(const Observation& observation);
  void replan(const Observation& observation);
  uint32_t way_mask(const Observation& observation, uint32_t mask, uint32_t dynamic) const;
  // The arc (way_arcs.h) towards the way's point; none when every arc is blocked.
  // The rays' masks of this tick before the moving-obstacle layer takes its hits out.
  struct RayMasks {
    uint32_t active;   // under their thresholds, hits behind the goal left out
    uint32_t dynamic;  // of those, robots and moving obstacles
  };
  std::optional<Command> follow_way(const Observation& observation, const Observation& guided, const RayMasks& rays,
                                    uint32_t dynamic);
  void collect_arc_points(const Observation& observation);
  Eigen::Vector2d lane_shift(const Eigen::Vector2d& carrot_m, const Observation& observation) const;
  double way_remaining_m(const Eigen::Vector2d& position_m) const;
  // The point to steer for on the way (plan_lookahead_m, plan_in_sight); advances path_index_.
  Eigen::Vector2d way_point_ahead(const Eigen::Vector2d& position_m);

  ControllerParams params_;
  Thresholds thresholds_;
  Thresholds single_thresholds_;  // robots and moving hits at the static thresholds (knot role kGo)
  FleetMode mode_{FleetMode::kSeek};
  double best_distance_m_{-1.0};  // best goal distance since the last reset; < 0: none yet
  int64_t ticks_without_progress_{0};
  bool avoided_since_progress_{false};
  int follow_side_{1};
  int next_side_{0};  // side the next episode must take; 0: choose by openness
  double entry_distance_m_{0.0};
  int64_t follow_ticks_{0};
  int64_t yield_ticks_left_{0};  // keep-right stays on this many more ticks
  int64_t beside_ticks_{0};      // ticks in a row with robots on the side rays and nothing else
  int diagonal_side_{0};         // a robot held on this side's short diagonal: -1 right, +1 left, 0 none
  int64_t diagonal_ticks_{0};    // ticks it was on that short diagonal
  int64_t diagonal_gap_ticks_{0};  // ticks since a robot was last on that side's rays
  RangeRateTracker tracker_;
  HitMemory memory_;
  HitMemory robot_memory_;  // the last second's robot hits: the hull guard's too while the knot role is kGo
  MovingAction moving_action_{MovingAction::kNone};
  int64_t clear_ticks_left_{0};  // keep leaving a lane this many more ticks
  int64_t wait_hold_left_{0};    // keep waiting this many more ticks
  int64_t behind_ticks_left_{0};  // a moving obstacle may be behind for this many ticks
  int64_t wait_ticks_{0};  // consecutive ticks spent waiting for moving obstacles
  bool tracks_seen_{false};  // the neighbour sensor has reported a moving body: its tracks decide
  // The way (plan_*): the map, the way's cell centres, where the robot is on it.
  std::unique_ptr<ObstacleMap> map_;
  std::vector<Eigen::Vector2d> path_;
  std::vector<double> path_length_to_;  // way length from its start to each point
  size_t path_index_{0};
  bool map_changed_{false};
  bool on_way_{false};
  int64_t replan_ticks_left_{0};
  int64_t retry_ticks_left_{0};  // no way found: try again after this many ticks
  double way_best_remaining_m_{-1.0};
  int64_t way_stall_ticks_{0};
  int stalls_{0};                // stalls without progress in between
  int64_t lane_ticks_left_{0};   // keep right of the way this many more ticks
  KnotRole knot_role_{KnotRole::kNone};
  int64_t knot_ticks_left_{0};   // the knot role lasts this many more ticks
  int64_t knot_draws_{0};        // draws made: the index of the next in the stream
  int64_t parked_ticks_left_{0}; // guesses of parked robots are forgotten after this many more ticks
  Observation guided_;
  std::vector<Eigen::Vector2d> map_points_;  // scratch: the map's hits near the robot
  std::vector<Eigen::Vector2d> arc_points_;  // scratch: obstacle points in the robot frame
  std::vector<Eigen::Vector2d> guard_points_;  // scratch: the hull guard's remembered hits, robot frame
};

// Fleet goal seeking: on-the-spot turn outside drive_cone_deg, else steer
// while driving; speed limited so it can brake at a_s before the goal.
Command fleet_goal_seeking(const ControllerParams& params, const Observation& observation);

}  // namespace fleet::agent
