// Plain values the controller sees and produces: no LCM, no ODE, no clock.
// Frames follow REP-103: world x/y on the ground, z up, yaw counter-clockwise;
// robot frame x forward, y left.
#pragma once

#include <cstdint>
#include <vector>

#include "protocol/wire_enums.h"

namespace fleet::agent {

// What a ray hit (the message's ray_reading_t::HIT_*).
using HitKind = protocol::HitKind;

struct RayReading {
  double angle_rad{};    // direction in the robot frame, CCW positive
  double max_range_m{};  // reach from the robot centre
  double range_m{};      // measured from the robot centre; max_range_m when nothing hit
  HitKind hit{HitKind::kNone};
};

// What the neighbour sensor reports: another robot or (with the scenario's
// `sensors.neighbours.moving`) a moving obstacle or pedestrian, in the robot frame.
struct Neighbour {
  int robot_id{};     // a robot's id, or a moving obstacle's index
  double rel_x_m{};   // its centre minus ours
  double rel_y_m{};
  double vx_mps{};    // its own velocity over the ground
  double vy_mps{};
  double radius_m{};  // disc around its footprint
  protocol::BodyKind kind{protocol::BodyKind::kRobot};
};

struct Observation {
  double x_m{};
  double y_m{};
  double yaw_rad{};
  double forward_speed_mps{};  // robot-frame x velocity
  double lateral_speed_mps{};  // robot-frame y velocity
  double yaw_rate_radps{};
  double goal_x_m{};
  double goal_y_m{};
  std::vector<RayReading> rays;  // in the canonical order of sensor_layout.h
  std::vector<Neighbour> neighbours;  // empty without the scenario's neighbour sensor
};

// Thesis behaviors (the message's robot_command_t::BEHAVIOR_*).
using Behavior = protocol::Behavior;

struct Command {
  double forward_force_n{};   // at the centre, along robot x
  double turn_force_n{};      // at the front lever, along robot y (+ turns left)
  double linear_damping{};    // [1/s], applied by the world
  Behavior behavior{Behavior::kStop};
  uint32_t active_rays_mask{};  // bit i: ray i under its threshold
};

}  // namespace fleet::agent
