// What summary.json says about one robot, accumulated tick by tick.
#pragma once

#include <limits>

#include <Eigen/Core>

#include "sim/world/body_tag.h"

namespace fleet::sim {

enum class RobotStatus { kRunning, kReached, kStuck, kLost };

const char* status_name(RobotStatus status);

struct StuckRule {
  // A running robot is stuck when its best distance to the goal has not
  // improved by progress_m within window_s of simulated time.
  double window_s{30.0};
  double progress_m{1.0};
};

class RobotMetrics {
 public:
  RobotMetrics(const Eigen::Vector2d& start_m, const Eigen::Vector2d& goal_m, StuckRule rule);

  // After a step: the robot's new position at sim time t.
  // Returns true when the robot became stuck at this tick.
  bool on_moved(const Eigen::Vector2d& position_m, double sim_time_s);
  void on_reached(double sim_time_s);
  void on_clearance(double clearance_m);
  void on_collision(BodyKind other);
  void on_missed_deadline() { ++missed_deadlines_; }
  void set_lost(bool lost);

  RobotStatus status() const;
  bool reached() const { return reached_; }
  double time_to_goal_s() const { return time_to_goal_s_; }
  double path_length_m() const { return path_length_m_; }
  double straight_line_m() const { return straight_line_m_; }
  double min_clearance_m() const { return min_clearance_m_; }
  int collisions(BodyKind kind) const;
  int missed_deadlines() const { return missed_deadlines_; }

 private:
  Eigen::Vector2d goal_m_;
  StuckRule rule_;
  Eigen::Vector2d last_position_m_;
  double straight_line_m_;
  double path_length_m_{0.0};
  double best_distance_m_;
  double best_distance_time_s_{0.0};
  double time_to_goal_s_{-1.0};
  double min_clearance_m_{std::numeric_limits<double>::infinity()};
  int collisions_static_{0};
  int collisions_moving_{0};
  int collisions_robot_{0};
  int missed_deadlines_{0};
  bool reached_{false};
  bool stuck_{false};
  bool lost_{false};
};

}  // namespace fleet::sim
