#include "sim/scenario/layout_check.h"

#include <algorithm>
#include <cmath>

#include "sim/scenario/text_format.h"

namespace fleet::sim {
namespace {

double reach_m(const Footprint& f) {
  const Aabb2 b = bounds(f);
  return 0.5 * (b.max_m - b.min_m).maxCoeff();
}

// Cells about the size of a typical box (and never smaller than a robot).
double cell_size_m(const std::vector<Footprint>& footprints, double robot_reach_m) {
  std::vector<double> reaches;
  reaches.reserve(footprints.size());
  for (const Footprint& f : footprints) reaches.push_back(reach_m(f));
  double typical = robot_reach_m;
  if (!reaches.empty()) {
    std::nth_element(reaches.begin(), reaches.begin() + reaches.size() / 2, reaches.end());
    typical = std::max(typical, reaches[reaches.size() / 2]);
  }
  return std::max(1.0, 4.0 * typical);
}

std::unique_ptr<FootprintGrid> make_grid(const std::vector<Footprint>& footprints, double cell_m) {
  auto grid = std::make_unique<FootprintGrid>(cell_m);
  for (const Footprint& f : footprints) grid->insert(bounds(f));
  return grid;
}

Aabb2 around(const Eigen::Vector2d& p, double radius_m) {
  const Eigen::Vector2d r = Eigen::Vector2d::Constant(radius_m);
  return {p - r, p + r};
}

}  // namespace

Eigen::Vector2d moving_start_m(const MovingObstacleSpec& moving) {
  if (!moving.waypoints_m.empty()) return moving.waypoints_m.front();
  return 0.5 * (moving.region_min_m + moving.region_max_m);
}

LayoutChecker::LayoutChecker(const Scenario& scenario)
    : scenario_(scenario),
      robot_half_width_m_(scenario.robot_body.half_extents_m.head<2>().maxCoeff()) {
  const ArenaSpec& arena = scenario.arena;
  const double wall = arena.walls ? arena.wall_thickness_m : 0.0;
  inner_half_m_ = {0.5 * arena.size_x_m - wall, 0.5 * arena.size_y_m - wall};
  boxes_.reserve(scenario.boxes.size());
  for (const BoxSpec& box : scenario.boxes) boxes_.push_back(box_footprint(box));
  const double robot_reach = scenario.robot_body.half_extents_m.head<2>().norm();
  box_grid_ = make_grid(boxes_, cell_size_m(boxes_, robot_reach));
  moving_.reserve(scenario.moving.size());
  for (const MovingObstacleSpec& m : scenario.moving) {
    moving_.push_back(moving_footprint(m, moving_start_m(m)));
  }
  moving_grid_ = make_grid(moving_, cell_size_m(moving_, robot_reach));
}

std::optional<LayoutIssue> LayoutChecker::check_start(int robot_index,
                                                      const Eigen::Vector2d& start_m,
                                                      double yaw_rad) const {
  using Subject = LayoutIssue::Subject;
  const Footprint robot = robot_footprint(scenario_.robot_body, start_m, yaw_rad);
  const Aabb2 reach = bounds(robot);
  const std::string where = "robot " + std::to_string(robot_index) + " at " + format_point(start_m);
  if ((reach.min_m.array() < -inner_half_m_.array()).any() ||
      (reach.max_m.array() > inner_half_m_.array()).any()) {
    return LayoutIssue{Subject::kRobotStart, robot_index,
                       where + " is outside the arena (its body must fit in x in [" +
                           format_number(-inner_half_m_.x()) + ", " +
                           format_number(inner_half_m_.x()) + "], y in [" +
                           format_number(-inner_half_m_.y()) + ", " +
                           format_number(inner_half_m_.y()) + "])"};
  }
  std::vector<int> hits = box_grid_->query(reach);
  std::sort(hits.begin(), hits.end());
  for (int id : hits) {
    const Footprint& box = boxes_[static_cast<size_t>(id)];
    if (heights_overlap(robot, box) && rectangles_overlap(robot, box)) {
      return LayoutIssue{Subject::kRobotStart, robot_index,
                         where + " overlaps static box " + std::to_string(id), id};
    }
  }
  hits = moving_grid_->query(reach);
  std::sort(hits.begin(), hits.end());
  for (int id : hits) {
    const Footprint& moving = moving_[static_cast<size_t>(id)];
    if (rectangles_overlap(robot, moving)) {
      return LayoutIssue{Subject::kRobotStart, robot_index,
                         where + " overlaps moving obstacle " + std::to_string(id) +
                             " at its start " + format_point(moving.center_m),
                         -1, id};
    }
  }
  return std::nullopt;
}

std::optional<LayoutIssue> LayoutChecker::check_goal(int robot_index,
                                                     const Eigen::Vector2d& goal_m) const {
  using Subject = LayoutIssue::Subject;
  const double margin = robot_half_width_m_;
  const double radius = scenario_.goal_radius_m;
  const std::string goal = "goal " + format_point(goal_m);
  const double edge_m = (inner_half_m_ - goal_m.cwiseAbs()).minCoeff();
  if (edge_m < 0.0) {
    return LayoutIssue{Subject::kRobotGoal, robot_index, goal + " lies outside the arena"};
  }
  if (edge_m + radius < margin) {
    return LayoutIssue{Subject::kRobotGoal, robot_index,
                       goal + " is too close to the arena edge for a robot of half-width " +
                           format_number(margin) + " m to come within goal_radius_m " +
                           format_number(radius) + " m"};
  }
  // A probe the robot's height band, to skip boxes it passes under or over.
  const Footprint probe = robot_footprint(scenario_.robot_body, goal_m, 0.0);
  std::vector<int> hits = box_grid_->query(around(goal_m, margin + 1e-6));
  std::sort(hits.begin(), hits.end());
  for (int id : hits) {
    const Footprint& box = boxes_[static_cast<size_t>(id)];
    if (!heights_overlap(probe, box)) continue;
    const double d = signed_distance(box, goal_m);
    if (d < -1e-9) {
      return LayoutIssue{Subject::kRobotGoal, robot_index,
                         goal + " lies inside static box " + std::to_string(id), id};
    }
    if (d + radius < margin) {
      return LayoutIssue{Subject::kRobotGoal, robot_index,
                         goal + " is " + format_number(d) + " m from static box " +
                             std::to_string(id) + ": a robot of half-width " +
                             format_number(margin) + " m cannot come within goal_radius_m " +
                             format_number(radius) + " m",
                         id};
    }
  }
  return std::nullopt;
}

std::optional<LayoutIssue> find_layout_issue(const Scenario& scenario) {
  const LayoutChecker checker(scenario);
  for (size_t i = 0; i < scenario.robots.size(); ++i) {
    const RobotSpec& robot = scenario.robots[i];
    const int index = static_cast<int>(i);
    if (auto issue = checker.check_start(index, robot.start_m, robot.start_yaw_rad)) return issue;
    if (auto issue = checker.check_goal(index, robot.goal_m)) return issue;
  }
  std::vector<Footprint> robots;
  robots.reserve(scenario.robots.size());
  for (const RobotSpec& robot : scenario.robots) {
    robots.push_back(robot_footprint(scenario.robot_body, robot.start_m, robot.start_yaw_rad));
  }
  FootprintGrid grid(std::max(1.0, 4.0 * scenario.robot_body.half_extents_m.head<2>().norm()));
  for (size_t i = 0; i < robots.size(); ++i) {
    std::vector<int> hits = grid.query(bounds(robots[i]));
    std::sort(hits.begin(), hits.end());
    for (int j : hits) {
      if (rectangles_overlap(robots[i], robots[static_cast<size_t>(j)])) {
        return LayoutIssue{LayoutIssue::Subject::kRobotStart, static_cast<int>(i),
                           "robot " + std::to_string(i) + " at " +
                               format_point(robots[i].center_m) + " overlaps robot " +
                               std::to_string(j) + " at " +
                               format_point(robots[static_cast<size_t>(j)].center_m)};
      }
    }
    grid.insert(bounds(robots[i]));
  }
  return std::nullopt;
}

}  // namespace fleet::sim
