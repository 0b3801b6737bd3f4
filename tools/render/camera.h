// Camera placement for the three views and the matrices OpenGL needs. Pure
// math: the GL renderer loads these with glLoadMatrixf (Eigen is column-major,
// as OpenGL expects).
#pragma once

#include <string>

#include <Eigen/Core>

namespace fleet::render {

enum class ViewMode { kChase, kTop, kOrbit };

// "chase" | "top" | "orbit"; throws std::invalid_argument otherwise.
ViewMode parse_view_mode(const std::string& name);
std::string to_string(ViewMode mode);

struct Camera {
  Eigen::Vector3f eye_m{0.0f, 0.0f, 10.0f};
  Eigen::Vector3f target_m{Eigen::Vector3f::Zero()};
  Eigen::Vector3f up{Eigen::Vector3f::UnitY()};
  bool orthographic{false};
  float fov_y_rad{0.9f};         // perspective only
  float ortho_half_height_m{};   // orthographic only; width follows the aspect
  float near_m{0.1f};
  float far_m{500.0f};
};

// Straight down on the whole arena (plus a margin), x to the right, y up the image.
Camera top_camera(float arena_x_m, float arena_y_m, float aspect);

// Behind and above a robot at `robot_m` heading `heading_rad`, looking a little ahead of it.
Camera chase_camera(const Eigen::Vector3f& robot_m, float heading_rad);

// Circles the arena centre once every `period_s` of sim time, from high enough to see it all.
Camera orbit_camera(float arena_x_m, float arena_y_m, double sim_time_s, double period_s = 60.0);

// Moves `current_rad` toward `target_rad` by `fraction` of the shortest angular
// difference: smooths the chase camera while a robot turns on the spot.
float approach_angle(float current_rad, float target_rad, float fraction);

Eigen::Matrix4f view_matrix(const Camera& camera);
Eigen::Matrix4f projection_matrix(const Camera& camera, float aspect);

// Where a world point lands in a width x height image (pixel x right, y down);
// false when the point is behind the camera or outside the depth range.
bool project_to_pixel(const Camera& camera, int width, int height, const Eigen::Vector3f& point_m,
                      Eigen::Vector2f& pixel);

}  // namespace fleet::render
