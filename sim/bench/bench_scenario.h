// The benchmark world of issue "Fast enough for a real fleet": the thesis
// arena (120 static cubes and its walls of cubes) with N robots and M moving
// obstacles on seeded random walks.
#pragma once

#include "sim/scenario/scenario.h"

namespace fleet::sim {

// `arena`: the parsed thesis arena scenario, already resized to N robots.
Scenario with_moving_obstacles(Scenario arena, int moving_count, uint64_t seed);

}  // namespace fleet::sim
