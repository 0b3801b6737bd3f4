#include "sim/geometry/planar_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fleet::sim {
namespace {

Eigen::Matrix2d rotation(double yaw_rad) {
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

bool contains(const OrientedRect& rect, const Eigen::Vector2d& p) {
  const Eigen::Vector2d local = rotation(rect.yaw_rad).transpose() * (p - rect.center_m);
  return std::abs(local.x()) <= rect.half_extents_m.x() && std::abs(local.y()) <= rect.half_extents_m.y();
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

bool segments_intersect(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, const Eigen::Vector2d& q1,
                        const Eigen::Vector2d& q2) {
  const double d1 = cross(q2 - q1, p1 - q1);
  const double d2 = cross(q2 - q1, p2 - q1);
  const double d3 = cross(p2 - p1, q1 - p1);
  const double d4 = cross(p2 - p1, q2 - p1);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

Eigen::Vector2d axis_x(double yaw_rad) { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }
Eigen::Vector2d axis_y(double yaw_rad) { return {-std::sin(yaw_rad), std::cos(yaw_rad)}; }

double projected_radius(const OrientedRect& rect, const Eigen::Vector2d& axis) {
  return rect.half_extents_m.x() * std::abs(axis_x(rect.yaw_rad).dot(axis)) +
         rect.half_extents_m.y() * std::abs(axis_y(rect.yaw_rad).dot(axis));
}

}  // namespace

Eigen::Vector2d aabb_half_extents_m(const OrientedRect& rect) {
  return {projected_radius(rect, {1.0, 0.0}), projected_radius(rect, {0.0, 1.0})};
}

bool rects_overlap(const OrientedRect& a, const OrientedRect& b, double touching_m) {
  const Eigen::Vector2d d = b.center_m - a.center_m;
  const Eigen::Vector2d axes[] = {axis_x(a.yaw_rad), axis_y(a.yaw_rad), axis_x(b.yaw_rad), axis_y(b.yaw_rad)};
  for (const Eigen::Vector2d& axis : axes) {
    if (std::abs(d.dot(axis)) >= projected_radius(a, axis) + projected_radius(b, axis) - touching_m) return false;
  }
  return true;
}

double signed_distance_m(const OrientedRect& rect, const Eigen::Vector2d& point_m) {
  const Eigen::Vector2d d = point_m - rect.center_m;
  const Eigen::Vector2d local{d.dot(axis_x(rect.yaw_rad)), d.dot(axis_y(rect.yaw_rad))};
  const Eigen::Vector2d q = local.cwiseAbs() - rect.half_extents_m;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(std::max(q.x(), q.y()), 0.0);
  return outside + inside;
}

std::array<Eigen::Vector2d, 4> OrientedRect::corners() const {
  const Eigen::Matrix2d r = rotation(yaw_rad);
  const double hx = half_extents_m.x();
  const double hy = half_extents_m.y();
  return {center_m + r * Eigen::Vector2d(hx, hy), center_m + r * Eigen::Vector2d(-hx, hy),
          center_m + r * Eigen::Vector2d(-hx, -hy), center_m + r * Eigen::Vector2d(hx, -hy)};
}

double rect_distance_m(const OrientedRect& a, const OrientedRect& b) {
  const auto ca = a.corners();
  const auto cb = b.corners();
  if (contains(a, cb[0]) || contains(b, ca[0])) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d& a1 = ca[i];
    const Eigen::Vector2d& a2 = ca[(i + 1) % 4];
    for (int j = 0; j < 4; ++j) {
      const Eigen::Vector2d& b1 = cb[j];
      const Eigen::Vector2d& b2 = cb[(j + 1) % 4];
      if (segments_intersect(a1, a2, b1, b2)) return 0.0;
      best = std::min({best, point_segment_distance(a1, b1, b2), point_segment_distance(b1, a1, a2)});
    }
  }
  return best;
}

std::optional<double> ray_rect_distance_m(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                          const OrientedRect& rect) {
  // Slab test in the rectangle's frame.
  const Eigen::Matrix2d rt = rotation(rect.yaw_rad).transpose();
  const Eigen::Vector2d o = rt * (origin - rect.center_m);
  const Eigen::Vector2d d = rt * direction;
  double t_near = -std::numeric_limits<double>::infinity();
  double t_far = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 2; ++axis) {
    const double h = rect.half_extents_m[axis];
    if (std::abs(d[axis]) < 1e-12) {
      if (std::abs(o[axis]) > h) return std::nullopt;
      continue;
    }
    double t1 = (-h - o[axis]) / d[axis];
    double t2 = (h - o[axis]) / d[axis];
    if (t1 > t2) std::swap(t1, t2);
    t_near = std::max(t_near, t1);
    t_far = std::min(t_far, t2);
  }
  if (t_near > t_far || t_far < 0.0 || t_near < 0.0) return std::nullopt;
  return t_near;
}

}  // namespace fleet::sim
