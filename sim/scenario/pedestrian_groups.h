// Pedestrian groups (the `group` key of a moving obstacle with motion:
// social_force, docs/scenarios.md "Groups"): one entry becomes `size`
// pedestrians that walk to the first member's targets side by side. Pure.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "sim/scenario/scenario.h"

namespace fleet::sim {

struct GroupSpec {
  int size{2};
  double spacing_m{0.8};  // centre to centre, between neighbours in the starting line
};

// Member k's offset from the entry's start: 0, +s, -s, +2s, -2s, ... along the
// left normal of its first leg (+y for a random walk, whose first leg is drawn).
std::vector<Eigen::Vector2d> group_offsets_m(const MovingObstacleSpec& entry, const GroupSpec& group);

// The members: member 0 is `entry` itself, member k is `entry` shifted by its
// offset (every waypoint of a path; the start of a random walk, which keeps
// its region) with a seed of its own (derive_seed(entry.seed, k)); all carry
// group_leader = `first_index` (where member 0 will sit in Scenario::moving)
// and group_size. The shifted paths are what the members walk when
// --moving-kind turns them into path obstacles: side by side.
std::vector<MovingObstacleSpec> group_members(const MovingObstacleSpec& entry, const GroupSpec& group,
                                              int first_index);

}  // namespace fleet::sim
