#include "agent/controller/speed_profile.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "agent/controller/way_arcs.h"

namespace fleet::agent {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Gaps closer than this to the gap now are the same gap (not an approach).
constexpr double kSame_m = 1e-6;

// Distance from the square hull centred at (x, 0), axis-aligned, to a point.
double hull_distance_m(double half_m, double x_m, const Eigen::Vector2d& point) {
  return distance_to_square(point - Eigen::Vector2d(x_m, 0.0), half_m);
}

}  // namespace

SpeedProfile plan_speed_profile(const SpeedProfileQuery& q, const std::vector<TrackedDisc>& bodies) {
  const int steps = std::max(1, static_cast<int>(std::lround(q.horizon_s / q.step_s)));
  const int speeds = std::max(1, static_cast<int>(std::floor((q.max_speed_mps - q.min_speed_mps) / q.speed_step_mps + 1e-9)) + 1);
  const auto speed_of = [&](int j) { return q.min_speed_mps + j * q.speed_step_mps; };
  const double s_min = std::min(0.0, q.min_speed_mps) * q.horizon_s - q.distance_bin_m;
  const double s_max = std::max(0.0, q.max_speed_mps) * q.horizon_s + q.distance_bin_m;
  const int bins = static_cast<int>(std::ceil((s_max - s_min) / q.distance_bin_m)) + 1;
  const auto bin_of = [&](double s) {
    return std::clamp(static_cast<int>(std::lround((s - s_min) / q.distance_bin_m)), 0, bins - 1);
  };
  const auto at_bin = [&](int b) { return s_min + b * q.distance_bin_m; };

  // Only bodies that can come near the line within the horizon count.
  std::vector<TrackedDisc> near;
  std::vector<double> gap_now;
  const double reach_x = std::max(std::abs(q.min_speed_mps), std::abs(q.max_speed_mps)) * q.horizon_s;
  for (const TrackedDisc& body : bodies) {
    const double sweep = body.velocity_mps.norm() * q.horizon_s + q.half_extent_m + body.radius_m + q.margin_m;
    if (std::abs(body.position_m.y()) > sweep || std::abs(body.position_m.x()) > sweep + reach_x) continue;
    near.push_back(body);
    gap_now.push_back(hull_distance_m(q.half_extent_m, 0.0, body.position_m) - body.radius_m);
  }
  // Whether the hull at distance bin b, time step k comes within the margin
  // of a body and nearer than it is now; each (k, b) tested once.
  std::vector<int8_t> touch_cache(static_cast<size_t>(steps + 1) * static_cast<size_t>(bins), -1);
  const auto touches = [&](int b, int k) {
    int8_t& known = touch_cache[static_cast<size_t>(k) * static_cast<size_t>(bins) + static_cast<size_t>(b)];
    if (known >= 0) return known == 1;
    const double t = k * q.step_s;
    const double s = at_bin(b);
    known = 0;
    for (size_t i = 0; i < near.size(); ++i) {
      const Eigen::Vector2d at = near[i].position_m + t * near[i].velocity_mps;
      const double gap = hull_distance_m(q.half_extent_m, s, at) - near[i].radius_m;
      if (gap < q.margin_m && gap < gap_now[i] - kSame_m) {
        known = 1;
        break;
      }
    }
    return known == 1;
  };

  // Per state (step, distance bin, speed): the latest first touch reachable
  // (steps + 1: none; -1: unreachable) and the speed index of its first step.
  const int untouched = steps + 1;
  const size_t layer = static_cast<size_t>(bins) * static_cast<size_t>(speeds);
  std::vector<int> touch(layer, -1);
  std::vector<int> first(layer, -1);
  const int j0 = std::clamp(static_cast<int>(std::lround((q.speed_mps - q.min_speed_mps) / q.speed_step_mps)), 0,
                            speeds - 1);
  touch[static_cast<size_t>(bin_of(0.0)) * speeds + j0] = untouched;
  const int brake = std::max(1, static_cast<int>(q.brake_steps));
  std::vector<int> next_touch(layer);
  std::vector<int> next_first(layer);
  for (int k = 1; k <= steps; ++k) {
    std::fill(next_touch.begin(), next_touch.end(), -1);
    std::fill(next_first.begin(), next_first.end(), -1);
    for (int b = 0; b < bins; ++b) {
      for (int j = 0; j < speeds; ++j) {
        const size_t from = static_cast<size_t>(b) * speeds + j;
        if (touch[from] < 0) continue;
        for (int nj = std::max(0, j - brake); nj <= std::min(speeds - 1, j + 1); ++nj) {
          const double s = at_bin(b) + 0.5 * (speed_of(j) + speed_of(nj)) * q.step_s;
          const int nb = bin_of(s);
          const int t = touch[from] < untouched ? touch[from] : (touches(nb, k) ? k : untouched);
          const size_t to = static_cast<size_t>(nb) * speeds + nj;
          const int f = k == 1 ? nj : first[from];
          // Later touch first; then, on equal terms, the slower first step.
          const bool better = t > next_touch[to] ||
                              (t == next_touch[to] && std::abs(speed_of(f)) < std::abs(speed_of(next_first[to])));
          if (better) {
            next_touch[to] = t;
            next_first[to] = f;
          }
        }
      }
    }
    touch.swap(next_touch);
    first.swap(next_first);
  }
  // The best end: untouched and farthest; else touched latest, slowest first step.
  int best = -1;
  for (size_t i = 0; i < layer; ++i) {
    if (touch[i] < 0) continue;
    if (best < 0) {
      best = static_cast<int>(i);
      continue;
    }
    const size_t b = static_cast<size_t>(best);
    const bool clear = touch[i] == untouched;
    bool better = false;
    if (touch[i] != touch[b]) {
      better = touch[i] > touch[b];
    } else if (clear) {
      better = i / speeds > b / speeds ||
               (i / speeds == b / speeds && std::abs(speed_of(first[i])) < std::abs(speed_of(first[b])));
    } else {
      better = std::abs(speed_of(first[i])) < std::abs(speed_of(first[b]));
    }
    if (better) best = static_cast<int>(i);
  }
  const size_t b = static_cast<size_t>(best);
  return {speed_of(first[b]), touch[b] == untouched ? kInfinity : touch[b] * q.step_s,
          at_bin(static_cast<int>(b / speeds))};
}

}  // namespace fleet::agent
