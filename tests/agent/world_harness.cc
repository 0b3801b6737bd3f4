#include "tests/agent/world_harness.h"

#include <algorithm>
#include <cmath>

#include "sim/runner/closed_loop.h"
#include "sim/runner/command_check.h"
#include "sim/scenario/default_sensors.h"
#include "sim/scenario/scenario.h"
#include "inproc/direct_observation.h"

namespace fleet::agent::testing {

std::vector<RayReading> default_rays() {
  std::vector<RayReading> rays;
  for (const sim::RaySpec& spec : sim::default_rays()) {
    rays.push_back({spec.angle_rad, spec.max_range_m, spec.max_range_m, HitKind::kNone});
  }
  return rays;
}

WorldHarness::WorldHarness() : scenario_(std::make_unique<sim::Scenario>()) {
  scenario_->name = "test";
  scenario_->arena.walls = false;
  scenario_->sensors.rays = sim::default_rays();
  scenario_->goal_radius_m = kGoalRadius;
  scenario_->stepping.dt_s = kDt;
  scenario_->stepping.control_rate_hz = 1.0 / kDt;
  scenario_->stepping.max_time_s = 1e6;
}

WorldHarness::~WorldHarness() = default;

void WorldHarness::add_box(const SimBox& box) {
  sim::BoxSpec spec;
  spec.center_m = {box.center_m.x(), box.center_m.y(), 1.0};
  spec.half_extents_m = {box.half_m.x(), box.half_m.y(), 1.0};
  spec.yaw_rad = box.yaw_rad;
  scenario_->boxes.push_back(spec);
}

void WorldHarness::add_moving(const SimMovingBox& moving) {
  sim::MovingObstacleSpec spec;
  spec.pattern = sim::MovingPattern::kLoop;
  spec.waypoints_m = {moving.box.center_m, moving.to_m, moving.from_m};
  spec.speed_mps = moving.speed_mps;
  spec.half_extents_m = {moving.box.half_m.x(), moving.box.half_m.y(), 1.0};
  spec.pass_through = true;
  scenario_->moving.push_back(spec);
}

size_t WorldHarness::add_robot(Eigen::Vector2d start, double yaw_rad, Eigen::Vector2d goal,
                               std::unique_ptr<Controller> controller) {
  sim::RobotSpec spec;
  spec.start_m = start;
  spec.start_yaw_rad = yaw_rad;
  spec.goal_m = goal;
  scenario_->robots.push_back(spec);
  SimRobot robot;
  robot.position_m = start;
  robot.yaw_rad = yaw_rad;
  robot.goal_m = goal;
  robot.controller = std::move(controller);
  robots_.push_back(std::move(robot));
  return robots_.size() - 1;
}

void WorldHarness::build() {
  // An open floor comfortably larger than everything the test placed.
  double extent = 20.0;
  auto grow = [&extent](const Eigen::Vector2d& p, double r) {
    extent = std::max({extent, std::abs(p.x()) + r, std::abs(p.y()) + r});
  };
  for (const auto& b : scenario_->boxes) grow(b.center_m.head<2>(), b.half_extents_m.head<2>().norm());
  for (const auto& m : scenario_->moving) {
    for (const auto& w : m.waypoints_m) grow(w, m.half_extents_m.head<2>().norm());
  }
  for (const auto& r : scenario_->robots) {
    grow(r.start_m, 2.0);
    grow(r.goal_m, 2.0);
  }
  scenario_->arena.size_x_m = scenario_->arena.size_y_m = 2.0 * (extent + 20.0);
  loop_ = std::make_unique<sim::ClosedLoop>(*scenario_);
}

Observation WorldHarness::observe(size_t index) {
  if (!loop_) build();
  const int id = static_cast<int>(index);
  loop_->sense(id, tick_);
  Observation obs;
  inproc::observe_directly(*loop_, *scenario_, id, obs);
  return obs;
}

void WorldHarness::step() {
  if (!loop_) build();
  const sim::CommandLimits limits;
  for (size_t i = 0; i < robots_.size(); ++i) {
    const int id = static_cast<int>(i);
    if (robots_[i].reached) {
      loop_->set_input(id, sim::brake_input());
      continue;
    }
    const Command command = robots_[i].controller->step(observe(i));
    auto clamp = [](double v, double lo, double hi) { return std::min(hi, std::max(lo, v)); };
    loop_->set_input(id, {clamp(command.forward_force_n, -limits.max_force_n, limits.max_force_n),
                          clamp(command.turn_force_n, -limits.max_force_n, limits.max_force_n),
                          clamp(command.linear_damping, 0.0, limits.max_damping)});
  }
  loop_->advance();
  ++tick_;
  time_s_ = loop_->world().sim_time_s();
  refresh();
}

void WorldHarness::refresh() {
  for (size_t i = 0; i < robots_.size(); ++i) {
    const int id = static_cast<int>(i);
    SimRobot& r = robots_[i];
    const sim::RobotPose pose = loop_->world().robot_pose(id);
    r.position_m = pose.position_m;
    r.velocity_mps = pose.velocity_mps;
    r.yaw_rad = pose.yaw_rad;
    r.yaw_rate_radps = pose.yaw_rate_radps;
    const sim::RobotMetrics& m = loop_->metrics(id);
    if (m.reached() && !r.reached) {
      r.reached = true;
      r.time_to_goal_s = m.time_to_goal_s();
    }
    r.static_collisions = m.collisions(sim::BodyKind::kStatic);
    r.robot_collisions = m.collisions(sim::BodyKind::kRobot);
    r.moving_collisions = m.collisions(sim::BodyKind::kMoving);
    r.min_clearance_m = m.min_clearance_m();
  }
}

bool WorldHarness::run(double max_time_s) {
  auto all_reached = [this] {
    return std::all_of(robots_.begin(), robots_.end(), [](const SimRobot& r) { return r.reached; });
  };
  while (time_s_ < max_time_s - 1e-9 && !all_reached()) step();
  return all_reached();
}

}  // namespace fleet::agent::testing
