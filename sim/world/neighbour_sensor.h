// The neighbour sensor: what a radio beacon on every robot tells the others,
// and, with `moving`, what a tracker tells of the moving obstacles.
// Pure: robot states in, readings out; noise and dropout from the receiving
// robot's own seeded stream (separate from its ray noise), so lockstep runs
// stay identical and enabling the sensor does not change the rays.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "protocol/wire_enums.h"
#include "sim/scenario/scenario.h"
#include "sim/scenario/seeded_random.h"

namespace fleet::sim {

// One robot as the beacons see it: world frame.
struct BeaconState {
  Eigen::Vector2d position_m{Eigen::Vector2d::Zero()};
  double yaw_rad{};
  Eigen::Vector2d velocity_mps{Eigen::Vector2d::Zero()};
};

// One moving obstacle or pedestrian as the tracker sees it: world frame.
struct TrackedBody {
  protocol::BodyKind kind{protocol::BodyKind::kMoving};  // kMoving or kPedestrian
  Eigen::Vector2d position_m{Eigen::Vector2d::Zero()};
  Eigen::Vector2d velocity_mps{Eigen::Vector2d::Zero()};
  double radius_m{};  // centre to the farthest point of its footprint
};

// One reported neighbour, in the receiving robot's frame (REP-103: x forward, y left).
struct NeighbourReading {
  int robot_id{};  // robot id; a moving obstacle's index for the other kinds
  Eigen::Vector2d rel_position_m{Eigen::Vector2d::Zero()};  // its centre minus ours
  Eigen::Vector2d velocity_mps{Eigen::Vector2d::Zero()};    // its own velocity over the ground
  double radius_m{};
  protocol::BodyKind kind{protocol::BodyKind::kRobot};
};

// Every robot other than `self` whose centre lies within radius_m of self's
// centre (inclusive), nearest first (ties by id), without noise. O(N) per
// robot, O(N^2) per tick: fine for the suite's fleets of up to ~100 robots
// (the body grid could narrow it if fleets grow).
std::vector<NeighbourReading> neighbours_within(const std::vector<BeaconState>& robots, int self,
                                                double radius_m, double body_radius_m);

// Every robot other than `self` and every tracked body whose centre lies
// within radius_m of self's centre (inclusive), nearest first (ties: robots
// before moving bodies, then by id), without noise.
std::vector<NeighbourReading> neighbours_within(const std::vector<BeaconState>& robots, int self,
                                                double radius_m, double body_radius_m,
                                                const std::vector<TrackedBody>& moving);

// Noise and dropout of one robot's neighbour readings.
class NeighbourNoise {
 public:
  NeighbourNoise(const NeighbourSensorSpec& spec, uint64_t seed);

  // Drops each reading with dropout_prob and adds Gaussian noise to the rest
  // (per axis, position and velocity); the same number of draws per reading
  // whatever is dropped.
  void apply(std::vector<NeighbourReading>& readings);

 private:
  double gauss();  // standard normal (Box-Muller on our own uniforms)

  NeighbourSensorSpec spec_;
  SeededRandom random_;
};

// The seed of robot `robot_id`'s neighbour stream.
uint64_t neighbour_noise_seed(uint64_t scenario_seed, int robot_id);

}  // namespace fleet::sim
