// Horizontal rays against upright bodies: boxes turned about the vertical
// only, and capsules standing on their axis. What the world's range sensor
// casts, without ODE: no state, so any number of threads may cast at once.
//
// The semantics are ODE 0.16's dCollideRayBox and dCollideRayCapsule (a
// closest-hit ray of ODE returns the same distances), and so are the
// operations, in the same order, for these upright bodies:
//   - the distance is along the ray from its origin; a hit farther than the
//     ray's length is a miss, one exactly at the length a hit;
//   - a ray that starts inside a body hits where it leaves it;
//   - a ray below a box's bottom or above its top misses it (a ray in the
//     plane of a face still sees the box); a capsule's section at the ray's
//     height is a circle of its radius between the cap centres, shrinking in
//     the caps, nothing above or below them.
// Fed the numbers ODE holds (its rotation's first column for the box's axis,
// a direction normalised by ray_direction()), the distances are ODE's bits.
#pragma once

#include <optional>

#include <Eigen/Core>

namespace fleet::sim {

// A ray parallel to the floor at origin_m.z(), at most length_m long.
struct HorizontalRay {
  Eigen::Vector3d origin_m{Eigen::Vector3d::Zero()};
  Eigen::Vector2d direction{1.0, 0.0};  // unit, in the floor plane
  double length_m{};
};

// A box turned about the vertical: its x axis is axis_x (unit), its y axis
// axis_x turned +90 degrees.
struct UprightBox {
  Eigen::Vector3d center_m{Eigen::Vector3d::Zero()};
  Eigen::Vector2d axis_x{1.0, 0.0};
  Eigen::Vector3d half_extents_m{Eigen::Vector3d::Ones()};
};

// A capsule with a vertical axis: a cylinder of radius_m whose axis runs
// half_length_m above and below center_m, capped by half spheres.
struct UprightCapsule {
  Eigen::Vector3d center_m{Eigen::Vector3d::Zero()};
  double radius_m{};
  double half_length_m{};
};

// The unit vector at yaw_rad, normalised as ODE's dGeomRaySet normalises a
// ray's direction (so a ray cast with it is ODE's to the bit).
Eigen::Vector2d ray_direction(double yaw_rad);

// The box's x axis at yaw_rad.
Eigen::Vector2d yaw_axis(double yaw_rad);

// Distance along the ray to the body, if the ray meets it within its length.
std::optional<double> ray_box_distance_m(const HorizontalRay& ray, const UprightBox& box);
std::optional<double> ray_capsule_distance_m(const HorizontalRay& ray, const UprightCapsule& capsule);

}  // namespace fleet::sim
