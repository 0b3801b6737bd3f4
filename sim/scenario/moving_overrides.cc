#include "sim/scenario/moving_overrides.h"

#include <random>

namespace fleet::sim {
namespace {

bool clear_of_robots(const Scenario& scenario, const Eigen::Vector2d& p, double margin_m) {
  for (const RobotSpec& robot : scenario.robots) {
    if ((robot.start_m - p).norm() < margin_m || (robot.goal_m - p).norm() < margin_m) return false;
  }
  return true;
}

}  // namespace

void set_moving_count(Scenario& scenario, int count, uint64_t seed) {
  if (count <= static_cast<int>(scenario.moving.size())) {
    scenario.moving.resize(static_cast<size_t>(std::max(count, 0)));
    return;
  }
  std::mt19937_64 random(seed * 0x9e3779b97f4a7c15ULL + 17);
  const double hx = 0.4 * scenario.arena.size_x_m;
  const double hy = 0.4 * scenario.arena.size_y_m;
  std::uniform_real_distribution<double> ux(-hx, hx);
  std::uniform_real_distribution<double> uy(-hy, hy);
  constexpr double kKeepOutM = 4.0;
  for (int i = static_cast<int>(scenario.moving.size()), tries = 0; i < count && tries < 100000; ++tries) {
    const double x = ux(random);
    const Eigen::Vector2d start(x, uy(random));
    if (!clear_of_robots(scenario, start, kKeepOutM)) continue;
    MovingObstacleSpec m;
    m.pattern = MovingPattern::kRandomWalk;
    m.region_min_m = {-hx, -hy};
    m.region_max_m = {hx, hy};
    m.waypoints_m = {start};
    m.speed_mps = 1.0;
    m.half_extents_m = {1.0, 1.0, 1.0};
    m.seed = seed * 131 + static_cast<uint64_t>(i) + 1;
    scenario.moving.push_back(m);
    ++i;
  }
}

void set_moving_speed(Scenario& scenario, double speed_mps) {
  for (MovingObstacleSpec& m : scenario.moving) m.speed_mps = speed_mps;
}

}  // namespace fleet::sim
