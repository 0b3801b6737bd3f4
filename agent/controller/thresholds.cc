#include "agent/controller/thresholds.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fleet::agent {
namespace {

std::string describe(const char* what, double value) {
  std::ostringstream out;
  out << "controller parameters give " << what << " = " << value
      << " m; check v_max_mps, v_safe_mps, brake_decel_mps2, t1_s, t2_s, t3_s";
  return out.str();
}

}  // namespace

double hull_offset_m(double half_extent_m, double angle_rad) {
  const double c = std::abs(std::cos(angle_rad));
  const double s = std::abs(std::sin(angle_rad));
  return half_extent_m / std::max(c, s);
}

Thresholds compute_thresholds(const ControllerParams& p) {
  const double a = p.brake_decel_mps2;
  // Equation (1): R > 2 (r + Vmax t1 - a t1^2/2 - Vsafe t2 + a t2^2/2 + Vmax t3 + eps).
  const double long_m = 2.0 * (p.robot_radius_m + p.v_max_mps * p.t1_s - 0.5 * a * p.t1_s * p.t1_s -
                               p.v_safe_mps * p.t2_s + 0.5 * a * p.t2_s * p.t2_s +
                               p.v_max_mps * p.t3_s + p.sensor_error_m);
  // Equation (2): d > 2 (Vsafe t2 - a t2^2/2 + Vsafe t3 + eps).
  const double short_m = 2.0 * (p.v_safe_mps * p.t2_s - 0.5 * a * p.t2_s * p.t2_s +
                                p.v_safe_mps * p.t3_s + p.sensor_error_m);
  if (!(short_m > 0.0)) throw std::invalid_argument(describe("short threshold d", short_m));
  if (!(long_m > short_m)) {
    throw std::invalid_argument(describe("long threshold R", long_m) + " (must exceed d)");
  }

  Thresholds t;
  t.long_m = long_m;
  t.short_m = short_m;
  t.side_m = p.side_factor * long_m * std::cos(kQuarterPi);
  for (int i = 0; i < kSensorCount; ++i) {
    const double hull = hull_offset_m(p.robot_half_extent_m, kSensorLayout[i].angle_rad);
    switch (i) {
      case kFront:
      case kFrontRightShort:
      case kFrontLeftShort:
        t.static_m[i] = hull + short_m;
        t.dynamic_m[i] = hull + p.dynamic_factor * short_m;
        break;
      case kFrontRightLong:
      case kFrontLeftLong:
        t.static_m[i] = long_m;
        t.dynamic_m[i] = p.dynamic_factor * long_m;
        break;
      default:
        t.static_m[i] = t.side_m;
        t.dynamic_m[i] = p.dynamic_factor * t.side_m;
        break;
    }
  }
  return t;
}

double ray_threshold_m(const Thresholds& thresholds, int index, HitKind hit) {
  if (index < 0 || index >= kSensorCount) {
    throw std::out_of_range("ray index " + std::to_string(index) + " is not a thesis sensor");
  }
  if (hit == HitKind::kNone) return 0.0;
  return is_dynamic(hit) ? thresholds.dynamic_m[index] : thresholds.static_m[index];
}

}  // namespace fleet::agent
