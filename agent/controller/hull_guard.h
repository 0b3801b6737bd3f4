// A short memory of where the rays hit static things (or robots), and a guard
// that keeps the square hull from being turned or pushed into them. Seven rays leave
// blind sectors of 45 deg: a cube's corner between the front ray and a
// diagonal is invisible now but was seen a moment ago by a sweeping ray.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <vector>

#include "agent/controller/controller_params.h"
#include "agent/controller/observation.h"

namespace fleet::agent {

class HitMemory {
 public:
  // Keeps the hit points of the last keep_ticks observations (>= 1), of hits
  // of `kind` (static by default; the fleet's knot breaker keeps robots too).
  explicit HitMemory(int64_t keep_ticks, HitKind kind = HitKind::kStatic);

  // Adds this observation's hits of the kind (world frame) and forgets old ones.
  void update(const Observation& observation);
  // The remembered points in the robot frame of `observation` (x forward, y left).
  std::vector<Eigen::Vector2d> local_points(const Observation& observation) const;
  // The same, appended to `out` (a caller's scratch: no allocation per tick).
  void append_local_points(const Observation& observation, std::vector<Eigen::Vector2d>& out) const;
  size_t size() const { return points_.size(); }

 private:
  struct Stamped {
    Eigen::Vector2d world_m;
    int64_t tick;
  };
  int64_t keep_ticks_;
  HitKind kind_;
  int64_t tick_{0};
  std::deque<Stamped> points_;
};

// True when a point lies ahead of the front face, within margin_m of it and
// inside the robot's width (plus the margin).
bool forward_blocked(const std::vector<Eigen::Vector2d>& points, double half_extent_m,
                     double margin_m);

// True when a point lies behind the rear face, within margin_m of it (a corner
// the robot saw as it passed; nothing looks backwards).
bool backward_blocked(const std::vector<Eigen::Vector2d>& points, double half_extent_m,
                      double margin_m);

// True when turning by up to look_ahead_rad in `direction` (+1 left, -1 right)
// brings the hull within margin_m of a point.
bool turn_blocked(const std::vector<Eigen::Vector2d>& points, double half_extent_m,
                  double margin_m, int direction, double look_ahead_rad);

// How far to drive straight (forward > 0, back < 0) before turning in
// `direction` no longer brings the hull within margin_m of a point: the
// shortest of forward and back up to max_m, with nothing on the way there;
// 0 when neither frees the turn. A corner beside the front half of a side
// clears by backing away, one beside the rear half by driving on.
double turn_escape_m(const std::vector<Eigen::Vector2d>& points, double half_extent_m, double margin_m,
                     int direction, double look_ahead_rad, double max_m);

// Sets the command's forward force to drive straight at back_off_mps towards
// where a turn in `direction` is free of the points (turn_escape_m with
// margin_m, up to the robot's length); false, the command unchanged, when
// neither way frees it. The hull guard and the fleet's Very-Close escape use it.
bool drive_to_free_turn(const ControllerParams& params, const std::vector<Eigen::Vector2d>& points, double margin_m,
                        int direction, double forward_speed_mps, Command& command);

// Stops a turn or a forward push that the points block: the yaw rate is
// braked to zero (a blocked turn on the spot drives to where it is free,
// turn_escape_m, with guard_escape; without it, or when neither way frees it,
// it backs off unless something is remembered behind) and the forward push
// becomes a back-off. Returns true when it changed the command.
bool apply_hull_guard(const ControllerParams& params, const std::vector<Eigen::Vector2d>& points,
                      double yaw_rate_radps, double forward_speed_mps, Command& command);

// The turn half of apply_hull_guard alone (the fleet checks turns against
// every hit its map holds, pushes only against the recent ones).
bool apply_turn_guard(const ControllerParams& params, const std::vector<Eigen::Vector2d>& points,
                      double yaw_rate_radps, double forward_speed_mps, Command& command);

}  // namespace fleet::agent
