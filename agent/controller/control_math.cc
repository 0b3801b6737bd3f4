#include "agent/controller/control_math.h"

#include <algorithm>
#include <cmath>

namespace fleet::agent {

double wrap_angle(double angle_rad) {
  const double two_pi = 2.0 * kPi;
  double a = std::fmod(angle_rad + kPi, two_pi);
  if (a < 0.0) a += two_pi;
  return a - kPi;
}

double heading_to_goal_rad(const Observation& o) {
  return std::atan2(o.goal_y_m - o.y_m, o.goal_x_m - o.x_m);
}

double heading_error_rad(const Observation& o) {
  return wrap_angle(heading_to_goal_rad(o) - o.yaw_rad);
}

double distance_to_goal_m(const Observation& o) {
  return std::hypot(o.goal_x_m - o.x_m, o.goal_y_m - o.y_m);
}

double clamp_abs(double v, double limit) { return std::clamp(v, -limit, limit); }

double heading_turn_force_n(double error_rad, double yaw_rate_radps, const ControllerParams& p) {
  const double accel = p.turn_kp * error_rad - p.turn_kd * yaw_rate_radps;
  const double torque = p.yaw_inertia_kgm2 * (accel + p.angular_damping * yaw_rate_radps);
  return clamp_abs(torque / p.lever_arm_m, std::min(p.max_turn_force_n, p.max_force_n));
}

double yaw_rate_turn_force_n(double target_rate_radps, double yaw_rate_radps,
                             const ControllerParams& p) {
  const double accel = p.turn_kd * (target_rate_radps - yaw_rate_radps);
  const double torque = p.yaw_inertia_kgm2 * (accel + p.angular_damping * yaw_rate_radps);
  return clamp_abs(torque / p.lever_arm_m, std::min(p.max_turn_force_n, p.max_force_n));
}

double speed_force_n(double target_mps, double speed_mps, double damping,
                     const ControllerParams& p) {
  const double force = p.mass_kg * (damping * target_mps + p.speed_gain * (target_mps - speed_mps));
  return clamp_abs(force, p.max_force_n);
}

double speed_of_force_mps(double force_n, double speed_mps, double damping, const ControllerParams& p) {
  return (force_n / p.mass_kg + p.speed_gain * speed_mps) / (damping + p.speed_gain);
}

}  // namespace fleet::agent
