#include "sim/geometry/upright_ray.h"

#include <cmath>
#include <limits>

namespace fleet::sim {
namespace {

// ODE's ray_sphere_helper for a horizontal ray, `q` the ray's origin minus
// the sphere's centre; exit: take where the ray leaves the sphere even when
// it starts outside (ODE's mode 1, for a ray that starts inside the capsule).
std::optional<double> ray_sphere(const HorizontalRay& ray, const Eigen::Vector3d& q, double radius_m, bool exit) {
  const Eigen::Vector2d& d = ray.direction;
  const double b = q.x() * d.x() + q.y() * d.y();
  const double c = q.x() * q.x() + q.y() * q.y() + q.z() * q.z() - radius_m * radius_m;  // c <= 0: starts inside
  double k = b * b - c;
  if (k < 0.0) return std::nullopt;
  k = std::sqrt(k);
  double alpha;
  if (exit && c >= 0.0) {
    alpha = -b + k;
    if (alpha < 0.0) return std::nullopt;
  } else {
    alpha = -b - k;
    if (alpha < 0.0) {
      alpha = -b + k;
      if (alpha < 0.0) return std::nullopt;
    }
  }
  if (alpha > ray.length_m) return std::nullopt;
  return alpha;
}

}  // namespace

Eigen::Vector2d ray_direction(double yaw_rad) {
  // ODE's dxSafeNormalize3 of (cos, sin, 0): divide by the larger component,
  // then scale by the reciprocal length.
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  if (std::abs(s) > std::abs(c)) {
    const double a0 = c * (1.0 / std::abs(s));
    const double l = 1.0 / std::sqrt(1.0 + a0 * a0);
    return {a0 * l, std::copysign(l, s)};
  }
  const double a1 = s * (1.0 / std::abs(c));
  const double l = 1.0 / std::sqrt(1.0 + a1 * a1);
  return {std::copysign(l, c), a1 * l};
}

Eigen::Vector2d yaw_axis(double yaw_rad) { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }

std::optional<double> ray_box_distance_m(const HorizontalRay& ray, const UprightBox& box) {
  // The ray's origin s and direction v in the box's frame (rotation R with
  // columns axis_x and axis_x turned +90 degrees: s = R^T (origin - centre)).
  const double c = box.axis_x.x();
  const double sn = box.axis_x.y();
  const double tx = ray.origin_m.x() - box.center_m.x();
  const double ty = ray.origin_m.y() - box.center_m.y();
  double s[3] = {c * tx + sn * ty, -sn * tx + c * ty, ray.origin_m.z() - box.center_m.z()};
  const double dx = ray.direction.x();
  const double dy = ray.direction.y();
  double v[3] = {c * dx + sn * dy, -sn * dx + c * dy, 0.0};
  // Mirror the line so that v has no negative component.
  for (int i = 0; i < 2; ++i) {
    if (v[i] < 0.0) {
      s[i] = -s[i];
      v[i] = -v[i];
    }
  }
  const Eigen::Vector3d& h = box.half_extents_m;
  // Behind the box and not heading to it, past it, or below or above it.
  if ((s[0] < -h[0] && v[0] <= 0.0) || s[0] > h[0] || (s[1] < -h[1] && v[1] <= 0.0) || s[1] > h[1] ||
      s[2] < -h[2] || s[2] > h[2] || (v[0] == 0.0 && v[1] == 0.0)) {
    return std::nullopt;
  }
  // The range [lo, hi] of distances where the line is inside both slabs.
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 2; ++i) {
    if (v[i] == 0.0) continue;
    const double enter = (-h[i] - s[i]) / v[i];
    if (enter > lo) lo = enter;
    const double leave = (h[i] - s[i]) / v[i];
    if (leave < hi) hi = leave;
  }
  if (lo > hi) return std::nullopt;
  const double alpha = lo >= 0.0 ? lo : hi;  // from inside: where the ray leaves
  if (alpha < 0.0 || alpha > ray.length_m) return std::nullopt;
  return alpha;
}

std::optional<double> ray_capsule_distance_m(const HorizontalRay& ray, const UprightCapsule& capsule) {
  // ODE's dCollideRayCapsule with the axis (0, 0, 1) and a horizontal ray;
  // the terms it multiplies by those zeros are left out (they add nothing).
  const double lz2 = capsule.half_length_m;
  const double r2 = capsule.radius_m * capsule.radius_m;
  const Eigen::Vector2d& d = ray.direction;
  const Eigen::Vector3d cs = ray.origin_m - capsule.center_m;
  double k = cs.z();  // the origin's height along the axis
  // c < 0: the origin is inside the infinite cylinder.
  const double c = cs.x() * cs.x() + cs.y() * cs.y() - r2;
  bool inside = false;
  if (c < 0.0) {
    if (k < -lz2) {
      k = -lz2;
    } else if (k > lz2) {
      k = lz2;
    }
    const double dz = ray.origin_m.z() - (capsule.center_m.z() + k);
    inside = cs.x() * cs.x() + cs.y() * cs.y() + dz * dz < r2;
  }
  if (!inside && c < 0.0) {
    // Outside the capsule, inside the infinite cylinder: only a cap can be hit.
    k = k < 0.0 ? -lz2 : lz2;
  } else {
    // The ray against the infinite cylinder: a circle in the floor plane.
    const double a = d.x() * d.x() + d.y() * d.y();
    if (a == 0.0) {
      k = lz2;
    } else {
      const double b = 2.0 * (cs.x() * d.x() + cs.y() * d.y());
      double disc = b * b - 4.0 * a * c;
      if (disc < 0.0) {
        if (!inside) return std::nullopt;
        k = lz2;
      } else {
        disc = std::sqrt(disc);
        const double inv = 1.0 / (2.0 * a);
        double alpha = (-b - disc) * inv;
        if (alpha < 0.0) {
          alpha = (-b + disc) * inv;
          if (alpha < 0.0) return std::nullopt;
        }
        if (alpha > ray.length_m) return std::nullopt;
        // A horizontal ray meets the cylinder at its own height.
        k = cs.z();
        if (k >= -lz2 && k <= lz2) return alpha;
        k = k < 0.0 ? -lz2 : lz2;
      }
    }
  }
  // The cap at height k along the axis.
  const Eigen::Vector3d q(cs.x(), cs.y(), ray.origin_m.z() - (capsule.center_m.z() + k));
  return ray_sphere(ray, q, capsule.radius_m, inside);
}

}  // namespace fleet::sim
