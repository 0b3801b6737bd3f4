// A speed profile along the robot's heading that keeps clear of the moving
// bodies a tracker reports (the neighbour sensor with `moving`): the path is
// the robot's heading line, the bodies keep their velocities, and a dynamic
// program over time, distance along the line and speed (the path-velocity
// decomposition of Kant and Zucker 1986) finds the profile that goes
// farthest in the horizon without the hull coming within the margin of a
// body's disc. When every profile touches one, the one that touches latest,
// and of those the slowest: a robot standing still is struck, it does not
// strike (sim/world/contact_fault.h). Pure: robot-frame values in, the first
// speed of the profile out.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace fleet::agent {

// A tracked body in the robot frame (x forward, y left).
struct TrackedDisc {
  Eigen::Vector2d position_m{Eigen::Vector2d::Zero()};
  Eigen::Vector2d velocity_mps{Eigen::Vector2d::Zero()};  // over the ground, robot frame
  double radius_m{};
};

struct SpeedProfileQuery {
  double half_extent_m{1.0};   // the square hull's half side
  double margin_m{0.3};        // kept between the hull and a disc
  double horizon_s{4.0};
  double step_s{0.25};         // the program's time step
  double speed_mps{};          // forward speed now
  double speed_step_mps{0.25};  // the speed grid; also the largest change per step speeding up
  double brake_steps{2};       // braking may change speed this many grid steps per time step
  double min_speed_mps{-0.5};  // reverse ...
  double max_speed_mps{2.0};   // ... to full speed
  double distance_bin_m{0.15};  // the distance grid
};

struct SpeedProfile {
  double speed_mps{};       // the profile's speed after its first step: what to command now
  double contact_s{};       // when the profile first touches a body; infinity: it does not
  double distance_m{};      // how far it goes in the horizon
};

SpeedProfile plan_speed_profile(const SpeedProfileQuery& query, const std::vector<TrackedDisc>& bodies);

}  // namespace fleet::agent
