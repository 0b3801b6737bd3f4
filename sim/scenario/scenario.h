// A scenario as plain values: what the world is built from. Parsing lives in
// scenario_parser.h; generators are expanded at parse time, so `boxes` holds
// every static box of the run. Units SI, frames REP-103 (x, y on the ground, z
// up, yaw counter-clockwise); the thesis' (x, z) ground plane maps to our (x, y).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/scenario/fault_spec.h"

namespace fleet::sim {

struct ArenaSpec {
  double size_x_m{60.0};       // full extent of the floor along x, centred on the origin
  double size_y_m{60.0};
  bool walls{true};            // four boundary walls just inside the extent
  double wall_height_m{2.0};
  double wall_thickness_m{1.0};
};

struct BoxSpec {
  Eigen::Vector3d center_m{Eigen::Vector3d::Zero()};  // z: centre height; a box resting on the floor has z = half z
  Eigen::Vector3d half_extents_m{Eigen::Vector3d::Ones()};
  double yaw_rad{0.0};
};

enum class MovingPattern { kBackAndForth, kLoop, kRandomWalk };

struct MovingObstacleSpec {
  MovingPattern pattern{MovingPattern::kBackAndForth};
  // back-and-forth: >= 2 points, there and back; loop: >= 2, closed; random walk: empty
  // (starts at the region centre) or 1 point, its start
  std::vector<Eigen::Vector2d> waypoints_m;
  Eigen::Vector2d region_min_m{Eigen::Vector2d::Zero()};  // random walk region
  Eigen::Vector2d region_max_m{Eigen::Vector2d::Zero()};
  double speed_mps{1.0};
  Eigen::Vector3d half_extents_m{0.5, 0.5, 0.5};
  // random walk; 0 = derived from scenario seed and index (the parser always sets it)
  uint64_t seed{0};
  // false (static-aware, the default): the path keeps clear of static boxes
  // and the obstacle gives way to other moving obstacles; true: blind, it
  // moves through everything (docs/scenarios.md "Moving obstacles").
  bool pass_through{false};
  // true: a pedestrian, driven by the social force model (sim/world/social_force.h)
  // towards its path's targets; half_extents_m.x() is its radius.
  bool social_force{false};
  // A pedestrian walking in a group (the `group` key): the index in
  // Scenario::moving of the group's first member, whose path chooses the
  // targets all members walk to; the members are group_leader ..
  // group_leader + group_size - 1. -1: alone.
  int group_leader{-1};
  int group_size{1};
};

// What every pedestrian of the run shares (the `pedestrians` key).
struct PedestrianOptions {
  bool sees_robots{true};         // false: the oblivious crowd, robots do not repel it
  double personal_space_m{0.5};   // beyond the body: a pedestrian closer to a robot's hull intrudes
  double robot_sidestep{5.0};     // SocialForceParams::robot_sidestep: 0 = Helbing and Molnar's plain potential
};

struct RobotSpec {
  Eigen::Vector2d start_m{Eigen::Vector2d::Zero()};
  double start_yaw_rad{0.0};
  Eigen::Vector2d goal_m{Eigen::Vector2d::Zero()};
  std::string controller;                        // empty: the run's default
  std::map<std::string, double> controller_params;  // overrides, names as fleet-agent --help lists
};

struct RaySpec {
  std::string name;        // one of protocol/sensor_layout.h names for the thesis controller
  double angle_rad{0.0};   // in the robot frame, CCW positive
  double max_range_m{5.0};
};

// A radio beacon: every other robot within radius_m (centre to centre), with
// its position and velocity in the receiving robot's frame.
struct NeighbourSensorSpec {
  bool enabled{false};                 // false: no `sensors.neighbours` key, nothing reported
  double radius_m{15.0};
  double position_noise_sigma_m{0.0};  // Gaussian, per axis
  double velocity_noise_sigma_mps{0.0};
  double dropout_prob{0.0};            // probability one neighbour is missing from one reading
  // Also report the moving obstacles and pedestrians within radius_m (what a
  // tracker on the robot would give: position, velocity, footprint disc).
  bool moving{false};
};

struct SensorSpec {
  std::vector<RaySpec> rays;     // default: the seven thesis sensors
  double height_m{0.5};          // sensor plane height above the floor
  double noise_sigma_m{0.0};     // Gaussian range noise
  double dropout_prob{0.0};      // probability a ray reports nothing
  NeighbourSensorSpec neighbours;
};

struct RobotBodySpec {
  Eigen::Vector3d half_extents_m{1.0, 1.0, 1.0};  // the thesis robot: CreateCube(StartPoint, 1)
  double mass_kg{10.0};
};

struct SteppingSpec {
  double dt_s{1.0 / 60.0};
  double control_rate_hz{60.0};  // commands per simulated second (realtime mode paces on it)
  double max_time_s{120.0};
};

struct Scenario {
  std::string name;
  std::string description;
  uint64_t seed{1};
  ArenaSpec arena;
  std::vector<BoxSpec> boxes;
  std::vector<MovingObstacleSpec> moving;
  PedestrianOptions pedestrians;
  std::vector<RobotSpec> robots;
  SensorSpec sensors;
  RobotBodySpec robot_body;
  SteppingSpec stepping;
  double goal_radius_m{2.0};  // a robot within this distance of its goal has reached it
  double start_jitter_m{0.0};  // every start moved uniformly within +-this in x and y, by the seed
  std::vector<FaultSpec> faults;  // `faults:`, then fleet-sim --fault (fault_spec.h)
  // 0: the random static generators as the seed draws them; k > 0: the k-th
  // redraw, because the earlier ones blocked a robot (docs/scenarios.md, Seeds).
  int layout_draw{0};
};

}  // namespace fleet::sim
