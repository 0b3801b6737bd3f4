// Benchmarks of the world without LCM: our World with the agent library's
// controllers called in-process, and a bare ODE loop over the same bodies and
// rays with nothing of ours, as the baseline of the same run.
#pragma once

#include <string>
#include <vector>

#include "sim/scenario/scenario.h"
#include "sim/world/world.h"

namespace fleet::bench {

struct BenchResult {
  int robots{};
  int64_t ticks{};
  double wall_s{};
  double cpu_s{};  // of the whole process (every thread) over the same ticks
  std::vector<sim::RobotPose> final_poses;  // the world alone: every robot's after the last tick
  double ticks_per_s() const { return wall_s > 0.0 ? ticks / wall_s : 0.0; }
};

// Sense -> controller -> apply -> step -> metrics, as fleet-sim does per tick.
// With threads > 1 the world's per-robot work (rays, clearances, metrics) and
// the in-process controllers run on the world's pool, each robot's results at
// its index: the same run, bit for bit, as threads = 1.
BenchResult bench_world_alone(const sim::Scenario& scenario, const std::string& controller, int64_t ticks,
                              int threads = 1);

// The same boxes, robots and rays stepped by raw ODE calls (constant forces).
BenchResult bench_bare_ode(const sim::Scenario& scenario, int64_t ticks);

}  // namespace fleet::bench
