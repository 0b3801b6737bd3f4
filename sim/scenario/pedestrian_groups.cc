#include "sim/scenario/pedestrian_groups.h"

#include "sim/scenario/seeded_random.h"

namespace fleet::sim {

std::vector<Eigen::Vector2d> group_offsets_m(const MovingObstacleSpec& entry, const GroupSpec& group) {
  Eigen::Vector2d left{0.0, 1.0};
  if (entry.pattern != MovingPattern::kRandomWalk && entry.waypoints_m.size() >= 2) {
    const Eigen::Vector2d leg = entry.waypoints_m[1] - entry.waypoints_m[0];
    if (leg.norm() > 1e-9) left = Eigen::Vector2d(-leg.y(), leg.x()) / leg.norm();
  }
  std::vector<Eigen::Vector2d> offsets;
  for (int k = 0; k < group.size; ++k) {
    const int rank = (k + 1) / 2;
    const double side = k % 2 == 1 ? 1.0 : -1.0;
    offsets.push_back(static_cast<double>(rank) * side * group.spacing_m * left);
  }
  return offsets;
}

std::vector<MovingObstacleSpec> group_members(const MovingObstacleSpec& entry, const GroupSpec& group,
                                              int first_index) {
  const std::vector<Eigen::Vector2d> offsets = group_offsets_m(entry, group);
  std::vector<MovingObstacleSpec> members;
  for (int k = 0; k < group.size; ++k) {
    MovingObstacleSpec m = entry;
    m.group_leader = first_index;
    m.group_size = group.size;
    if (k > 0) {
      const Eigen::Vector2d& d = offsets[static_cast<size_t>(k)];
      if (m.pattern == MovingPattern::kRandomWalk) {
        const Eigen::Vector2d start =
            m.waypoints_m.empty() ? Eigen::Vector2d(0.5 * (m.region_min_m + m.region_max_m)) : m.waypoints_m.front();
        m.waypoints_m = {start + d};
      } else {
        for (Eigen::Vector2d& w : m.waypoints_m) w += d;
      }
      m.seed = derive_seed(entry.seed, static_cast<uint64_t>(k));
    }
    members.push_back(m);
  }
  return members;
}

}  // namespace fleet::sim
