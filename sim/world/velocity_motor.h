// The motor model of a robot driven by velocity commands (robot_command_t
// MODE_VELOCITY): each step it turns the commanded (v, w) and the body's present
// motion into the forces the world applies, so a velocity agent gets no more
// than the body can do.
//
//   forward speed v and yaw rate w follow the command as a first-order lag of
//   time constant tau (kVelocityTimeConstant_s): over one step dt they close the
//   fraction 1 - exp(-dt / tau) of their gap, so a step command reaches 95 % in
//   tau ln 20 (0.6 s for tau = 0.2 s);
//   forward force  = m * dv / dt                      capped at +-max_force_n
//   turn force     = Izz * (dw / dt + c_w * w) / L    capped at +-max_force_n
//     (at the front lever L, as in force mode; + c_w * w cancels the world's
//     angular damping kRobotAngularDamping, so a constant w needs a constant force)
//   lateral force  = -turn force (its push sideways) + grip, grip = m * (v * w - dv_lat / dt)
//     (the centripetal force of the turn, and the side slip v_lat closing at the same lag),
//     capped at +-max_force_n: the wheels do not slip sideways.
// The caps are the acceleration limits: |dv/dt| <= max_force_n / m and
// |dw/dt| <= max_force_n * L / Izz - c_w |w|. Linear damping is not applied in
// velocity mode (the motor holds the speed). Pure: no state, no I/O.
#pragma once

namespace fleet::sim {

inline constexpr double kVelocityTimeConstant_s = 0.2;  // tau of the first-order lag
inline constexpr double kRobotMaxForce_n = 400.0;       // per component, force and velocity modes
inline constexpr double kRobotMaxSpeed_mps = 3.0;       // |v| a velocity command is clamped to
inline constexpr double kRobotMaxYawRate_radps = 3.0;   // |w| a velocity command is clamped to

struct MotorParams {
  double mass_kg{10.0};
  double yaw_inertia_kgm2{20.0 / 3.0};  // the default 2 m x 2 m, 10 kg box
  double lever_arm_m{1.0};
  double max_force_n{kRobotMaxForce_n};
  double time_constant_s{kVelocityTimeConstant_s};
  double angular_damping{1.5};  // [1/s] the world's kRobotAngularDamping
};

// The body's present motion in its own frame (x forward, y left).
struct BodyMotion {
  double forward_mps{};
  double lateral_mps{};
  double yaw_rate_radps{};
};

// Forces in the robot frame for one step: forward and lateral at the centre,
// turn (lateral, +left) at the front lever [N].
struct MotorForces {
  double forward_force_n{};
  double lateral_force_n{};
  double turn_force_n{};
};

MotorForces velocity_motor(const MotorParams& params, const BodyMotion& now, double v_mps, double w_radps,
                           double dt_s);

}  // namespace fleet::sim
