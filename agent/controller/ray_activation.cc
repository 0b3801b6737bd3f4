#include "agent/controller/ray_activation.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fleet::agent {
namespace {

bool under_threshold(const Thresholds& thresholds, int i, const RayReading& ray) {
  return ray.hit != HitKind::kNone && ray.range_m < ray_threshold_m(thresholds, i, ray.hit);
}

void require_count(const std::vector<RayReading>& rays) {
  if (rays.size() != static_cast<size_t>(kSensorCount)) {
    throw std::invalid_argument("observation has " + std::to_string(rays.size()) +
                                " rays, the controller needs the " + std::to_string(kSensorCount) +
                                " of sensor_layout.h");
  }
}

}  // namespace

uint32_t active_mask(const Thresholds& thresholds, const std::vector<RayReading>& rays) {
  require_count(rays);
  uint32_t mask = 0;
  for (int i = 0; i < kSensorCount; ++i) {
    if (under_threshold(thresholds, i, rays[i])) mask |= 1u << i;
  }
  return mask;
}

uint32_t dynamic_mask(const Thresholds& thresholds, const std::vector<RayReading>& rays) {
  require_count(rays);
  uint32_t mask = 0;
  for (int i = 0; i < kSensorCount; ++i) {
    if (is_dynamic(rays[i].hit) && under_threshold(thresholds, i, rays[i])) mask |= 1u << i;
  }
  return mask;
}

void check_observation(const Observation& o) {
  const double values[] = {
      o.x_m,      o.y_m,     o.yaw_rad, o.forward_speed_mps, o.lateral_speed_mps, o.yaw_rate_radps,
      o.goal_x_m, o.goal_y_m};
  for (double v : values) {
    if (!std::isfinite(v)) {
      throw std::invalid_argument("observation has a non-finite pose, velocity or goal");
    }
  }
  require_count(o.rays);
  for (size_t i = 0; i < o.rays.size(); ++i) {
    const RayReading& ray = o.rays[i];
    if (!std::isfinite(ray.range_m) || !std::isfinite(ray.angle_rad) ||
        !std::isfinite(ray.max_range_m)) {
      throw std::invalid_argument("observation ray " + std::to_string(i) + " (" +
                                  kSensorLayout[i].name + ") is not finite");
    }
  }
}

}  // namespace fleet::agent
