// The top-view picture of every robot's path over the scenario (the thesis'
// Figure 4.15): boxes, each robot's start and goal, its path in its colour,
// a cross where it caused a contact.
// A software rasteriser: no GL.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "tools/render/frame.h"
#include "tools/render/image.h"

namespace fleet::render {

struct RobotPath {
  int id{};
  std::vector<Eigen::Vector2f> points_m;  // in time order; the first is the start
  Eigen::Vector2f goal_m{Eigen::Vector2f::Zero()};
  RobotStatus final_status{RobotStatus::kRunning};
  std::vector<Eigen::Vector2f> at_fault_contacts_m;  // where it was when it caused a contact
};

struct PathScene {
  std::string scenario;
  float arena_x_m{};
  float arena_y_m{};
  std::vector<Body> static_boxes;               // from the first frame
  std::vector<std::vector<Eigen::Vector2f>> moving_tracks_m;  // drawn faintly
  std::vector<RobotPath> robots;                // ordered by id
  double duration_s{};
};

// Collects a PathScene frame by frame (keeps points at least `min_spacing_m` apart).
class PathRecorder {
 public:
  explicit PathRecorder(float min_spacing_m = 0.02f) : min_spacing_m_(min_spacing_m) {}
  void add(const Frame& frame);
  const PathScene& scene() const { return scene_; }

 private:
  float min_spacing_m_;
  bool first_{true};
  double start_s_{};
  PathScene scene_;
};

// World (x right, y up) to pixels: fits the arena (or, if it has no size, the
// drawn content) with a margin, same scale on both axes.
struct PixelMap {
  float scale_px_per_m{1.0f};
  Eigen::Vector2f origin_px{Eigen::Vector2f::Zero()};  // pixel of world (0, 0)
  Eigen::Vector2f to_pixel(const Eigen::Vector2f& world_m) const {
    return {origin_px.x() + world_m.x() * scale_px_per_m,
            origin_px.y() - world_m.y() * scale_px_per_m};
  }
};
PixelMap fit_scene(const PathScene& scene, int width, int height);

Image draw_paths(const PathScene& scene, int width, int height);

}  // namespace fleet::render
