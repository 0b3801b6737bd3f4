// 2D geometry of upright boxes seen from above: distances between oriented
// rectangles (for min_clearance_m) and ray-rectangle intersection (the analytic
// reference the ray tests compare ODE against).
#pragma once

#include <array>
#include <optional>

#include <Eigen/Core>

namespace fleet::sim {

struct OrientedRect {
  Eigen::Vector2d center_m{Eigen::Vector2d::Zero()};
  Eigen::Vector2d half_extents_m{Eigen::Vector2d::Ones()};
  double yaw_rad{0.0};

  std::array<Eigen::Vector2d, 4> corners() const;
  // Radius of the circle around the centre that holds the rectangle.
  double bounding_radius_m() const { return half_extents_m.norm(); }
};

// Smallest distance between the two rectangles' areas; 0 when they touch or overlap.
double rect_distance_m(const OrientedRect& a, const OrientedRect& b);

// Distance along the unit direction from origin to the rectangle's boundary, if
// the ray meets it (origin outside the rectangle).
std::optional<double> ray_rect_distance_m(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                          const OrientedRect& rect);

}  // namespace fleet::sim
