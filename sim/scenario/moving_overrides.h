// Changing a scenario's moving obstacles from the command line (fleet-sim
// --moving / --obstacle-speed / --moving-kind, used by tools/fleet stress and the benchmarks).
#pragma once

#include <cstdint>
#include <string>

#include "sim/scenario/scenario.h"

namespace fleet::sim {

// Keeps the first `count` moving obstacles; when the scenario has fewer, adds
// seeded random walkers (half-extent 1 m, 1 m/s) inside the middle 80 % of the
// arena, each starting at least 4 m from every robot start and goal and
// outside every static box (they are static-aware).
void set_moving_count(Scenario& scenario, int count, uint64_t seed);

// Every moving obstacle moves at `speed_mps`.
void set_moving_speed(Scenario& scenario, double speed_mps);

// How every moving obstacle moves (fleet-sim --moving-kind, tools/fleet stress
// --moving-kind): blind (pass_through: true), static_aware (the default of a
// path) or social_force (a pedestrian of radius half_extents x following the
// same path's targets).
enum class MovingKind { kBlind, kStaticAware, kSocialForce };
// "blind" | "static_aware" | "social_force"; false for anything else.
bool parse_moving_kind(const std::string& text, MovingKind* kind);
void set_moving_kind(Scenario& scenario, MovingKind kind);

// The neighbour sensor on (with the scenario's settings, else its defaults)
// and reporting the moving obstacles too (fleet-sim --track-moving).
void track_moving(Scenario& scenario);

}  // namespace fleet::sim
