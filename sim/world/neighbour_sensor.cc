#include "sim/world/neighbour_sensor.h"

#include <algorithm>
#include <cmath>

namespace fleet::sim {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;
// Keeps the neighbour streams apart from the scenario's other derived streams.
constexpr uint64_t kNeighbourSalt = 3ULL << 32;

}  // namespace

std::vector<NeighbourReading> neighbours_within(const std::vector<BeaconState>& robots, int self,
                                                double radius_m, double body_radius_m) {
  return neighbours_within(robots, self, radius_m, body_radius_m, {});
}

std::vector<NeighbourReading> neighbours_within(const std::vector<BeaconState>& robots, int self,
                                                double radius_m, double body_radius_m,
                                                const std::vector<TrackedBody>& moving) {
  std::vector<NeighbourReading> out;
  const BeaconState& me = robots[static_cast<size_t>(self)];
  const double c = std::cos(me.yaw_rad);
  const double s = std::sin(me.yaw_rad);
  const auto to_robot_frame = [c, s](const Eigen::Vector2d& v) {
    return Eigen::Vector2d(c * v.x() + s * v.y(), -s * v.x() + c * v.y());
  };
  for (size_t j = 0; j < robots.size(); ++j) {
    if (static_cast<int>(j) == self) continue;
    const Eigen::Vector2d d = robots[j].position_m - me.position_m;
    if (d.norm() > radius_m) continue;
    out.push_back({static_cast<int>(j), to_robot_frame(d), to_robot_frame(robots[j].velocity_mps), body_radius_m,
                   protocol::BodyKind::kRobot});
  }
  for (size_t j = 0; j < moving.size(); ++j) {
    const Eigen::Vector2d d = moving[j].position_m - me.position_m;
    if (d.norm() > radius_m) continue;
    out.push_back({static_cast<int>(j), to_robot_frame(d), to_robot_frame(moving[j].velocity_mps), moving[j].radius_m,
                   moving[j].kind});
  }
  std::sort(out.begin(), out.end(), [](const NeighbourReading& a, const NeighbourReading& b) {
    const double da = a.rel_position_m.squaredNorm();
    const double db = b.rel_position_m.squaredNorm();
    if (da != db) return da < db;
    const bool ra = a.kind == protocol::BodyKind::kRobot;
    const bool rb = b.kind == protocol::BodyKind::kRobot;
    return ra != rb ? ra : a.robot_id < b.robot_id;
  });
  return out;
}

NeighbourNoise::NeighbourNoise(const NeighbourSensorSpec& spec, uint64_t seed)
    : spec_(spec), random_(seed) {}

double NeighbourNoise::gauss() {
  const double u1 = 1.0 - random_.uniform(0.0, 1.0);  // (0, 1]: log is finite
  const double u2 = random_.uniform(0.0, 1.0);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

void NeighbourNoise::apply(std::vector<NeighbourReading>& readings) {
  const bool noisy = spec_.position_noise_sigma_m > 0.0 || spec_.velocity_noise_sigma_mps > 0.0;
  if (!noisy && spec_.dropout_prob <= 0.0) return;
  std::vector<NeighbourReading> kept;
  kept.reserve(readings.size());
  for (NeighbourReading r : readings) {
    const bool dropped = random_.uniform(0.0, 1.0) < spec_.dropout_prob;
    double n[4] = {0.0, 0.0, 0.0, 0.0};
    if (noisy) {
      for (double& v : n) v = gauss();
    }
    if (dropped) continue;
    r.rel_position_m += spec_.position_noise_sigma_m * Eigen::Vector2d(n[0], n[1]);
    r.velocity_mps += spec_.velocity_noise_sigma_mps * Eigen::Vector2d(n[2], n[3]);
    kept.push_back(r);
  }
  readings.swap(kept);
}

uint64_t neighbour_noise_seed(uint64_t scenario_seed, int robot_id) {
  return derive_seed(scenario_seed, kNeighbourSalt + static_cast<uint64_t>(robot_id));
}

}  // namespace fleet::sim
