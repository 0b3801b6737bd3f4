// Synthetic observations for controller tests: a robot at the origin with the
// world's default rays, and helpers to put a hit on one ray.
#pragma once

#include <stdexcept>
#include <string>

#include "agent/controller/controller_params.h"
#include "agent/controller/observation.h"
#include "protocol/sensor_layout.h"
#include "tests/agent/world_harness.h"

namespace fleet::agent::testing {

// The fleet controller without its map and ways (plan = 0): what its reactive
// rules do, which it also falls back on when no way exists.
inline ControllerParams reactive_fleet_params() {
  ControllerParams params;
  params.plan = false;
  return params;
}

// Robot at the origin, yaw 0, at rest, goal straight ahead 20 m away, nothing seen.
inline Observation clear_observation() {
  Observation o;
  o.goal_x_m = 20.0;
  o.rays = default_rays();
  return o;
}

inline Observation& hit(Observation& o, int sensor, double range_m,
                        HitKind kind = HitKind::kStatic) {
  o.rays[sensor].range_m = range_m;
  o.rays[sensor].hit = kind;
  return o;
}

// The message of the std::invalid_argument that f throws, or "no exception".
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no exception";
}

}  // namespace fleet::agent::testing
