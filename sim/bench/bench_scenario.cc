#include "sim/bench/bench_scenario.h"

#include <random>

namespace fleet::sim {

Scenario with_moving_obstacles(Scenario arena, int moving_count, uint64_t seed) {
  std::mt19937_64 random(seed);
  const double hx = 0.4 * arena.arena.size_x_m;
  const double hy = 0.4 * arena.arena.size_y_m;
  std::uniform_real_distribution<double> ux(-hx, hx);
  std::uniform_real_distribution<double> uy(-hy, hy);
  for (int i = 0; i < moving_count; ++i) {
    MovingObstacleSpec m;
    m.pattern = MovingPattern::kRandomWalk;
    m.region_min_m = {-hx, -hy};
    m.region_max_m = {hx, hy};
    const double x = ux(random);
    m.waypoints_m = {{x, uy(random)}};
    m.speed_mps = 1.0;
    m.half_extents_m = {1.0, 1.0, 1.0};
    m.seed = seed * 131 + static_cast<uint64_t>(i) + 1;
    arena.moving.push_back(m);
  }
  return arena;
}

}  // namespace fleet::sim
