// One world frame as plain values: what the renderer draws. Built from a
// fleet::world_state_t by frame_decode.h; nothing else sees LCM types.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "protocol/wire_enums.h"

namespace fleet::render {

using BodyKind = protocol::BodyKind;

struct Body {
  int id{};
  BodyKind kind{BodyKind::kStatic};
  Eigen::Vector3f center_m{Eigen::Vector3f::Zero()};
  float yaw_rad{};
  Eigen::Vector3f half_extents_m{Eigen::Vector3f::Zero()};
};

struct Ray {
  float angle_rad{};    // robot frame, CCW positive
  float max_range_m{};
  float range_m{};      // measured from the robot centre
  int8_t hit_kind{};    // fleet::ray_reading_t::HIT_*
  bool active{};        // its bit is set in the robot's active_rays_mask
};

using RobotStatus = protocol::RobotStatus;

struct Robot {
  int id{};
  RobotStatus status{RobotStatus::kRunning};
  int8_t behavior{};          // fleet::robot_command_t::BEHAVIOR_*
  Eigen::Vector2f goal_m{Eigen::Vector2f::Zero()};
  float speed_mps{};
  std::vector<Ray> rays;
  bool has_body{};            // false when the frame carries no KIND_ROBOT body with this id
  Body body;                  // pose and size, from the KIND_ROBOT body
};

struct Frame {
  int64_t tick{};
  double sim_time_s{};
  std::string scenario;
  float arena_x_m{};  // full extents, centred on the origin
  float arena_y_m{};
  std::vector<Body> bodies;   // static and moving obstacles, pedestrians (robots are in `robots`)
  std::vector<Robot> robots;  // ordered by id
  // fleet-render --diff: the other run's robot bodies at the same tick, drawn as ghosts.
  std::vector<Body> ghosts;
  // Robots whose at-fault contact episode began since the frame before (FLEET_EVENTS).
  std::vector<int> at_fault_robots;
};

}  // namespace fleet::render
