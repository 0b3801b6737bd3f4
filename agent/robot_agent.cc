#include "agent/robot_agent.h"

#include <stdexcept>
#include <utility>

#include "protocol/wire_codes.h"

namespace fleet::agent {
namespace {

// The world's robot body and control period, as the controller's parameters.
void apply_physics(const fleet::robot_physics_t& physics, ControllerParams& params) {
  params.mass_kg = physics.mass_kg;
  params.yaw_inertia_kgm2 = physics.yaw_inertia_kgm2;
  params.lever_arm_m = physics.lever_arm_m;
  params.robot_half_extent_m = physics.half_extent_m;
  params.robot_radius_m = physics.radius_m;
  params.control_dt_s = physics.control_dt_s;
}

}  // namespace

void to_observation(const fleet::robot_sensors_t& msg, Observation& obs) {
  obs.x_m = msg.x_m;
  obs.y_m = msg.y_m;
  obs.yaw_rad = msg.yaw_rad;
  obs.forward_speed_mps = msg.vx_mps;
  obs.lateral_speed_mps = msg.vy_mps;
  obs.yaw_rate_radps = msg.yaw_rate_radps;
  obs.goal_x_m = msg.goal_x_m;
  obs.goal_y_m = msg.goal_y_m;
  obs.rays.resize(msg.rays.size());
  for (size_t i = 0; i < msg.rays.size(); ++i) {
    const fleet::ray_reading_t& r = msg.rays[i];
    obs.rays[i] = {r.angle_rad, r.max_range_m, r.range_m, protocol::hit_kind_from_wire(r.hit_kind).value_or(HitKind::kStatic)};
  }
  obs.neighbours.resize(msg.neighbours.size());
  for (size_t i = 0; i < msg.neighbours.size(); ++i) {
    const fleet::neighbour_t& n = msg.neighbours[i];
    // A kind this build does not know is still a body to keep clear of.
    const protocol::BodyKind kind = protocol::body_kind_from_wire(n.kind).value_or(protocol::BodyKind::kMoving);
    obs.neighbours[i] = {n.robot_id, n.rel_x_m, n.rel_y_m, n.vx_mps, n.vy_mps, n.radius_m, kind};
  }
}

RobotAgent::RobotAgent(int robot_id, std::optional<std::string> controller, std::map<std::string, double> params,
                       ControllerFactory make)
    : robot_id_(robot_id),
      controller_override_(std::move(controller)),
      params_override_(std::move(params)),
      make_(std::move(make)) {}

std::string RobotAgent::controller_name() const {
  if (controller_override_) return *controller_override_;
  return controller_ ? controller_->name() : kDefaultController;
}

void RobotAgent::welcome(const fleet::run_control_t& msg) {
  if (controller_) return;
  ControllerParams params;
  const std::string name = controller_override_.value_or(msg.controller.empty() ? kDefaultController : msg.controller);
  apply_physics(msg.physics, params);
  // Robots that meet draw from streams of their own (the fleet's knot breaker).
  params.knot_seed = robot_id_;
  for (size_t i = 0; i < msg.param_names.size(); ++i) set_param(params, msg.param_names[i], msg.param_values[i]);
  for (const auto& [key, value] : params_override_) set_param(params, key, value);
  controller_ = make_(name, params);
  params_ = params;
}

const fleet::robot_command_t* RobotAgent::answer(const fleet::robot_sensors_t& msg) {
  if (!controller_ || msg.tick < last_tick_) return nullptr;
  if (msg.tick == last_tick_) return &last_command_;  // a re-sent tick: the same answer
  to_observation(msg, observation_);
  if (!rays_checked_) {
    check_rays(params_, observation_.rays);
    rays_checked_ = true;
  }
  const Command command = controller_->step(observation_);
  fleet::robot_command_t& out = last_command_;
  out.utime = msg.utime;
  out.run_id = msg.run_id;
  out.tick = msg.tick;
  out.robot_id = robot_id_;
  out.forward_force_n = command.forward_force_n;
  out.turn_force_n = command.turn_force_n;
  out.linear_damping = command.linear_damping;
  out.mode = fleet::robot_command_t::MODE_FORCE;
  out.v_mps = 0.0;
  out.w_radps = 0.0;
  out.behavior = protocol::to_wire(command.behavior);
  out.active_rays_mask = static_cast<int32_t>(command.active_rays_mask);
  last_tick_ = msg.tick;
  ++answered_;
  return &out;
}

}  // namespace fleet::agent
