// Offscreen OpenGL (OSMesa, fixed-function) drawing of one Frame: lit ground
// and grid, static boxes (one display list, rebuilt only when they change),
// moving obstacles, robots coloured by id with a red roof while avoiding, their
// rays, goals as spheres and fading trails. The overlay is drawn afterwards in
// software (overlay.h) on the returned image.
#pragma once

#include <cstdint>
#include <vector>

#include "tools/render/camera.h"
#include "tools/render/frame.h"
#include "tools/render/image.h"
#include "tools/render/trail.h"

namespace fleet::render {

class SceneRenderer {
 public:
  // Throws std::runtime_error when OSMesa cannot make a context.
  SceneRenderer(int width, int height);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Draws `frame`; the image (top row first) stays valid until the next call.
  Image& render(const Frame& frame, const Camera& camera, const TrailSet& trails,
                double trail_fade_s = 12.0);

 private:
  void ensure_static_list(const Frame& frame);
  void draw_ground(const Frame& frame);
  void draw_robots(const Frame& frame);
  void draw_ghosts(const Frame& frame);
  void draw_rays(const Frame& frame);
  void draw_trails(const Frame& frame, const TrailSet& trails, double fade_s);
  void read_back();

  int width_{};
  int height_{};
  void* context_{nullptr};       // OSMesaContext
  std::vector<uint8_t> rgba_;    // OSMesa's colour buffer, bottom row first
  Image image_;
  unsigned cube_list_{};         // unit cube [-1, 1]^3 with normals
  unsigned sphere_list_{};       // unit sphere
  unsigned static_list_{};       // every static box of the current arena
  unsigned cylinder_list_{};     // unit upright cylinder: pedestrians
  uint64_t static_key_{};        // hash of the static boxes in static_list_
};

}  // namespace fleet::render
