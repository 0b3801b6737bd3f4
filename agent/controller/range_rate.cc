#include "agent/controller/range_rate.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fleet::agent {

RangeRateTracker::RangeRateTracker(double dt_s, double filter, double max_rate_mps)
    : dt_s_(dt_s), filter_(filter), max_rate_mps_(max_rate_mps) {
  if (!(dt_s > 0.0) || !(filter > 0.0 && filter <= 1.0) || !(max_rate_mps > 0.0)) {
    throw std::invalid_argument("range rate tracker needs dt > 0, filter in (0, 1], max rate > 0");
  }
}

const std::array<RayMotion, kSensorCount>& RangeRateTracker::update(const Observation& o) {
  if (o.rays.size() != static_cast<size_t>(kSensorCount)) {
    throw std::invalid_argument("range rate tracker got " + std::to_string(o.rays.size()) +
                                " rays, needs " + std::to_string(kSensorCount));
  }
  for (int i = 0; i < kSensorCount; ++i) {
    const RayReading& ray = o.rays[static_cast<size_t>(i)];
    RayMotion& m = motion_[static_cast<size_t>(i)];
    const double rate_mps = (ray.range_m - last_range_m_[i]) / dt_s_;
    const bool same = ray.hit != HitKind::kNone && ray.hit == last_hit_[i] &&
                      std::abs(rate_mps) <= max_rate_mps_;
    if (!same) {
      samples_[i] = 0;
      m = RayMotion{};
    } else {
      // The robot's own velocity along the ray closes the range too.
      const double own_mps = o.forward_speed_mps * std::cos(ray.angle_rad) +
                             o.lateral_speed_mps * std::sin(ray.angle_rad);
      const double closing = -rate_mps;
      const double approach = closing - own_mps;
      if (samples_[i] == 0) {
        m.closing_mps = closing;
        m.approach_mps = approach;
      } else {
        m.closing_mps += filter_ * (closing - m.closing_mps);
        m.approach_mps += filter_ * (approach - m.approach_mps);
      }
      ++samples_[i];
      m.valid = samples_[i] >= 3;
    }
    last_range_m_[i] = ray.range_m;
    last_hit_[i] = ray.hit;
  }
  return motion_;
}

}  // namespace fleet::agent
