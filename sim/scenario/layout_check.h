// Where robots may start and what goals they can reach, given the arena, the
// static boxes and the moving obstacles' starting points. Used by the parser
// (validation) and by resize_fleet (placement).
//
// Rules (docs/scenarios.md): a robot's footprint (its body rectangle at the
// start yaw) must lie inside the arena's inner area and overlap no box whose
// height band meets the robot's, no other robot and no moving obstacle's
// start. A goal must lie inside the arena and inside no box, and a robot must
// be able to get within goal_radius_m of it: the goal's distance to every
// box and to the arena edge plus goal_radius_m must be at least the robot's
// half-width (the larger horizontal half-extent).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/footprint.h"
#include "sim/scenario/scenario.h"

namespace fleet::sim {

struct LayoutIssue {
  enum class Subject { kRobotStart, kRobotGoal };
  Subject subject{Subject::kRobotStart};
  int robot_index{0};
  std::string message;
  int box_index{-1};     // the box at fault, if any (index into Scenario::boxes)
  int moving_index{-1};  // the moving obstacle at fault, if any
};

// Where a moving obstacle is at t = 0.
Eigen::Vector2d moving_start_m(const MovingObstacleSpec& moving);

class LayoutChecker {
 public:
  // Keeps a reference to `scenario`, which must outlive the checker; indexes
  // its boxes and moving obstacles (robots are not indexed).
  explicit LayoutChecker(const Scenario& scenario);

  // Arena, boxes and moving obstacles; other robots are the caller's business.
  std::optional<LayoutIssue> check_start(int robot_index, const Eigen::Vector2d& start_m,
                                         double yaw_rad) const;
  std::optional<LayoutIssue> check_goal(int robot_index, const Eigen::Vector2d& goal_m) const;
  // Half-extents of the arena's free inner area (inside the walls).
  Eigen::Vector2d inner_half_m() const { return inner_half_m_; }
  // The robot's horizontal half-width, the margin a goal needs.
  double robot_half_width_m() const { return robot_half_width_m_; }

 private:
  const Scenario& scenario_;
  Eigen::Vector2d inner_half_m_;
  double robot_half_width_m_;
  std::vector<Footprint> boxes_;
  std::unique_ptr<FootprintGrid> box_grid_;
  std::vector<Footprint> moving_;
  std::unique_ptr<FootprintGrid> moving_grid_;
};

// The first problem of the scenario's robots: each start and goal, then
// overlaps between robots, in robot order.
std::optional<LayoutIssue> find_layout_issue(const Scenario& scenario);

}  // namespace fleet::sim
