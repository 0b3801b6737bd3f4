// Geometry of the rays against the goal and the hull, for the fleet
// controller's final approach and its on-the-spot turns. Pure functions.
#pragma once

#include <cstdint>
#include <vector>

#include "agent/controller/controller_params.h"
#include "agent/controller/observation.h"

namespace fleet::agent {

// Bits (sensor_layout order) of the rays whose static hit lies at the goal's
// distance minus margin_m or beyond it, measured along the goal direction: such
// a hit is behind the goal (a goal on an obstacle's face), not between the
// robot and the goal.
uint32_t behind_goal_mask(const Observation& observation, double margin_m);

// Free distance from the hull along the front ray; the ray's reach minus the
// hull when it saw nothing.
double front_clearance_m(const ControllerParams& params, const Observation& observation);

// True when the corners can sweep round on the spot: every hit of the front and
// the four diagonal rays is farther than robot_radius_m + turn_room_m.
bool room_to_turn(const ControllerParams& params, const Observation& observation);

}  // namespace fleet::agent
