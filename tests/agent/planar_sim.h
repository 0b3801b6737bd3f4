// A tiny in-test stand-in for the world's physics (the contract of the
// controller brief): box robots (half-extents 1 m, 10 kg, Izz 6.67), forward
// force at the centre, turn force at the +1 m lever, linear damping from the
// command, yaw damping 1.5 Izz, no friction, forces clamped to +-400 N, dt
// 1/60 s. Rays from the centre against static boxes and other robots.
// Collisions are only counted (2-D separating axes), bodies pass through.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "agent/controller/controller.h"

namespace fleet::agent::testing {

struct SimBox {
  Eigen::Vector2d center_m{Eigen::Vector2d::Zero()};
  Eigen::Vector2d half_m{Eigen::Vector2d::Ones()};
  double yaw_rad{0.0};
};

// A box shuttling at constant speed between two points (the world's
// back-and-forth pattern); rays report it as HitKind::kMoving.
struct SimMovingBox {
  SimBox box;
  Eigen::Vector2d from_m{Eigen::Vector2d::Zero()};
  Eigen::Vector2d to_m{Eigen::Vector2d::Zero()};
  double speed_mps{1.0};
  int direction{1};  // +1: towards to_m
};

struct SimRobot {
  Eigen::Vector2d position_m{Eigen::Vector2d::Zero()};
  Eigen::Vector2d velocity_mps{Eigen::Vector2d::Zero()};  // world frame
  double yaw_rad{0.0};
  double yaw_rate_radps{0.0};
  Eigen::Vector2d goal_m{Eigen::Vector2d::Zero()};
  std::unique_ptr<Controller> controller;
  bool reached{false};
  double time_to_goal_s{0.0};
  int static_collisions{0};
  int robot_collisions{0};
  int moving_collisions{0};
  double min_clearance_m{1e9};  // smallest ray range minus hull offset seen
};

// The world's default rays (brief): long diagonals 12 m, short 6 m, front and sides 8 m.
std::vector<RayReading> default_rays();

class PlanarSim {
 public:
  static constexpr double kDt = 1.0 / 60.0;
  static constexpr double kGoalRadius = 1.0;

  void add_box(const SimBox& box) { boxes_.push_back(box); }
  // The box starts at its `box.center_m` and heads for to_m first.
  void add_moving(const SimMovingBox& moving) { moving_.push_back(moving); }
  // Returns the robot's index in robots().
  size_t add_robot(Eigen::Vector2d start, double yaw_rad, Eigen::Vector2d goal,
                   std::unique_ptr<Controller> controller);

  // Senses, runs every controller, applies the commands, integrates one tick.
  void step();
  // Steps until every robot reached its goal or max_time_s passed; true when all reached.
  bool run(double max_time_s);

  Observation observe(const SimRobot& robot) const;
  std::vector<SimRobot>& robots() { return robots_; }
  double time_s() const { return time_s_; }

 private:
  double cast(const SimRobot& self, double angle_rad, double max_range_m, HitKind& hit) const;
  void integrate(SimRobot& robot, const Command& command) const;
  void count_collisions();
  void move_obstacles();

  std::vector<SimBox> boxes_;
  std::vector<SimMovingBox> moving_;
  std::vector<SimRobot> robots_;
  double time_s_{0.0};
  std::vector<bool> touching_;  // per pair key, so a long contact counts once
};

}  // namespace fleet::agent::testing
