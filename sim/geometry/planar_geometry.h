// 2D geometry of upright boxes seen from above, shared by the scenario checks
// (placement, goals) and the world (clearance, rays): oriented rectangles,
// their distance, overlap, point distance and ray intersection.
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

// Half-size of the axis-aligned box around the rectangle.
Eigen::Vector2d aabb_half_extents_m(const OrientedRect& rect);

// Separating-axis test; rectangles closer than touching_m to touching do not overlap.
bool rects_overlap(const OrientedRect& a, const OrientedRect& b, double touching_m = 1e-9);

// Distance from `point_m` to the rectangle: negative inside (minus the depth).
double signed_distance_m(const OrientedRect& rect, const Eigen::Vector2d& point_m);

// Smallest distance between the two rectangles' areas; 0 when they touch or overlap.
double rect_distance_m(const OrientedRect& a, const OrientedRect& b);

// Distance along the unit direction from origin to the rectangle's boundary, if
// the ray meets it (origin outside the rectangle).
std::optional<double> ray_rect_distance_m(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                          const OrientedRect& rect);

}  // namespace fleet::sim
