#include "agent/controller/very_close.h"

#include <cmath>

#include "agent/controller/thresholds.h"

namespace fleet::agent {

bool apply_very_close(const ControllerParams& params, const std::vector<RayReading>& rays,
                      Command& command) {
  bool vetoed = false;
  for (const RayReading& ray : rays) {
    if (ray.hit == HitKind::kNone) continue;
    const double clearance_m =
        ray.range_m - hull_offset_m(params.robot_half_extent_m, ray.angle_rad);
    if (clearance_m >= params.very_close_m) continue;
    const double ahead = std::cos(ray.angle_rad);
    const double left = std::sin(ray.angle_rad);
    if (ahead > 0.3 && command.forward_force_n > 0.0) {
      command.forward_force_n = -params.k_n;
      vetoed = true;
    }
    if ((left > 0.3 && command.turn_force_n > 0.0) || (left < -0.3 && command.turn_force_n < 0.0)) {
      command.turn_force_n = 0.0;
      vetoed = true;
    }
  }
  if (vetoed) command.behavior = Behavior::kVeryClose;
  return vetoed;
}

}  // namespace fleet::agent
