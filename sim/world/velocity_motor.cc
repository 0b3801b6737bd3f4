#include "sim/world/velocity_motor.h"

#include <algorithm>
#include <cmath>

namespace fleet::sim {

MotorForces velocity_motor(const MotorParams& p, const BodyMotion& now, double v_mps, double w_radps, double dt_s) {
  const double f = p.max_force_n;
  // The fraction of the gap a first-order lag closes in one step, as a rate [1/s].
  const double rate = (1.0 - std::exp(-dt_s / p.time_constant_s)) / dt_s;
  MotorForces out;
  out.forward_force_n = std::clamp(p.mass_kg * (v_mps - now.forward_mps) * rate, -f, f);
  const double torque = p.yaw_inertia_kgm2 * ((w_radps - now.yaw_rate_radps) * rate + p.angular_damping * now.yaw_rate_radps);
  out.turn_force_n = std::clamp(torque / p.lever_arm_m, -f, f);
  // The centripetal force of the present turn, plus what closes the side slip at the lag.
  const double grip =
      std::clamp(p.mass_kg * (now.forward_mps * now.yaw_rate_radps - now.lateral_mps * rate), -f, f);
  out.lateral_force_n = grip - out.turn_force_n;
  return out;
}

}  // namespace fleet::sim
