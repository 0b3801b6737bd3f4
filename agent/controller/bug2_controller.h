// Bug2 (V. Lumelsky and A. Stepanov, "Path-planning strategies for a point
// mobile automaton moving amidst unknown obstacles of arbitrary shape",
// Algorithmica 2, 1987): drive along the m-line (start -> goal); at a hit
// point follow the obstacle's boundary on one fixed side; leave it at the
// first m-line point closer to the goal than the hit point from which the
// way to the goal is free; back at the hit point without leaving, the goal is
// unreachable. The boundary is the robot's recent static hit points (a short
// world-frame memory covers the 45 deg blind sectors of the seven rays).
#pragma once

#include <Eigen/Core>

#include "agent/controller/controller.h"
#include "agent/controller/hull_guard.h"

namespace fleet::agent {

enum class Bug2Mode { kToGoal, kFollow, kUnreachable };

class Bug2Controller : public Controller {
 public:
  explicit Bug2Controller(const ControllerParams& params);
  Command step(const Observation& observation) override;
  std::string name() const override { return "bug2"; }

  Bug2Mode mode() const { return mode_; }
  // The m-line runs from the pose of the first step to the goal.
  const Eigen::Vector2d& mline_start() const { return start_m_; }
  const Eigen::Vector2d& hit_point() const { return hit_m_; }
  double hit_distance_m() const { return hit_distance_m_; }
  int follow_episodes() const { return follow_episodes_; }

 private:
  Command to_goal(const Observation& o, const std::vector<Eigen::Vector2d>& points);
  Command follow(const Observation& o, const std::vector<Eigen::Vector2d>& points) const;
  bool goal_way_free(const Observation& o, const std::vector<Eigen::Vector2d>& points) const;
  void update_follow_state(const Observation& o, const std::vector<Eigen::Vector2d>& points);
  double mline_offset_m(const Eigen::Vector2d& position) const;

  ControllerParams params_;
  HitMemory memory_;
  bool started_{false};
  Eigen::Vector2d start_m_{Eigen::Vector2d::Zero()};
  Eigen::Vector2d goal_m_{Eigen::Vector2d::Zero()};
  Bug2Mode mode_{Bug2Mode::kToGoal};
  Eigen::Vector2d hit_m_{Eigen::Vector2d::Zero()};
  double hit_distance_m_{0.0};
  bool left_hit_region_{false};
  int follow_episodes_{0};
};

// Distance from p to the segment a-b.
double distance_to_segment_m(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                             const Eigen::Vector2d& b);

}  // namespace fleet::agent
