// Changing a scenario's moving obstacles from the command line (fleet-sim
// --moving / --obstacle-speed, used by tools/fleet stress and the benchmarks).
#pragma once

#include <cstdint>

#include "sim/scenario/scenario.h"

namespace fleet::sim {

// Keeps the first `count` moving obstacles; when the scenario has fewer, adds
// seeded random walkers (half-extent 1 m, 1 m/s) inside the middle 80 % of the
// arena, each starting at least 4 m from every robot start and goal.
void set_moving_count(Scenario& scenario, int count, uint64_t seed);

// Every moving obstacle moves at `speed_mps`.
void set_moving_speed(Scenario& scenario, double speed_mps);

}  // namespace fleet::sim
