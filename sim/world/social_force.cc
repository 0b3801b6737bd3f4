#include "sim/world/social_force.h"

#include <algorithm>
#include <cmath>

namespace fleet::sim {
namespace {

// The field-of-view weight: 1 when `toward` (from self to the source) lies
// within phi of the walking direction, c otherwise.
double view_weight(const Eigen::Vector2d& heading, const Eigen::Vector2d& toward, const SocialForceParams& p) {
  if (heading.squaredNorm() < 1e-12) return 1.0;
  static const double kDefaultCos = std::cos(SocialForceParams{}.view_half_angle_rad);
  const double cos_phi = p.view_half_angle_rad == SocialForceParams{}.view_half_angle_rad
                             ? kDefaultCos
                             : std::cos(p.view_half_angle_rad);
  // heading . toward >= cos(phi) |heading| |toward|, squared where both sides are positive
  // (phi > 90 deg: cos(phi) < 0, so a positive dot product is always in view).
  const double dot = heading.dot(toward);
  const double bound2 = cos_phi * cos_phi * heading.squaredNorm() * toward.squaredNorm();
  bool in_view;
  if (cos_phi < 0.0) {
    in_view = dot >= 0.0 || dot * dot <= bound2;
  } else {
    in_view = dot >= 0.0 && dot * dot >= bound2;
  }
  return in_view ? 1.0 : p.behind_weight;
}

// Repulsion from a rectangle: exponential in the gap between the body's
// surface and the rectangle, along the outward direction from its nearest point.
Eigen::Vector2d rect_repulsion(const PedestrianState& self, const OrientedRect& rect, double strength,
                               double range, const Eigen::Vector2d& heading, const SocialForceParams& p,
                               bool weigh_view) {
  const Eigen::Vector2d nearest = nearest_point_on_rect(rect, self.position_m);
  Eigen::Vector2d away = self.position_m - nearest;
  double distance = away.norm();
  const bool inside = signed_distance_m(rect, self.position_m) < 0.0;
  if (distance < 1e-12) {
    away = self.position_m - rect.center_m;
    distance = 0.0;
  }
  if (away.squaredNorm() < 1e-24) return Eigen::Vector2d::Zero();
  Eigen::Vector2d n = away.normalized();
  if (inside) {
    n = -n;  // nearest boundary point lies beyond the centre side: push out through it
    distance = -distance;
  }
  const double gap = distance - self.radius_m;
  const double w = weigh_view ? view_weight(heading, -n, p) : 1.0;
  return w * (strength / range) * std::exp(-gap / range) * n;
}

// Helbing and Molnar's elliptical potential V0 exp(-b / sigma), b the
// semi-minor axis of the ellipse through self with foci at the other and at
// where the other will be one step (its speed x step_time_s) ahead:
// 2b = sqrt((|r| + |r - s e|)^2 - s^2), r = self - other. Its gradient
// db/dr = (|r| + |r'|)(r/|r| + r'/|r'|) / (4 b), r' = r - s e. The bodies'
// radii are taken off b (the model's pedestrians are points).
Eigen::Vector2d pedestrian_repulsion(const PedestrianState& self, const PedestrianState& other,
                                     const Eigen::Vector2d& heading, const SocialForceParams& p) {
  const Eigen::Vector2d r = self.position_m - other.position_m;
  const double speed = other.velocity_mps.norm();
  const Eigen::Vector2d step = speed > 1e-9 ? Eigen::Vector2d(other.velocity_mps * p.step_time_s) : Eigen::Vector2d::Zero();
  const Eigen::Vector2d r2 = r - step;
  const double a = r.norm();
  const double a2 = r2.norm();
  if (a < 1e-12 || a2 < 1e-12) return Eigen::Vector2d::Zero();  // on a focus: no direction to push
  const double sum = a + a2;
  const double b = 0.5 * std::sqrt(std::max(0.0, sum * sum - step.squaredNorm()));
  if (b < 1e-12) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d db_dr = sum * (r / a + r2 / a2) / (4.0 * b);
  const double gap = b - self.radius_m - other.radius_m;
  const double w = view_weight(heading, -r, p);
  return w * (p.pedestrian_v0_m2ps2 / p.pedestrian_sigma_m) * std::exp(-gap / p.pedestrian_sigma_m) * db_dr;
}

}  // namespace

Eigen::Vector2d nearest_point_on_rect(const OrientedRect& rect, const Eigen::Vector2d& point_m) {
  const Eigen::Vector2d ax(std::cos(rect.yaw_rad), std::sin(rect.yaw_rad));
  const Eigen::Vector2d ay(-ax.y(), ax.x());
  const Eigen::Vector2d d = point_m - rect.center_m;
  Eigen::Vector2d local(d.dot(ax), d.dot(ay));
  const Eigen::Vector2d& h = rect.half_extents_m;
  if (std::abs(local.x()) <= h.x() && std::abs(local.y()) <= h.y()) {
    // Inside: the nearest boundary point is through the face of least depth.
    if (h.x() - std::abs(local.x()) < h.y() - std::abs(local.y())) {
      local.x() = local.x() >= 0.0 ? h.x() : -h.x();
    } else {
      local.y() = local.y() >= 0.0 ? h.y() : -h.y();
    }
  } else {
    local = local.cwiseMax(-h).cwiseMin(h);
  }
  return rect.center_m + local.x() * ax + local.y() * ay;
}

SocialForce social_force(const PedestrianState& self, const Eigen::Vector2d& goal_m, double desired_speed_mps,
                         const Surroundings& around, const SocialForceParams& p) {
  SocialForce f;
  const Eigen::Vector2d to_goal = goal_m - self.position_m;
  const double goal_distance = to_goal.norm();
  const Eigen::Vector2d desired =
      goal_distance > 1e-9 ? Eigen::Vector2d(desired_speed_mps * to_goal / goal_distance) : Eigen::Vector2d::Zero();
  f.goal = (desired - self.velocity_mps) / p.relaxation_time_s;
  // Heading for the field of view: where it wants to go.
  const Eigen::Vector2d heading = desired;
  for (const PedestrianState& other : around.pedestrians) {
    f.pedestrians += pedestrian_repulsion(self, other, heading, p);
  }
  const double heading_norm = heading.norm();
  for (const OrientedRect& robot : around.robots) {
    const Eigen::Vector2d push =
        rect_repulsion(self, robot, p.pedestrian_v0_m2ps2, p.pedestrian_sigma_m, heading, p, true);
    f.robots += push;
    // Keep right: the part of the push against the walking direction, turned to its right.
    if (p.robot_sidestep > 0.0 && heading_norm > 1e-9) {
      const Eigen::Vector2d e = heading / heading_norm;
      const double frontal = std::max(0.0, -push.dot(e));
      f.robots += p.robot_sidestep * frontal * Eigen::Vector2d(e.y(), -e.x());
    }
  }
  for (const OrientedRect& wall : around.walls) {
    f.walls += rect_repulsion(self, wall, p.wall_u0_m2ps2, p.wall_r_m, heading, p, false);
  }
  if (!around.group.empty()) f.group = group_force(self, heading, around.group, p);
  return f;
}

Eigen::Vector2d group_force(const PedestrianState& self, const Eigen::Vector2d& heading,
                            const std::vector<Eigen::Vector2d>& others, const SocialForceParams& p) {
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  if (others.empty()) return f;
  Eigen::Vector2d centre = self.position_m;
  for (const Eigen::Vector2d& o : others) centre += o;
  centre /= static_cast<double>(others.size() + 1);
  const Eigen::Vector2d to_centre = centre - self.position_m;
  const double centre_distance = to_centre.norm();
  // Gaze: the head turns by alpha beyond the vision half-angle to keep the
  // centre of mass in view; the discomfort slows the walker along its velocity.
  if (heading.squaredNorm() > 1e-12 && centre_distance > 1e-9) {
    const double cos_angle = std::clamp(heading.dot(to_centre) / (heading.norm() * centre_distance), -1.0, 1.0);
    const double alpha = std::max(0.0, std::acos(cos_angle) - p.group_vision_half_angle_rad);
    f -= p.group_gaze_beta1_per_s * alpha * self.velocity_mps;
  }
  // Attraction: beyond (N - 1) / 2 m of the centre of mass.
  const double threshold_m = 0.5 * static_cast<double>(others.size());
  if (centre_distance > threshold_m) f += p.group_attraction_beta2_mps2 * to_centre / centre_distance;
  // Repulsion from members whose bodies come closer than d (same radius assumed).
  const double too_close_m = 2.0 * self.radius_m + p.group_repulsion_gap_m;
  for (const Eigen::Vector2d& o : others) {
    const Eigen::Vector2d away = self.position_m - o;
    const double d2 = away.squaredNorm();
    if (d2 < too_close_m * too_close_m && d2 > 1e-24) f += p.group_repulsion_beta3_mps2 * away / std::sqrt(d2);
  }
  return f;
}

void integrate_pedestrian(PedestrianState& self, const Eigen::Vector2d& acceleration_mps2, double desired_speed_mps,
                          double dt_s, const SocialForceParams& p) {
  self.velocity_mps += acceleration_mps2 * dt_s;
  const double cap = p.max_speed_factor * desired_speed_mps;
  const double speed = self.velocity_mps.norm();
  if (speed > cap) self.velocity_mps *= cap / speed;
  self.position_m += self.velocity_mps * dt_s;
}

}  // namespace fleet::sim
