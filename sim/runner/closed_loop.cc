#include "sim/runner/closed_loop.h"

#include <algorithm>
#include <cmath>

#include "sim/scenario/seeded_random.h"

namespace fleet::sim {
namespace {

constexpr uint64_t kNoiseSaltBase = 0x6e6f697300000000ULL;  // "nois" << 32: robot i's ray noise
// Pedestrians farther than this from a robot do not count for its minimum distance (summary.json: null).
constexpr double kPedestrianWatch_m = 5.0;

}  // namespace

ClosedLoop::ClosedLoop(const Scenario& scenario, int threads)
    : scenario_(scenario),
      world_(scenario, threads),
      substeps_(std::max(1, static_cast<int>(std::lround(1.0 / (scenario.stepping.control_rate_hz * world_.dt_s()))))) {
  const int n = world_.robot_count();
  for (int i = 0; i < n; ++i) {
    const RobotSpec& robot = scenario.robots[static_cast<size_t>(i)];
    metrics_.emplace_back(robot.start_m, robot.goal_m, StuckRule{});
    if (world_.has_pedestrians()) metrics_.back().enable_pedestrians(scenario.pedestrians.personal_space_m);
    noise_.emplace_back(scenario.sensors.noise_sigma_m, scenario.sensors.dropout_prob,
                        derive_seed(scenario.seed, kNoiseSaltBase + static_cast<uint64_t>(i)));
    neighbour_noise_.emplace_back(scenario.sensors.neighbours, neighbour_noise_seed(scenario.seed, i));
  }
  rays_.resize(static_cast<size_t>(n));
  neighbours_.resize(static_cast<size_t>(n));
  sensed_tick_.assign(static_cast<size_t>(n), -1);
}

void ClosedLoop::sense(int id, int64_t tick) {
  const size_t i = static_cast<size_t>(id);
  if (sensed_tick_[i] == tick) return;
  sensed_tick_[i] = tick;
  world_.cast_rays(id, rays_[i]);
  apply_noise(id);
  sense_neighbours(id, tick);
}

void ClosedLoop::sense_all(const std::vector<int>& ids, int64_t tick) {
  if (world_.threads() <= 1 || ids.size() < 2) {
    for (int id : ids) sense(id, tick);
    return;
  }
  world_.cast_rays_all(all_hits_);
  for (int id : ids) {
    const size_t i = static_cast<size_t>(id);
    if (sensed_tick_[i] == tick) continue;
    sensed_tick_[i] = tick;
    rays_[i].swap(all_hits_[i]);
    apply_noise(id);
    sense_neighbours(id, tick);
  }
}

void ClosedLoop::apply_noise(int id) {
  const size_t i = static_cast<size_t>(id);
  std::vector<RayHit>& hits = rays_[i];
  const auto& layout = scenario_.sensors.rays;
  for (size_t k = 0; k < hits.size(); ++k) {
    const NoisyRange reading = noise_[i].apply(hits[k].range_m, hits[k].hit, layout[k].max_range_m);
    hits[k].range_m = reading.range_m;
    if (!reading.hit) hits[k].hit = false;
  }
}

void ClosedLoop::sense_neighbours(int id, int64_t tick) {
  const NeighbourSensorSpec& spec = scenario_.sensors.neighbours;
  if (!spec.enabled) return;
  if (beacons_tick_ != tick) {  // every robot's state once per tick
    beacons_.resize(static_cast<size_t>(robot_count()));
    for (size_t j = 0; j < beacons_.size(); ++j) {
      const RobotPose p = world_.robot_pose(static_cast<int>(j));
      beacons_[j] = {p.position_m, p.yaw_rad, p.velocity_mps};
    }
    if (spec.moving) world_.tracked_moving(tracked_);
    beacons_tick_ = tick;
  }
  const Eigen::Vector3d& half = scenario_.robot_body.half_extents_m;
  auto& readings = neighbours_[static_cast<size_t>(id)];
  readings = neighbours_within(beacons_, id, spec.radius_m, std::hypot(half.x(), half.y()), tracked_);
  neighbour_noise_[static_cast<size_t>(id)].apply(readings);
}

const std::vector<LoopEvent>& ClosedLoop::advance() {
  events_.clear();
  for (int s = 0; s < substeps_; ++s) {
    world_.step();
    for (const Collision& c : world_.collisions()) {
      metrics_[static_cast<size_t>(c.robot_id)].on_collision(c.other.kind, c.at_fault);
      events_.push_back({LoopEvent::Kind::kCollision, c.robot_id, c});
    }
  }
  world_.clearance_all(clearances_);  // on the World's threads when it has them
  for (int id = 0; id < world_.robot_count(); ++id) {
    RobotMetrics& m = metrics_[static_cast<size_t>(id)];
    const RobotPose pose = world_.robot_pose(id);
    if (m.on_moved(pose.position_m, world_.sim_time_s())) events_.push_back({LoopEvent::Kind::kStuck, id, {}});
    m.on_clearance(clearances_[static_cast<size_t>(id)]);
    if (world_.has_pedestrians()) {
      // The nearest pedestrian within kPedestrianWatch_m counts for the minimum distance.
      world_.pedestrians_near(id, std::max(kPedestrianWatch_m, scenario_.pedestrians.personal_space_m),
                              pedestrian_gaps_);
      m.on_pedestrians(pedestrian_gaps_, substeps_ * world_.dt_s());
    }
    const RobotSpec& spec = scenario_.robots[static_cast<size_t>(id)];
    if (!m.reached() && (pose.position_m - spec.goal_m).norm() <= scenario_.goal_radius_m) {
      m.on_reached(world_.sim_time_s());
      events_.push_back({LoopEvent::Kind::kReached, id, {}});
    }
  }
  return events_;
}

bool ClosedLoop::all_reached() const {
  return std::all_of(metrics_.begin(), metrics_.end(), [](const RobotMetrics& m) { return m.reached(); });
}

int ClosedLoop::reached_count() const {
  return static_cast<int>(std::count_if(metrics_.begin(), metrics_.end(), [](const RobotMetrics& m) { return m.reached(); }));
}

}  // namespace fleet::sim
