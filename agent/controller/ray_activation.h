// Which rays are under their thresholds, and checks of what the world sends.
#pragma once

#include <cstdint>
#include <vector>

#include "agent/controller/observation.h"
#include "agent/controller/thresholds.h"

namespace fleet::agent {

// Bit i set: ray i hit something closer than its threshold for that hit kind.
// Requires the rays in sensor_layout order (see check_observation).
uint32_t active_mask(const Thresholds& thresholds, const std::vector<RayReading>& rays);

// Bit i set: ray i is active and its hit is a robot or a moving obstacle.
uint32_t dynamic_mask(const Thresholds& thresholds, const std::vector<RayReading>& rays);

// Throws std::invalid_argument for a non-finite pose, velocity, goal or ray,
// or a ray count other than kSensorCount.
void check_observation(const Observation& observation);

}  // namespace fleet::agent
