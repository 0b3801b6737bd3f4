// summary.json (its fields: README "summary.json" and docs/architecture.md), built from plain values (the caller writes the file).
#pragma once

#include <string>
#include <vector>

#include "sim/runner/command_check.h"
#include "sim/world/robot_metrics.h"

namespace fleet::sim {

struct LatencyPercentiles {
  double p50_ms{};
  double p90_ms{};
  double p99_ms{};
  double max_ms{};
  int64_t samples{};
};

// Percentiles (nearest rank) of per-tick latencies; zeros when there are none.
LatencyPercentiles latency_percentiles(std::vector<float> samples_ms);

// Injected faults by kind (fault_bus.h); summary.json's `faults`.
struct FaultCounts {
  int64_t drop{};
  int64_t delay{};
  int64_t duplicate{};
  int64_t reorder{};
  int64_t freeze{};
  int64_t kill{};
  int64_t restart{};
};

struct RunFacts {
  std::string scenario;
  uint64_t seed{};
  std::string mode;
  std::string run_id;
  std::string controller;
  int64_t ticks{};
  double sim_time_s{};
  double wall_time_s{};
  std::string outcome;       // all_reached | timeout | aborted
  std::string abort_reason;  // empty unless aborted
  int64_t overruns{};        // realtime: control periods that overran
  int64_t resent_sensors{};  // lockstep: sensor messages re-sent to late agents
  LatencyPercentiles tick_latency_ms;  // lockstep: sensors out -> every command in
  double peak_rss_mb{};
  RejectionCounts rejected;
  FaultCounts faults;
};

// Pretty-printed JSON text of the summary.
std::string summary_json(const RunFacts& run, const std::vector<RobotMetrics>& robots);

}  // namespace fleet::sim
