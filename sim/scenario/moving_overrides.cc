#include "sim/scenario/moving_overrides.h"

#include "sim/scenario/seeded_random.h"
#include "sim/scenario/static_clearance.h"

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
  // Salts of the streams of --moving's walkers (seeded_random.h): the starts, then one per walker.
  constexpr uint64_t kStartsSalt = 0x6d6f76696e67ULL;  // "moving"
  constexpr uint64_t kWalkSaltBase = 0x77616c6b00000000ULL;  // "walk" << 32
  SeededRandom random(derive_seed(seed, kStartsSalt));
  const double hx = 0.4 * scenario.arena.size_x_m;
  const double hy = 0.4 * scenario.arena.size_y_m;
  constexpr double kKeepOutM = 4.0;
  const Eigen::Vector3d half_extents{1.0, 1.0, 1.0};
  // Static-aware walkers start outside the static boxes (a start inside one would never find a clear target).
  const StaticClearance statics(scenario.boxes);
  for (int i = static_cast<int>(scenario.moving.size()), tries = 0; i < count && tries < 100000; ++tries) {
    const double x = random.uniform(-hx, hx);
    const Eigen::Vector2d start(x, random.uniform(-hy, hy));
    if (!clear_of_robots(scenario, start, kKeepOutM)) continue;
    if (!statics.clear(start, start, half_extents)) continue;
    MovingObstacleSpec m;
    m.pattern = MovingPattern::kRandomWalk;
    m.region_min_m = {-hx, -hy};
    m.region_max_m = {hx, hy};
    m.waypoints_m = {start};
    m.speed_mps = 1.0;
    m.half_extents_m = half_extents;
    m.seed = derive_seed(seed, kWalkSaltBase + static_cast<uint64_t>(i));
    scenario.moving.push_back(m);
    ++i;
  }
}

void set_moving_speed(Scenario& scenario, double speed_mps) {
  for (MovingObstacleSpec& m : scenario.moving) m.speed_mps = speed_mps;
}

bool parse_moving_kind(const std::string& text, MovingKind* kind) {
  if (text == "blind") {
    *kind = MovingKind::kBlind;
  } else if (text == "static_aware") {
    *kind = MovingKind::kStaticAware;
  } else if (text == "social_force") {
    *kind = MovingKind::kSocialForce;
  } else {
    return false;
  }
  return true;
}

void set_moving_kind(Scenario& scenario, MovingKind kind) {
  for (MovingObstacleSpec& m : scenario.moving) {
    m.pass_through = kind == MovingKind::kBlind;
    m.social_force = kind == MovingKind::kSocialForce;
  }
}

void track_moving(Scenario& scenario) {
  scenario.sensors.neighbours.enabled = true;
  scenario.sensors.neighbours.moving = true;
}

}  // namespace fleet::sim
