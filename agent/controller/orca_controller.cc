#include "agent/controller/orca_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "agent/controller/control_math.h"
#include "agent/controller/ray_activation.h"
#include "agent/controller/thesis_controller.h"
#include "agent/controller/thresholds.h"
#include "agent/controller/very_close.h"

namespace fleet::agent {
namespace {

// A neighbour slower than this is taken to stand still (a parked or reached
// robot does not avoid): this robot takes all of the avoidance.
constexpr double kStillMps = 0.05;
// A robot ray hit within this of a reported neighbour's disc is that neighbour.
constexpr double kExplainSlackM = 1.0;
// Below this chosen speed there is no direction to turn to: face the goal.
constexpr double kNoDirectionMps = 0.05;

void check_neighbours(const Observation& o) {
  for (const Neighbour& n : o.neighbours) {
    const double values[] = {n.rel_x_m, n.rel_y_m, n.vx_mps, n.vy_mps, n.radius_m};
    for (double v : values) {
      if (!std::isfinite(v)) throw std::invalid_argument("observation has a non-finite neighbour");
    }
  }
}

// Robot-frame point where a ray hit.
Eigen::Vector2d hit_point(const RayReading& ray) {
  return ray.range_m * Eigen::Vector2d(std::cos(ray.angle_rad), std::sin(ray.angle_rad));
}

bool explained_by_neighbour(const Observation& o, const RayReading& ray) {
  const Eigen::Vector2d hit = hit_point(ray);
  for (const Neighbour& n : o.neighbours) {
    if ((hit - Eigen::Vector2d(n.rel_x_m, n.rel_y_m)).norm() <= n.radius_m + kExplainSlackM) {
      return true;
    }
  }
  return false;
}

// The rays ORCA leaves to the ray caps: robot and moving hits the neighbour
// sensor explains are ORCA's, not obstacles.
std::vector<RayReading> obstacle_rays(const Observation& o) {
  std::vector<RayReading> rays = o.rays;
  for (RayReading& ray : rays) {
    const bool dynamic = ray.hit == HitKind::kRobot || ray.hit == HitKind::kMoving;
    if (dynamic && explained_by_neighbour(o, ray)) ray.hit = HitKind::kNone;
  }
  return rays;
}

// Room on each side from the rays: +1 when the left is more open.
int open_side(const Observation& o) {
  double left = 0.0;
  double right = 0.0;
  for (const RayReading& ray : o.rays) {
    const double seen = ray.hit == HitKind::kNone ? ray.max_range_m : ray.range_m;
    if (ray.angle_rad > 1e-3) left += seen;
    if (ray.angle_rad < -1e-3) right += seen;
  }
  return left > right ? 1 : -1;
}

Eigen::Vector2d turned(const Eigen::Vector2d& v, int side) {
  return side > 0 ? Eigen::Vector2d(-v.y(), v.x()) : Eigen::Vector2d(v.y(), -v.x());
}

}  // namespace

Command orca_drive(const ControllerParams& p, const Observation& o, const Eigen::Vector2d& velocity) {
  const double error_rad =
      velocity.norm() > kNoDirectionMps ? std::atan2(velocity.y(), velocity.x()) : heading_error_rad(o);
  Command command;
  command.behavior = Behavior::kGoalSeeking;
  command.linear_damping = p.damping_goal;
  command.turn_force_n = heading_turn_force_n(error_rad, o.yaw_rate_radps, p);
  command.forward_force_n =
      speed_force_n(std::max(velocity.x(), -p.orca_reverse_mps), o.forward_speed_mps, p.damping_goal, p);
  return command;
}

Eigen::Vector2d orca_preferred_velocity(const ControllerParams& p, const Observation& o) {
  const double c = std::cos(o.yaw_rad);
  const double s = std::sin(o.yaw_rad);
  const Eigen::Vector2d d_world(o.goal_x_m - o.x_m, o.goal_y_m - o.y_m);
  const Eigen::Vector2d d(c * d_world.x() + s * d_world.y(), -s * d_world.x() + c * d_world.y());
  const double distance = d.norm();
  if (distance < 1e-9) return Eigen::Vector2d::Zero();
  const double room = std::max(0.0, distance - p.goal_tolerance_m);
  const double speed = std::min(p.orca_v_pref_mps, std::sqrt(2.0 * p.brake_decel_mps2 * room));
  return d / distance * speed;
}

std::vector<OrcaLine> orca_lines(const ControllerParams& p, const Observation& o,
                                 size_t* hard_lines) {
  std::vector<OrcaLine> lines;
  for (const RayReading& ray : obstacle_rays(o)) {
    if (ray.hit == HitKind::kNone) continue;
    const double clearance =
        ray.range_m - p.robot_radius_m - p.orca_ray_margin_m;
    const double cap = std::sqrt(2.0 * p.brake_decel_mps2 * std::max(0.0, clearance));
    const Eigen::Vector2d u(std::cos(ray.angle_rad), std::sin(ray.angle_rad));
    // Admits u . v <= cap: the left side of the line along u rotated +90 deg.
    lines.push_back(OrcaLine{cap * u, Eigen::Vector2d(-u.y(), u.x())});
  }
  if (hard_lines) *hard_lines = lines.size();

  std::vector<const Neighbour*> near;
  for (const Neighbour& n : o.neighbours) {
    if (std::hypot(n.rel_x_m, n.rel_y_m) <= p.orca_neighbour_range_m) near.push_back(&n);
  }
  std::stable_sort(near.begin(), near.end(), [](const Neighbour* a, const Neighbour* b) {
    return std::hypot(a->rel_x_m, a->rel_y_m) < std::hypot(b->rel_x_m, b->rel_y_m);
  });
  const size_t keep = static_cast<size_t>(p.orca_max_neighbours);
  if (near.size() > keep) near.resize(keep);
  const Eigen::Vector2d own(o.forward_speed_mps, o.lateral_speed_mps);
  for (const Neighbour* n : near) {
    const Eigen::Vector2d other(n->vx_mps, n->vy_mps);
    // Moving obstacles and pedestrians do not avoid the robot: it takes all of it.
    const bool reciprocal = n->kind == protocol::BodyKind::kRobot && other.norm() >= kStillMps;
    const double share = reciprocal ? 0.5 : 1.0;
    lines.push_back(orca_half_plane(Eigen::Vector2d(n->rel_x_m, n->rel_y_m), own, other,
                                    p.robot_radius_m + n->radius_m + p.orca_safety_margin_m,
                                    p.orca_time_horizon_s, p.control_dt_s, share));
  }
  return lines;
}

OrcaController::OrcaController(const ControllerParams& params) : params_(params) {}

Command OrcaController::step(const Observation& o) {
  check_observation(o);
  check_neighbours(o);
  const ControllerParams& p = params_;
  Command command;
  if (distance_to_goal_m(o) <= p.goal_tolerance_m) {
    lines_.clear();
    chosen_.setZero();
    command = stop_at_goal(p, o);
  } else {
    size_t hard = 0;
    lines_ = orca_lines(p, o, &hard);
    const Eigen::Vector2d preferred = orca_preferred_velocity(p, o);
    chosen_ = solve_orca(lines_, hard, p.v_max_mps, preferred);
    bool cap_binds = false;
    for (size_t i = 0; i < hard; ++i) {
      cap_binds = cap_binds || lines_[i].point.norm() < p.orca_v_pref_mps;
    }
    const double quarter = 0.25 * p.orca_v_pref_mps;
    if (slide_side_ == 0 && cap_binds && chosen_.norm() < quarter && preferred.norm() > quarter) {
      slide_side_ = open_side(o);
    }
    if (slide_side_ != 0) {
      if (cap_binds) {
        slide_ticks_left_ =
            static_cast<int64_t>(std::ceil(p.orca_slide_hold_s / p.control_dt_s));
      } else if (--slide_ticks_left_ <= 0) {
        slide_side_ = 0;
      }
    }
    if (slide_side_ != 0) {
      chosen_ = solve_orca(lines_, hard, p.v_max_mps, turned(preferred, slide_side_));
    }

    command = orca_drive(p, o, chosen_);
    if (!lines_.empty()) command.behavior = Behavior::kForwardMove;
  }
  // Very-Close stays the last word for obstacles (not for neighbours: ORCA's).
  apply_very_close(p, obstacle_rays(o), command);
  clamp_command(p, command);
  return command;
}

}  // namespace fleet::agent
