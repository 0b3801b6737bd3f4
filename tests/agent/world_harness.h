// The controller tests' closed loop: the real World (sim/runner/closed_loop.h,
// the loop fleet-sim steps) built from boxes, shuttling obstacles and robots a
// test adds, with each robot's controller called in-process every tick. No
// second physics model: what passes here is what the world does.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "agent/controller/controller.h"

namespace fleet::sim {
class ClosedLoop;
struct Scenario;
}  // namespace fleet::sim

namespace fleet::agent::testing {

struct SimBox {
  Eigen::Vector2d center_m{Eigen::Vector2d::Zero()};
  Eigen::Vector2d half_m{Eigen::Vector2d::Ones()};
  double yaw_rad{0.0};
};

// A box shuttling at constant speed between two points, starting at its
// `box.center_m` towards to_m (the world's loop pattern over from_m and to_m,
// blind: it passes through everything); rays report it as HitKind::kMoving.
struct SimMovingBox {
  SimBox box;
  Eigen::Vector2d from_m{Eigen::Vector2d::Zero()};
  Eigen::Vector2d to_m{Eigen::Vector2d::Zero()};
  double speed_mps{1.0};
};

// A robot as the test sees it after each tick (from the world and its metrics).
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
  double min_clearance_m{1e9};  // smallest hull-to-body distance so far
};

// The world's default rays (long diagonals 12 m, short 6 m, front and sides 8 m).
std::vector<RayReading> default_rays();

class WorldHarness {
 public:
  static constexpr double kDt = 1.0 / 60.0;
  static constexpr double kGoalRadius = 1.0;

  WorldHarness();
  ~WorldHarness();

  // Everything is added before the first step (the world is built then).
  void add_box(const SimBox& box);
  void add_moving(const SimMovingBox& moving);
  // Returns the robot's index in robots().
  size_t add_robot(Eigen::Vector2d start, double yaw_rad, Eigen::Vector2d goal,
                   std::unique_ptr<Controller> controller);

  // Senses, runs every controller, applies the commands, steps one control period.
  void step();
  // Steps until every robot reached its goal or max_time_s passed; true when all reached.
  bool run(double max_time_s);

  // What robot `index` senses now (the world's rays, as a fleet-agent sees them).
  Observation observe(size_t index);
  std::vector<SimRobot>& robots() { return robots_; }
  double time_s() const { return time_s_; }

 private:
  void build();
  void refresh();

  std::unique_ptr<sim::Scenario> scenario_;
  std::unique_ptr<sim::ClosedLoop> loop_;
  std::vector<SimRobot> robots_;
  int64_t tick_{0};
  double time_s_{0.0};
};

}  // namespace fleet::agent::testing
