// Shortest ways on the fleet controller's obstacle map: A* over the 8-connected
// cells that are not blocked, a step costing its length, more near obstacles
// (so a way keeps to the middle of a passage when it can). Pure.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "agent/controller/obstacle_map.h"

namespace fleet::agent {

struct PathQuery {
  Eigen::Vector2d start_m{Eigen::Vector2d::Zero()};
  Eigen::Vector2d goal_m{Eigen::Vector2d::Zero()};
  double goal_slack_m{1.5};    // any free cell whose centre is this near the goal ends the way
  double near_cost{2.0};       // extra cost per metre inside the soft radius
  double close_cost{20.0};     // extra cost per metre inside the close radius
  double start_escape_m{2.0};  // a blocked start (touching a wall) leaves to the nearest free cell this near
  int64_t max_expansions{3'000'000};
};

// The cell centres of a shortest way from the start to the goal (the start's
// cell first), or an empty vector when none exists on the map.
std::vector<Eigen::Vector2d> plan_path(const ObstacleMap& map, const PathQuery& query);

// The point `lookahead_m` along the path beyond the path point nearest to
// `position_m` (searched from `from_index` on; the found index is written back),
// or the path's end.
Eigen::Vector2d carrot_on_path(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& position_m,
                               double lookahead_m, size_t* from_index);

// far_m (carrot_on_path's point, which set from_index), or nearer along the
// path when the straight line from position_m to it cuts a corner: the farthest point of the path up to it whose
// line passes no nearer to what the map holds than the path itself does there
// (blocked, close, or neither: ObstacleMap's radii), or than the robot is now;
// none nearer than half of lookahead_m along the path. Pure pursuit aims
// across the inside of a bend; a square robot's corner then meets the
// obstacle the way turns round.
Eigen::Vector2d carrot_in_sight(const ObstacleMap& map, const std::vector<Eigen::Vector2d>& path,
                                const Eigen::Vector2d& position_m, const Eigen::Vector2d& far_m, double lookahead_m,
                                size_t from_index);

// True when a cell of the path within reach_m ahead of path index `from` is blocked on the map.
bool path_blocked_ahead(const ObstacleMap& map, const std::vector<Eigen::Vector2d>& path, size_t from, double reach_m);

}  // namespace fleet::agent
