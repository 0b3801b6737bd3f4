#include "sim/runner/run_summary.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

namespace fleet::sim {
namespace {

// JSON has no infinity: a robot that never came near anything reports null.
nlohmann::ordered_json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

double round_to(double value, double step) { return std::round(value / step) * step; }

// {static, moving, robot} of one per-kind count.
nlohmann::ordered_json by_kind(const RobotMetrics& m, int (RobotMetrics::*count)(BodyKind) const) {
  return {{"static", (m.*count)(BodyKind::kStatic)},
          {"moving", (m.*count)(BodyKind::kMoving)},
          {"robot", (m.*count)(BodyKind::kRobot)}};
}

}  // namespace

LatencyPercentiles latency_percentiles(std::vector<float> samples_ms) {
  LatencyPercentiles p;
  if (samples_ms.empty()) return p;
  std::sort(samples_ms.begin(), samples_ms.end());
  const auto rank = [&samples_ms](double q) {
    const size_t i = static_cast<size_t>(std::ceil(q * static_cast<double>(samples_ms.size()))) - 1;
    return static_cast<double>(samples_ms[std::min(i, samples_ms.size() - 1)]);
  };
  p.p50_ms = rank(0.50);
  p.p90_ms = rank(0.90);
  p.p99_ms = rank(0.99);
  p.max_ms = samples_ms.back();
  p.samples = static_cast<int64_t>(samples_ms.size());
  return p;
}

std::string summary_json(const RunFacts& run, const std::vector<RobotMetrics>& robots) {
  nlohmann::ordered_json rejected = nlohmann::ordered_json::object();
  for (int i = 1; i < static_cast<int>(Rejection::kCount); ++i) {
    rejected[rejection_name(static_cast<Rejection>(i))] = run.rejected.by_reason[static_cast<size_t>(i)];
  }
  rejected["clamped"] = run.rejected.clamped;

  nlohmann::ordered_json robot_list = nlohmann::ordered_json::array();
  for (size_t i = 0; i < robots.size(); ++i) {
    const RobotMetrics& m = robots[i];
    robot_list.push_back({
        {"id", static_cast<int>(i)},
        {"status", status_name(m.status())},
        {"reached_goal", m.reached()},
        {"time_to_goal_s", m.reached() ? nlohmann::ordered_json(round_to(m.time_to_goal_s(), 1e-4)) : nlohmann::ordered_json(nullptr)},
        {"path_length_m", round_to(m.path_length_m(), 1e-4)},
        {"straight_line_m", round_to(m.straight_line_m(), 1e-4)},
        {"min_clearance_m", finite_or_null(round_to(m.min_clearance_m(), 1e-4))},
        {"collisions", by_kind(m, &RobotMetrics::collisions)},
        {"collisions_at_fault", by_kind(m, &RobotMetrics::collisions_at_fault)},
        {"collisions_struck", by_kind(m, &RobotMetrics::collisions_struck)},
        {"missed_deadlines", m.missed_deadlines()},
    });
    if (const auto& peds = m.pedestrians()) {
      auto& out = robot_list.back();
      out["min_pedestrian_distance_m"] = finite_or_null(round_to(peds->min_gap_m(), 1e-4));
      out["personal_space_m"] = peds->radius_m();
      out["personal_space_intrusions"] = peds->intrusions();
      out["personal_space_intrusions_per_min"] = round_to(peds->intrusions_per_minute(), 1e-4);
    }
  }

  const double rtf = run.wall_time_s > 0.0 ? run.sim_time_s / run.wall_time_s : 0.0;
  nlohmann::ordered_json summary = {
      {"scenario", run.scenario},
      {"seed", run.seed},
      {"mode", run.mode},
      {"run_id", run.run_id},
      {"controller", run.controller},
      {"ticks", run.ticks},
      {"sim_time_s", round_to(run.sim_time_s, 1e-4)},
      {"wall_time_s", round_to(run.wall_time_s, 1e-4)},
      {"real_time_factor", round_to(rtf, 1e-2)},
      {"outcome", run.outcome},
      {"overruns", run.overruns},
      {"resent_sensors", run.resent_sensors},
      {"tick_latency_ms",
       {{"p50", round_to(run.tick_latency_ms.p50_ms, 1e-3)},
        {"p90", round_to(run.tick_latency_ms.p90_ms, 1e-3)},
        {"p99", round_to(run.tick_latency_ms.p99_ms, 1e-3)},
        {"max", round_to(run.tick_latency_ms.max_ms, 1e-3)},
        {"samples", run.tick_latency_ms.samples}}},
      {"peak_rss_mb", round_to(run.peak_rss_mb, 1e-2)},
      {"rejected_messages", rejected},
      {"faults",
       {{"drop", run.faults.drop},
        {"delay", run.faults.delay},
        {"duplicate", run.faults.duplicate},
        {"reorder", run.faults.reorder},
        {"freeze", run.faults.freeze},
        {"kill", run.faults.kill},
        {"restart", run.faults.restart}}},
      {"robots", robot_list},
  };
  if (!run.abort_reason.empty()) summary["abort_reason"] = run.abort_reason;
  return summary.dump(2) + "\n";
}

}  // namespace fleet::sim
