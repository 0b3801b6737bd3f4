#include "tools/render/camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace fleet::render {
namespace {

constexpr float kPi = 3.14159265358979f;

}  // namespace

ViewMode parse_view_mode(const std::string& name) {
  if (name == "chase") return ViewMode::kChase;
  if (name == "top") return ViewMode::kTop;
  if (name == "orbit") return ViewMode::kOrbit;
  throw std::invalid_argument("unknown view '" + name + "' (expected chase, top or orbit)");
}

std::string to_string(ViewMode mode) {
  switch (mode) {
    case ViewMode::kChase: return "chase";
    case ViewMode::kTop: return "top";
    case ViewMode::kOrbit: return "orbit";
  }
  return "top";
}

Camera top_camera(float arena_x_m, float arena_y_m, float aspect) {
  const float margin = 1.05f;
  const float half_x = std::max(arena_x_m, 1.0f) * 0.5f * margin;
  const float half_y = std::max(arena_y_m, 1.0f) * 0.5f * margin;
  Camera camera;
  camera.orthographic = true;
  camera.ortho_half_height_m = std::max(half_y, half_x / std::max(aspect, 1e-3f));
  camera.eye_m = {0.0f, 0.0f, 100.0f};
  camera.target_m = Eigen::Vector3f::Zero();
  camera.up = Eigen::Vector3f::UnitY();
  camera.near_m = 1.0f;
  camera.far_m = 200.0f;
  return camera;
}

Camera chase_camera(const Eigen::Vector3f& robot_m, float heading_rad) {
  const Eigen::Vector3f forward(std::cos(heading_rad), std::sin(heading_rad), 0.0f);
  Camera camera;
  camera.eye_m = robot_m - 7.0f * forward + Eigen::Vector3f(0.0f, 0.0f, 4.5f);
  camera.target_m = robot_m + 3.0f * forward;
  camera.up = Eigen::Vector3f::UnitZ();
  camera.fov_y_rad = 60.0f * kPi / 180.0f;
  camera.near_m = 0.2f;
  camera.far_m = 300.0f;
  return camera;
}

Camera orbit_camera(float arena_x_m, float arena_y_m, double sim_time_s, double period_s) {
  // Far enough that the nearest arena corner stays in view at every angle.
  const float radius = 0.8f * std::max(std::hypot(arena_x_m, arena_y_m), 4.0f);
  const double turns = period_s > 0.0 ? sim_time_s / period_s : 0.0;
  const float angle = static_cast<float>(2.0 * M_PI * (turns - std::floor(turns))) - 0.5f * kPi;
  Camera camera;
  camera.eye_m = {radius * std::cos(angle), radius * std::sin(angle), 0.65f * radius};
  camera.target_m = Eigen::Vector3f::Zero();
  camera.up = Eigen::Vector3f::UnitZ();
  camera.fov_y_rad = 55.0f * kPi / 180.0f;
  camera.near_m = 0.5f;
  camera.far_m = 6.0f * radius + 100.0f;
  return camera;
}

float approach_angle(float current_rad, float target_rad, float fraction) {
  float diff = std::remainder(target_rad - current_rad, 2.0f * kPi);
  return std::remainder(current_rad + std::clamp(fraction, 0.0f, 1.0f) * diff, 2.0f * kPi);
}

Eigen::Matrix4f view_matrix(const Camera& camera) {
  // gluLookAt's matrix.
  const Eigen::Vector3f f = (camera.target_m - camera.eye_m).normalized();
  Eigen::Vector3f s = f.cross(camera.up);
  if (s.norm() < 1e-6f) s = f.cross(Eigen::Vector3f::UnitX());  // up parallel to the view
  s.normalize();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(camera.eye_m);
  m(1, 3) = -u.dot(camera.eye_m);
  m(2, 3) = f.dot(camera.eye_m);
  return m;
}

Eigen::Matrix4f projection_matrix(const Camera& camera, float aspect) {
  const float n = camera.near_m;
  const float f = camera.far_m;
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  if (camera.orthographic) {
    // glOrtho(-w, w, -h, h, n, f).
    const float h = camera.ortho_half_height_m;
    const float w = h * aspect;
    m(0, 0) = 1.0f / w;
    m(1, 1) = 1.0f / h;
    m(2, 2) = -2.0f / (f - n);
    m(2, 3) = -(f + n) / (f - n);
    m(3, 3) = 1.0f;
    return m;
  }
  // gluPerspective.
  const float cot = 1.0f / std::tan(0.5f * camera.fov_y_rad);
  m(0, 0) = cot / aspect;
  m(1, 1) = cot;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2.0f * f * n / (n - f);
  m(3, 2) = -1.0f;
  return m;
}

bool project_to_pixel(const Camera& camera, int width, int height, const Eigen::Vector3f& point_m,
                      Eigen::Vector2f& pixel) {
  const float aspect = static_cast<float>(width) / static_cast<float>(std::max(height, 1));
  const Eigen::Vector4f clip =
      projection_matrix(camera, aspect) * view_matrix(camera) * point_m.homogeneous();
  if (clip.w() <= 0.0f) return false;
  const Eigen::Vector3f ndc = clip.head<3>() / clip.w();
  if (ndc.z() < -1.0f || ndc.z() > 1.0f) return false;
  pixel = {(ndc.x() + 1.0f) * 0.5f * static_cast<float>(width),
           (1.0f - ndc.y()) * 0.5f * static_cast<float>(height)};
  return true;
}

}  // namespace fleet::render
