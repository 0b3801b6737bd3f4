// Where a moving obstacle is: back-and-forth between two points, a loop over
// waypoints, or a seeded random walk inside a region, at a constant speed.
// Advanced once per physics step, so the motion is identical run to run.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "sim/scenario/scenario.h"
#include "sim/scenario/seeded_random.h"
#include "sim/scenario/static_clearance.h"

namespace fleet::sim {

class MovingPath {
 public:
  // `seed` feeds the random walk only. `statics` (may be null: blind) is kept:
  // a random walk then draws only targets its footprint reaches in a straight
  // line clear of every box, drawing again up to kMaxTargetDraws times, and
  // waits where it stands when none is clear.
  MovingPath(const MovingObstacleSpec& spec, uint64_t seed, const StaticClearance* statics = nullptr);
  static constexpr int kMaxTargetDraws = 64;

  const Eigen::Vector2d& position_m() const { return position_m_; }
  // Velocity of the last advance (what the kinematic body is given).
  const Eigen::Vector2d& velocity_mps() const { return velocity_mps_; }
  double heading_rad() const { return heading_rad_; }

  void advance(double dt_s);
  // Where advance(dt_s) would put the obstacle if it passes no waypoint (the
  // other-obstacle check of World::step; it draws nothing).
  Eigen::Vector2d peek(double dt_s) const;
  // Stand still for this step (an obstacle is in the way).
  void hold();
  // Turn back after waiting too long: back-and-forth and loops reverse, a
  // random walk draws a new target.
  void turn_back();

  // For pedestrians, whose position the social force model drives: the path
  // only chooses their targets.
  const Eigen::Vector2d& target_m() const { return target_m_; }
  void set_position(const Eigen::Vector2d& position_m) { position_m_ = position_m; }
  // Draws the next target once the current one is within `radius_m`.
  void retarget_within(double radius_m);
  // Draws the next target now (a group's other member arrived at it).
  void retarget();

 private:
  Eigen::Vector2d next_target();

  MovingPattern pattern_;
  const StaticClearance* statics_;
  Eigen::Vector3d half_extents_m_;
  std::vector<Eigen::Vector2d> waypoints_m_;
  Eigen::Vector2d region_min_m_;
  Eigen::Vector2d region_max_m_;
  double speed_mps_;
  SeededRandom random_;
  size_t target_index_{1};
  int direction_{1};  // back-and-forth: +1 towards later waypoints
  Eigen::Vector2d target_m_{Eigen::Vector2d::Zero()};
  Eigen::Vector2d position_m_{Eigen::Vector2d::Zero()};
  Eigen::Vector2d velocity_mps_{Eigen::Vector2d::Zero()};
  double heading_rad_{0.0};
};

}  // namespace fleet::sim
