// The one closed loop of a run, without messages or clocks: the World, each
// robot's sensing (rays with noise, the neighbour sensor) once per tick, the
// inputs, the control-period step, and the per-robot metrics with goal and
// stuck detection. fleet-sim (with agents or --inproc), --bench and the
// controller tests all step the world through it.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/scenario/scenario.h"
#include "sim/world/neighbour_sensor.h"
#include "sim/world/robot_metrics.h"
#include "sim/world/sensor_noise.h"
#include "sim/world/world.h"

namespace fleet::sim {

// What happened to a robot during one control period, in order.
struct LoopEvent {
  enum class Kind { kCollision, kStuck, kReached };
  Kind kind{};
  int robot_id{};
  Collision collision;  // kCollision only
};

class ClosedLoop {
 public:
  // `threads` >= 1: the World's workers for the per-robot queries (rays,
  // clearances); the results are the same for any count.
  explicit ClosedLoop(const Scenario& scenario, int threads = 1);

  const Scenario& scenario() const { return scenario_; }
  World& world() { return world_; }
  const World& world() const { return world_; }
  int robot_count() const { return world_.robot_count(); }
  // Physics steps per control period (control_rate_hz against dt_s).
  int substeps() const { return substeps_; }

  // Senses robot `id` for `tick`: the rays with the run's noise and the neighbour
  // reading. Once per tick: a second call in the same tick changes nothing (a
  // re-sent sensor message repeats the reading).
  void sense(int id, int64_t tick);
  // sense() for each of `ids`, the rays of all of them cast at once on the
  // World's threads (the noise then drawn in id order, as sense() would).
  void sense_all(const std::vector<int>& ids, int64_t tick);
  // The latest reading (what a robot that reached its goal keeps showing).
  const std::vector<RayHit>& rays(int id) const { return rays_[static_cast<size_t>(id)]; }
  const std::vector<NeighbourReading>& neighbours(int id) const { return neighbours_[static_cast<size_t>(id)]; }

  void set_input(int id, const RobotInput& input) { world_.set_robot_input(id, input); }
  // One control period: the physics substeps, then each robot's metrics.
  const std::vector<LoopEvent>& advance();

  RobotMetrics& metrics(int id) { return metrics_[static_cast<size_t>(id)]; }
  const RobotMetrics& metrics(int id) const { return metrics_[static_cast<size_t>(id)]; }
  const std::vector<RobotMetrics>& all_metrics() const { return metrics_; }
  bool all_reached() const;
  int reached_count() const;

 private:
  void sense_neighbours(int id, int64_t tick);
  void apply_noise(int id);

  const Scenario& scenario_;
  World world_;
  int substeps_;
  std::vector<RobotMetrics> metrics_;
  std::vector<SensorNoise> noise_;
  std::vector<NeighbourNoise> neighbour_noise_;
  std::vector<std::vector<RayHit>> rays_;
  std::vector<std::vector<NeighbourReading>> neighbours_;
  std::vector<int64_t> sensed_tick_;
  std::vector<BeaconState> beacons_;
  std::vector<TrackedBody> tracked_;  // moving obstacles for the tracker, with beacons_
  int64_t beacons_tick_{-1};
  std::vector<std::pair<int, double>> pedestrian_gaps_;  // scratch
  std::vector<std::vector<RayHit>> all_hits_;            // sense_all's, reused
  std::vector<double> clearances_;                       // advance's, reused
  std::vector<LoopEvent> events_;
};

}  // namespace fleet::sim
