#include "agent/controller/hull_guard.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "agent/controller/control_math.h"
#include "agent/controller/thresholds.h"

namespace fleet::agent {

HitMemory::HitMemory(int64_t keep_ticks, HitKind kind) : keep_ticks_(keep_ticks), kind_(kind) {
  if (keep_ticks < 1) throw std::invalid_argument("hit memory needs keep_ticks >= 1");
}

void HitMemory::update(const Observation& o) {
  ++tick_;
  for (const RayReading& ray : o.rays) {
    if (ray.hit != kind_) continue;
    const double a = o.yaw_rad + ray.angle_rad;
    points_.push_back(
        {Eigen::Vector2d(o.x_m + ray.range_m * std::cos(a), o.y_m + ray.range_m * std::sin(a)),
         tick_});
  }
  while (!points_.empty() && points_.front().tick <= tick_ - keep_ticks_) points_.pop_front();
}

std::vector<Eigen::Vector2d> HitMemory::local_points(const Observation& o) const {
  std::vector<Eigen::Vector2d> local;
  append_local_points(o, local);
  return local;
}

void HitMemory::append_local_points(const Observation& o, std::vector<Eigen::Vector2d>& out) const {
  const Eigen::Matrix2d to_robot = Eigen::Rotation2Dd(o.yaw_rad).toRotationMatrix().transpose();
  const Eigen::Vector2d origin(o.x_m, o.y_m);
  out.reserve(out.size() + points_.size());
  for (const Stamped& p : points_) out.push_back(to_robot * (p.world_m - origin));
}

bool forward_blocked(const std::vector<Eigen::Vector2d>& points, double half_m, double margin_m) {
  for (const Eigen::Vector2d& p : points) {
    if (p.x() > half_m - 0.05 && p.x() < half_m + margin_m &&
        std::abs(p.y()) < half_m + 0.5 * margin_m) {
      return true;
    }
  }
  return false;
}

bool backward_blocked(const std::vector<Eigen::Vector2d>& points, double half_m, double margin_m) {
  for (const Eigen::Vector2d& p : points) {
    if (p.x() < -(half_m - 0.05) && p.x() > -(half_m + margin_m) &&
        std::abs(p.y()) < half_m + 0.5 * margin_m) {
      return true;
    }
  }
  return false;
}

bool turn_blocked(const std::vector<Eigen::Vector2d>& points, double half_m, double margin_m,
                  int direction, double look_ahead_rad) {
  const double reach_m = half_m * std::sqrt(2.0) + margin_m;
  constexpr int kSamples = 6;
  for (const Eigen::Vector2d& p : points) {
    const double rho = p.norm();
    if (rho > reach_m) continue;
    const double phi = std::atan2(p.y(), p.x());
    // Turning the robot by +delta moves a fixed point to the relative angle phi - delta.
    const double now = hull_offset_m(half_m, phi);
    for (int k = 1; k <= kSamples; ++k) {
      const double delta = direction * look_ahead_rad * k / kSamples;
      const double later = hull_offset_m(half_m, phi - delta);
      // Only a hull that grows towards the point closes in on it.
      if (later > now && later + margin_m > rho) return true;
    }
  }
  return false;
}

namespace {

// True when driving straight by travel_m (either sign) sweeps the hull within
// margin_m of a point.
bool travel_blocked(const std::vector<Eigen::Vector2d>& points, double half_m, double margin_m, double travel_m) {
  for (const Eigen::Vector2d& p : points) {
    const double ahead_m = travel_m > 0.0 ? p.x() : -p.x();
    if (ahead_m > half_m - 0.05 && ahead_m < half_m + std::abs(travel_m) + margin_m &&
        std::abs(p.y()) < half_m + 0.5 * margin_m) {
      return true;
    }
  }
  return false;
}

}  // namespace

double turn_escape_m(const std::vector<Eigen::Vector2d>& points, double half_m, double margin_m, int direction,
                     double look_ahead_rad, double max_m) {
  constexpr double kStep_m = 0.1;
  std::vector<Eigen::Vector2d> moved(points.size());
  for (double travel = kStep_m; travel <= max_m + 1e-9; travel += kStep_m) {
    for (const double s : {travel, -travel}) {
      if (travel_blocked(points, half_m, margin_m, s)) continue;
      for (size_t i = 0; i < points.size(); ++i) moved[i] = points[i] - Eigen::Vector2d(s, 0.0);
      if (!turn_blocked(moved, half_m, margin_m, direction, look_ahead_rad)) return s;
    }
  }
  return 0.0;
}

bool drive_to_free_turn(const ControllerParams& p, const std::vector<Eigen::Vector2d>& points, double margin_m,
                        int direction, double forward_speed_mps, Command& command) {
  const double escape_m = turn_escape_m(points, p.robot_half_extent_m, margin_m, direction, p.guard_turn_rad,
                                        2.0 * p.robot_half_extent_m);
  if (escape_m == 0.0) return false;
  command.forward_force_n =
      speed_force_n(std::copysign(p.back_off_mps, escape_m), forward_speed_mps, command.linear_damping, p);
  return true;
}

bool apply_hull_guard(const ControllerParams& p, const std::vector<Eigen::Vector2d>& points,
                      double yaw_rate_radps, double forward_speed_mps, Command& command) {
  bool changed = apply_turn_guard(p, points, yaw_rate_radps, forward_speed_mps, command);
  if (command.forward_force_n > 0.0 &&
      forward_blocked(points, p.robot_half_extent_m, p.guard_margin_m)) {
    command.forward_force_n =
        speed_force_n(-p.back_off_mps, forward_speed_mps, command.linear_damping, p);
    changed = true;
  }
  return changed;
}

bool apply_turn_guard(const ControllerParams& p, const std::vector<Eigen::Vector2d>& points,
                      double yaw_rate_radps, double forward_speed_mps, Command& command) {
  bool changed = false;
  const int direction = command.turn_force_n > 0.0 ? 1 : (command.turn_force_n < 0.0 ? -1 : 0);
  const int spinning = yaw_rate_radps > 0.05 ? 1 : (yaw_rate_radps < -0.05 ? -1 : 0);
  const bool turn_in = (direction != 0 && turn_blocked(points, p.robot_half_extent_m,
                                                       p.guard_margin_m, direction,
                                                       p.guard_turn_rad)) ||
                       (spinning != 0 && turn_blocked(points, p.robot_half_extent_m,
                                                      p.guard_margin_m, spinning,
                                                      p.guard_turn_rad));
  if (turn_in) {
    command.turn_force_n = yaw_rate_turn_force_n(0.0, yaw_rate_radps, p);
    changed = true;
    // A turn on the spot that a corner blocks would leave the robot standing
    // forever: drive to where the turn is free (backing frees it only from
    // what lies ahead), or else back away, unless something is behind.
    const bool on_the_spot = command.forward_force_n <= p.mass_kg * command.linear_damping * 0.05;
    const int turning = direction != 0 ? direction : spinning;
    if (on_the_spot && p.guard_escape &&
        drive_to_free_turn(p, points, p.guard_margin_m, turning, forward_speed_mps, command)) {
      // driving on or back, towards where the turn is free
    } else if (on_the_spot && !backward_blocked(points, p.robot_half_extent_m, p.guard_margin_m)) {
      command.forward_force_n =
          speed_force_n(-p.back_off_mps, forward_speed_mps, command.linear_damping, p);
    }
  }
  return changed;
}

}  // namespace fleet::agent
