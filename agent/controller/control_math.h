// Small regulators shared by both controllers: heading to the goal (equation
// 3), the on-the-spot turn and the forward speed regulation.
#pragma once

#include "agent/controller/controller_params.h"
#include "agent/controller/observation.h"

namespace fleet::agent {

inline constexpr double kPi = 3.14159265358979323846;

// Wraps an angle to (-pi, pi].
double wrap_angle(double angle_rad);

// Equation (3): theta = atan2(yg - y, xg - x), the world-frame heading to the goal.
double heading_to_goal_rad(const Observation& observation);

// Goal heading minus yaw, wrapped; > 0 means the goal is to the left.
double heading_error_rad(const Observation& observation);

double distance_to_goal_m(const Observation& observation);

// Turn force at the lever that drives the heading error to zero (PD, with the
// world's angular damping compensated), capped at +-max_turn_force_n.
double heading_turn_force_n(double error_rad, double yaw_rate_radps, const ControllerParams& p);

// Turn force that makes the yaw rate approach target_rate_radps.
double yaw_rate_turn_force_n(double target_rate_radps, double yaw_rate_radps,
                             const ControllerParams& p);

// Forward force that holds target_mps against the linear damping and pulls
// the present speed towards it, capped at +-max_force_n.
double speed_force_n(double target_mps, double speed_mps, double damping,
                     const ControllerParams& p);
// The target speed a forward force of speed_force_n stands for (its inverse,
// where the cap did not bind): the speed the command holds once settled.
double speed_of_force_mps(double force_n, double speed_mps, double damping, const ControllerParams& p);

// Clamps v to [-limit, limit].
double clamp_abs(double v, double limit);

}  // namespace fleet::agent
