#include "tools/render/scene_renderer.h"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "tools/render/palette.h"

namespace fleet::render {
namespace {

constexpr float kRadToDeg = 57.2957795f;

void color(const Rgb& c, float alpha = 1.0f) { glColor4f(c.r, c.g, c.b, alpha); }

// FNV-1a over the static boxes' numbers: tells when the arena changed.
uint64_t static_hash(const Frame& frame) {
  uint64_t hash = 1469598103934665603ull;
  auto mix_in = [&hash](float value) {
    uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    hash = (hash ^ bits) * 1099511628211ull;
  };
  mix_in(frame.arena_x_m);
  mix_in(frame.arena_y_m);
  for (const Body& body : frame.bodies) {
    if (body.kind != BodyKind::kStatic) continue;
    mix_in(body.center_m.x());
    mix_in(body.center_m.y());
    mix_in(body.center_m.z());
    mix_in(body.yaw_rad);
    mix_in(body.half_extents_m.x());
    mix_in(body.half_extents_m.y());
    mix_in(body.half_extents_m.z());
  }
  return hash;
}

void draw_unit_cube() {
  struct Face {
    float normal[3];
    float corners[4][3];  // counter-clockwise seen from outside
  };
  static constexpr Face kFaces[6] = {
      {{1, 0, 0}, {{1, -1, -1}, {1, 1, -1}, {1, 1, 1}, {1, -1, 1}}},
      {{-1, 0, 0}, {{-1, 1, -1}, {-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}}},
      {{0, 1, 0}, {{1, 1, -1}, {-1, 1, -1}, {-1, 1, 1}, {1, 1, 1}}},
      {{0, -1, 0}, {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}}},
      {{0, 0, 1}, {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}}},
      {{0, 0, -1}, {{-1, 1, -1}, {1, 1, -1}, {1, -1, -1}, {-1, -1, -1}}},
  };
  glBegin(GL_QUADS);
  for (const Face& face : kFaces) {
    glNormal3fv(face.normal);
    for (const auto& corner : face.corners) glVertex3fv(corner);
  }
  glEnd();
}

void push_body_transform(const Body& body) {
  glPushMatrix();
  glTranslatef(body.center_m.x(), body.center_m.y(), body.center_m.z());
  glRotatef(body.yaw_rad * kRadToDeg, 0, 0, 1);
  glScalef(body.half_extents_m.x(), body.half_extents_m.y(), body.half_extents_m.z());
}

}  // namespace

SceneRenderer::SceneRenderer(int width, int height)
    : width_(width), height_(height), image_(width, height) {
  rgba_.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (context == nullptr) throw std::runtime_error("OSMesa: cannot create a context");
  context_ = context;
  if (!OSMesaMakeCurrent(context, rgba_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(context);
    throw std::runtime_error("OSMesa: cannot bind a " + std::to_string(width) + "x" +
                             std::to_string(height) + " buffer");
  }

  glViewport(0, 0, width, height);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);  // bodies are scaled unit cubes
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glShadeModel(GL_SMOOTH);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_LINE_SMOOTH);
  glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
  // A key light from above and a weaker fill from the other side, so no face is black.
  const float ambient[4] = {0.42f, 0.42f, 0.45f, 1.0f};
  const float key[4] = {0.62f, 0.62f, 0.58f, 1.0f};
  const float fill[4] = {0.28f, 0.28f, 0.32f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, key);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fill);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);

  cube_list_ = glGenLists(4);
  sphere_list_ = cube_list_ + 1;
  static_list_ = cube_list_ + 2;
  cylinder_list_ = cube_list_ + 3;
  glNewList(cube_list_, GL_COMPILE);
  draw_unit_cube();
  glEndList();
  GLUquadric* quadric = gluNewQuadric();
  gluQuadricNormals(quadric, GLU_SMOOTH);
  glNewList(sphere_list_, GL_COMPILE);
  gluSphere(quadric, 1.0, 20, 14);
  glEndList();
  // Unit upright cylinder filling [-1, 1]^3 (a pedestrian once scaled by its half-extents), capped on top.
  glNewList(cylinder_list_, GL_COMPILE);
  glTranslatef(0.0f, 0.0f, -1.0f);
  gluCylinder(quadric, 1.0, 1.0, 2.0, 16, 1);
  glTranslatef(0.0f, 0.0f, 2.0f);
  gluDisk(quadric, 0.0, 1.0, 16, 1);
  glTranslatef(0.0f, 0.0f, -1.0f);
  glEndList();
  gluDeleteQuadric(quadric);
}

SceneRenderer::~SceneRenderer() {
  if (context_ != nullptr) {
    glDeleteLists(cube_list_, 4);
    OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
  }
}

Image& SceneRenderer::render(const Frame& frame, const Camera& camera, const TrailSet& trails,
                             double trail_fade_s) {
  ensure_static_list(frame);
  const float aspect = static_cast<float>(width_) / static_cast<float>(height_);
  const Rgb& sky = camera.orthographic ? kGroundColor : kSkyColor;
  glClearColor(sky.r, sky.g, sky.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(projection_matrix(camera, aspect).data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(view_matrix(camera).data());
  const float key_dir[4] = {0.35f, 0.25f, 1.0f, 0.0f};  // directional, in world coordinates
  const float fill_dir[4] = {-0.5f, -0.6f, 0.4f, 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, key_dir);
  glLightfv(GL_LIGHT1, GL_POSITION, fill_dir);

  glEnable(GL_LIGHTING);
  glCallList(static_list_);
  glDisable(GL_LIGHTING);
  draw_trails(frame, trails, trail_fade_s);
  glEnable(GL_LIGHTING);
  color(kMovingObstacleColor);
  for (const Body& body : frame.bodies) {
    if (body.kind != BodyKind::kMoving) continue;
    push_body_transform(body);
    glCallList(cube_list_);
    glPopMatrix();
  }
  color(kPedestrianColor);
  for (const Body& body : frame.bodies) {
    if (body.kind != BodyKind::kPedestrian) continue;
    push_body_transform(body);
    glCallList(cylinder_list_);
    glPopMatrix();
  }
  draw_robots(frame);
  draw_ghosts(frame);
  glDisable(GL_LIGHTING);
  draw_rays(frame);
  read_back();
  return image_;
}

void SceneRenderer::ensure_static_list(const Frame& frame) {
  const uint64_t key = static_hash(frame);
  if (key == static_key_ && static_key_ != 0) return;
  static_key_ = key;
  glNewList(static_list_, GL_COMPILE);
  draw_ground(frame);
  color(kStaticBoxColor);
  for (const Body& body : frame.bodies) {
    if (body.kind != BodyKind::kStatic) continue;
    push_body_transform(body);
    glCallList(cube_list_);
    glPopMatrix();
  }
  glEndList();
}

void SceneRenderer::draw_ground(const Frame& frame) {
  const float hx = 0.5f * std::max(frame.arena_x_m, 1.0f);
  const float hy = 0.5f * std::max(frame.arena_y_m, 1.0f);
  // The floor reaches past the arena so perspective views do not see its edge at once.
  const float pad = 0.5f * std::max(hx, hy);
  color(mix(kGroundColor, {0.5f, 0.5f, 0.5f}, 0.25f));
  glNormal3f(0, 0, 1);
  glBegin(GL_QUADS);
  glVertex3f(-hx - pad, -hy - pad, -0.01f);
  glVertex3f(hx + pad, -hy - pad, -0.01f);
  glVertex3f(hx + pad, hy + pad, -0.01f);
  glVertex3f(-hx - pad, hy + pad, -0.01f);
  color(kGroundColor);
  glVertex3f(-hx, -hy, 0.0f);
  glVertex3f(hx, -hy, 0.0f);
  glVertex3f(hx, hy, 0.0f);
  glVertex3f(-hx, hy, 0.0f);
  glEnd();
  glDisable(GL_LIGHTING);
  glLineWidth(1.0f);
  color(kGridColor);
  // 1 m squares on small arenas, 5 m or 10 m on big ones, so the grid stays a grid.
  const float span = 2.0f * std::max(hx, hy);
  const float step = span <= 30.0f ? 1.0f : (span <= 150.0f ? 5.0f : 10.0f);
  glBegin(GL_LINES);
  for (float x = -std::floor(hx / step) * step; x <= hx; x += step) {
    glVertex3f(x, -hy, 0.005f);
    glVertex3f(x, hy, 0.005f);
  }
  for (float y = -std::floor(hy / step) * step; y <= hy; y += step) {
    glVertex3f(-hx, y, 0.005f);
    glVertex3f(hx, y, 0.005f);
  }
  glEnd();
  glEnable(GL_LIGHTING);
}

// The other run's robots: translucent, in their own colours, over everything opaque.
void SceneRenderer::draw_ghosts(const Frame& frame) {
  if (frame.ghosts.empty()) return;
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  for (const Body& body : frame.ghosts) {
    push_body_transform(body);
    color(mix(robot_color(body.id), {1, 1, 1}, 0.4f), 0.45f);
    glCallList(cube_list_);
    glPopMatrix();
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void SceneRenderer::draw_robots(const Frame& frame) {
  for (const Robot& robot : frame.robots) {
    const Rgb own = robot_color(robot.id);
    // Goal: a sphere in the robot's colour, resting on the floor.
    glPushMatrix();
    glTranslatef(robot.goal_m.x(), robot.goal_m.y(), 0.5f);
    glScalef(0.5f, 0.5f, 0.5f);
    color(mix(own, {1, 1, 1}, 0.25f));
    glCallList(sphere_list_);
    glPopMatrix();
    if (!robot.has_body) continue;

    const Body& body = robot.body;
    push_body_transform(body);
    color(robot.status == RobotStatus::kLost ? mix(own, {0.3f, 0.3f, 0.3f}, 0.7f) : own);
    glCallList(cube_list_);
    glPopMatrix();

    // Roof: red while avoiding (the thesis' red robot), the body colour lightened otherwise.
    Body roof = body;
    roof.center_m.z() += body.half_extents_m.z() + 0.06f;
    roof.half_extents_m = {body.half_extents_m.x() * 0.85f, body.half_extents_m.y() * 0.85f, 0.06f};
    push_body_transform(roof);
    color(is_avoiding(robot.behavior) ? kAvoidRed : mix(own, {1, 1, 1}, 0.3f));
    glCallList(cube_list_);
    glPopMatrix();

    // Nose: a dark block at the front shows the heading.
    Body nose = body;
    const float c = std::cos(body.yaw_rad), s = std::sin(body.yaw_rad);
    const float ahead = body.half_extents_m.x() + 0.08f;
    nose.center_m += Eigen::Vector3f(c * ahead, s * ahead, 0.15f * body.half_extents_m.z());
    nose.half_extents_m = {0.08f, body.half_extents_m.y() * 0.4f, body.half_extents_m.z() * 0.3f};
    push_body_transform(nose);
    color({0.12f, 0.12f, 0.14f});
    glCallList(cube_list_);
    glPopMatrix();
  }
}

void SceneRenderer::draw_rays(const Frame& frame) {
  glEnable(GL_BLEND);
  for (const Robot& robot : frame.robots) {
    if (!robot.has_body) continue;
    const Body& body = robot.body;
    const float z = body.center_m.z();
    for (const Ray& ray : robot.rays) {
      const float angle = body.yaw_rad + ray.angle_rad;
      const float range = std::max(0.0f, std::min(ray.range_m, ray.max_range_m));
      const float x1 = body.center_m.x() + range * std::cos(angle);
      const float y1 = body.center_m.y() + range * std::sin(angle);
      glLineWidth(ray.active ? 3.0f : 1.5f);
      glBegin(GL_LINES);
      color(ray.active ? kActiveRayColor : kRayColor, ray.active ? 0.95f : 0.6f);
      glVertex3f(body.center_m.x(), body.center_m.y(), z);
      glVertex3f(x1, y1, z);
      glEnd();
      if (ray.hit_kind != 0) {
        glPointSize(ray.active ? 7.0f : 5.0f);
        glBegin(GL_POINTS);
        color(ray.active ? kActiveRayColor : Rgb{0.1f, 0.35f, 0.1f});
        glVertex3f(x1, y1, z);
        glEnd();
      }
    }
  }
  glDisable(GL_BLEND);
}

void SceneRenderer::draw_trails(const Frame& frame, const TrailSet& trails, double fade_s) {
  glEnable(GL_BLEND);
  glDepthMask(GL_FALSE);
  glLineWidth(3.0f);
  for (const auto& [id, trail] : trails.trails()) {
    const Rgb own = robot_color(id);
    glBegin(GL_LINE_STRIP);
    for (size_t i = 0; i < trail.size(); ++i) {
      const TrailPoint& p = trail.at(i);
      color(own, 0.9f * trail_alpha(frame.sim_time_s - p.time_s, fade_s));
      glVertex3f(p.x_m, p.y_m, 0.02f);
    }
    glEnd();
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void SceneRenderer::read_back() {
  glFinish();
  // OSMesa renders into rgba_ with the bottom row first; images are top row first.
  const size_t w = static_cast<size_t>(width_);
  for (int y = 0; y < height_; ++y) {
    const uint8_t* src = rgba_.data() + static_cast<size_t>(height_ - 1 - y) * w * 4;
    uint8_t* dst = image_.rgb.data() + static_cast<size_t>(y) * w * 3;
    for (size_t x = 0; x < w; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
}

}  // namespace fleet::render
