#include "tools/render/path_picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tools/render/font.h"
#include "tools/render/palette.h"

namespace fleet::render {
namespace {

void append_spaced(std::vector<Eigen::Vector2f>& points, const Eigen::Vector2f& p, float spacing) {
  if (!points.empty() && (points.back() - p).norm() < spacing) return;
  points.push_back(p);
}

std::vector<Eigen::Vector2f> box_corners(const Body& box) {
  const float c = std::cos(box.yaw_rad), s = std::sin(box.yaw_rad);
  const float hx = box.half_extents_m.x(), hy = box.half_extents_m.y();
  std::vector<Eigen::Vector2f> corners;
  for (const auto& [u, v] : {std::pair{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}}) {
    corners.emplace_back(box.center_m.x() + c * u - s * v, box.center_m.y() + s * u + c * v);
  }
  return corners;
}

}  // namespace

void PathRecorder::add(const Frame& frame) {
  if (first_) {
    first_ = false;
    start_s_ = frame.sim_time_s;
    scene_.scenario = frame.scenario;
    scene_.arena_x_m = frame.arena_x_m;
    scene_.arena_y_m = frame.arena_y_m;
    for (const Body& body : frame.bodies) {
      if (body.kind == BodyKind::kStatic) scene_.static_boxes.push_back(body);
    }
  }
  scene_.duration_s = std::max(scene_.duration_s, frame.sim_time_s - start_s_);
  size_t moving = 0;
  for (const Body& body : frame.bodies) {
    if (body.kind != BodyKind::kMoving && body.kind != BodyKind::kPedestrian) continue;
    if (scene_.moving_tracks_m.size() <= moving) scene_.moving_tracks_m.emplace_back();
    append_spaced(scene_.moving_tracks_m[moving], body.center_m.head<2>(), 0.1f);
    ++moving;
  }
  for (const Robot& robot : frame.robots) {
    auto it = std::lower_bound(scene_.robots.begin(), scene_.robots.end(), robot.id,
                               [](const RobotPath& p, int id) { return p.id < id; });
    if (it == scene_.robots.end() || it->id != robot.id) {
      it = scene_.robots.insert(it, RobotPath{robot.id, {}, robot.goal_m, robot.status});
    }
    it->goal_m = robot.goal_m;
    it->final_status = robot.status;
    if (robot.has_body) append_spaced(it->points_m, robot.body.center_m.head<2>(), min_spacing_m_);
    if (robot.has_body && std::find(frame.at_fault_robots.begin(), frame.at_fault_robots.end(), robot.id) !=
                              frame.at_fault_robots.end()) {
      it->at_fault_contacts_m.push_back(robot.body.center_m.head<2>());
    }
  }
}

PixelMap fit_scene(const PathScene& scene, int width, int height) {
  Eigen::Vector2f lo(-0.5f * scene.arena_x_m, -0.5f * scene.arena_y_m);
  Eigen::Vector2f hi(0.5f * scene.arena_x_m, 0.5f * scene.arena_y_m);
  // Whatever lies outside the nominal arena (or all of it, when the arena has no size) still shows.
  auto include = [&](const Eigen::Vector2f& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const Body& box : scene.static_boxes) {
    for (const auto& corner : box_corners(box)) include(corner);
  }
  for (const RobotPath& path : scene.robots) {
    include(path.goal_m);
    for (const auto& p : path.points_m) include(p);
  }
  Eigen::Vector2f extent = (hi - lo).cwiseMax(Eigen::Vector2f(1.0f, 1.0f));
  const float margin_px = 24.0f;
  const float top_px = 28.0f;  // room for the title
  const float usable_w = std::max(1.0f, static_cast<float>(width) - 2 * margin_px);
  const float usable_h = std::max(1.0f, static_cast<float>(height) - 2 * margin_px - top_px);
  PixelMap map;
  map.scale_px_per_m = std::min(usable_w / extent.x(), usable_h / extent.y());
  const Eigen::Vector2f centre_m = 0.5f * (lo + hi);
  map.origin_px = {0.5f * static_cast<float>(width) - centre_m.x() * map.scale_px_per_m,
                   top_px + 0.5f * (static_cast<float>(height) - top_px) +
                       centre_m.y() * map.scale_px_per_m};
  return map;
}

Image draw_paths(const PathScene& scene, int width, int height) {
  Image image(width, height, {1.0f, 1.0f, 1.0f});
  const PixelMap map = fit_scene(scene, width, height);
  const float px = map.scale_px_per_m;

  // The floor, then a 1 m grid (5 m lines darker) for scale.
  const Eigen::Vector2f floor_lo = map.to_pixel({-0.5f * scene.arena_x_m, 0.5f * scene.arena_y_m});
  const Eigen::Vector2f floor_hi = map.to_pixel({0.5f * scene.arena_x_m, -0.5f * scene.arena_y_m});
  fill_rect(image, static_cast<int>(floor_lo.x()), static_cast<int>(floor_lo.y()),
            static_cast<int>(floor_hi.x()), static_cast<int>(floor_hi.y()), {0.96f, 0.96f, 0.94f});
  const int half_x = static_cast<int>(std::floor(0.5f * scene.arena_x_m));
  const int half_y = static_cast<int>(std::floor(0.5f * scene.arena_y_m));
  for (int i = -half_x; i <= half_x && px >= 4.0f; ++i) {
    const float shade = i % 5 == 0 ? 0.82f : 0.90f;
    draw_line(image, map.to_pixel({static_cast<float>(i), -0.5f * scene.arena_y_m}),
              map.to_pixel({static_cast<float>(i), 0.5f * scene.arena_y_m}), 1.0f,
              {shade, shade, shade});
  }
  for (int j = -half_y; j <= half_y && px >= 4.0f; ++j) {
    const float shade = j % 5 == 0 ? 0.82f : 0.90f;
    draw_line(image, map.to_pixel({-0.5f * scene.arena_x_m, static_cast<float>(j)}),
              map.to_pixel({0.5f * scene.arena_x_m, static_cast<float>(j)}), 1.0f,
              {shade, shade, shade});
  }

  for (const Body& box : scene.static_boxes) {
    std::vector<Eigen::Vector2f> corners;
    for (const auto& c : box_corners(box)) corners.push_back(map.to_pixel(c));
    fill_polygon(image, corners, {0.35f, 0.35f, 0.38f});
  }
  for (const auto& track : scene.moving_tracks_m) {
    for (size_t i = 1; i < track.size(); ++i) {
      draw_line(image, map.to_pixel(track[i - 1]), map.to_pixel(track[i]), 2.0f,
                kMovingObstacleColor, 0.35f);
    }
  }

  const float line_px = std::clamp(0.12f * px, 2.0f, 5.0f);
  const float mark_px = std::clamp(0.5f * px, 4.0f, 12.0f);
  for (const RobotPath& path : scene.robots) {
    const Rgb color = robot_color(path.id);
    for (size_t i = 1; i < path.points_m.size(); ++i) {
      draw_line(image, map.to_pixel(path.points_m[i - 1]), map.to_pixel(path.points_m[i]), line_px,
                color);
    }
    // Start: a hollow square; goal: a disc with a ring (filled when reached).
    if (!path.points_m.empty()) {
      const Eigen::Vector2f s = map.to_pixel(path.points_m.front());
      const int m = static_cast<int>(mark_px);
      fill_rect(image, static_cast<int>(s.x()) - m, static_cast<int>(s.y()) - m,
                static_cast<int>(s.x()) + m + 1, static_cast<int>(s.y()) + m + 1, color);
      fill_rect(image, static_cast<int>(s.x()) - m + 3, static_cast<int>(s.y()) - m + 3,
                static_cast<int>(s.x()) + m - 2, static_cast<int>(s.y()) + m - 2, {1, 1, 1});
    }
    const Eigen::Vector2f g = map.to_pixel(path.goal_m);
    draw_circle(image, g, mark_px, 2.5f, color);
    fill_circle(image, g, 0.5f * mark_px, color,
                path.final_status == RobotStatus::kReached ? 1.0f : 0.35f);
  }
  // At-fault contacts last, over every path: a black-edged red cross at the robot's centre.
  for (const RobotPath& path : scene.robots) {
    for (const Eigen::Vector2f& contact : path.at_fault_contacts_m) {
      const Eigen::Vector2f c = map.to_pixel(contact);
      const float r = 0.8f * mark_px;
      for (const auto& [width_px, rgb] : {std::pair{5.0f, Rgb{0.0f, 0.0f, 0.0f}}, {2.5f, kContactColor}}) {
        draw_line(image, c + Eigen::Vector2f(-r, -r), c + Eigen::Vector2f(r, r), width_px, rgb);
        draw_line(image, c + Eigen::Vector2f(-r, r), c + Eigen::Vector2f(r, -r), width_px, rgb);
      }
    }
  }

  char title[160];
  std::snprintf(title, sizeof title, "%s  %d robots  %.1f s",
                scene.scenario.empty() ? "fleet" : scene.scenario.c_str(),
                static_cast<int>(scene.robots.size()), scene.duration_s);
  draw_text(image, 24, 8, title, {0.1f, 0.1f, 0.1f}, 2);
  int legend_x = width - 24;
  for (auto it = scene.robots.rbegin(); it != scene.robots.rend() && legend_x > width / 2; ++it) {
    const std::string label = std::to_string(it->id);
    legend_x -= text_width(label, 2) + 22;
    fill_rect(image, legend_x, 9, legend_x + 12, 21, robot_color(it->id));
    draw_text(image, legend_x + 16, 8, label, {0.1f, 0.1f, 0.1f}, 2);
  }
  return image;
}

}  // namespace fleet::render
