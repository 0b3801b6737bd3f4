#include "tools/render/frame_decode.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "protocol/wire_codes.h"

namespace fleet::render {
namespace {

[[noreturn]] void fail(const fleet::world_state_t& message, const std::string& what) {
  throw std::runtime_error("FLEET_WORLD tick " + std::to_string(message.tick) + ": " + what);
}

Body to_body(const fleet::body_t& source) {
  Body body;
  body.id = source.id;
  body.kind = protocol::body_kind_from_wire(source.kind).value_or(BodyKind::kStatic);  // checked by to_frame
  body.center_m = {source.x_m, source.y_m, source.z_m};
  body.yaw_rad = source.yaw_rad;
  body.half_extents_m = {source.half_x_m, source.half_y_m, source.half_z_m};
  return body;
}

}  // namespace

void to_frame(const fleet::world_state_t& message, Frame& frame) {
  if (message.num_bodies != static_cast<int32_t>(message.bodies.size()) ||
      message.num_robots != static_cast<int32_t>(message.robots.size())) {
    fail(message, "array counts do not match their arrays");
  }
  frame.tick = message.tick;
  frame.sim_time_s = message.sim_time_s;
  frame.scenario = message.scenario;
  frame.arena_x_m = message.arena_x_m;
  frame.arena_y_m = message.arena_y_m;
  frame.bodies.clear();
  frame.robots.resize(message.robots.size());

  for (size_t i = 0; i < message.robots.size(); ++i) {
    const fleet::robot_state_t& source = message.robots[i];
    if (source.num_rays != static_cast<int32_t>(source.rays.size())) {
      fail(message, "robot " + std::to_string(source.robot_id) + " ray count mismatch");
    }
    Robot& robot = frame.robots[i];
    robot.id = source.robot_id;
    robot.status = protocol::robot_status_from_wire(source.status).value_or(RobotStatus::kRunning);
    robot.behavior = source.behavior;
    robot.goal_m = {source.goal_x_m, source.goal_y_m};
    robot.speed_mps = source.speed_mps;
    robot.has_body = false;
    robot.body = Body{};
    robot.rays.resize(source.rays.size());
    for (size_t r = 0; r < source.rays.size(); ++r) {
      const fleet::ray_reading_t& ray = source.rays[r];
      const auto mask = static_cast<uint32_t>(source.active_rays_mask);
      const bool active = r < 32 && ((mask >> r) & 1u) != 0;
      robot.rays[r] = Ray{ray.angle_rad, ray.max_range_m, ray.range_m, ray.hit_kind, active};
    }
  }
  std::sort(frame.robots.begin(), frame.robots.end(),
            [](const Robot& a, const Robot& b) { return a.id < b.id; });

  for (const fleet::body_t& source : message.bodies) {
    if (!protocol::body_kind_from_wire(source.kind)) {
      fail(message, "body " + std::to_string(source.id) + " has unknown kind " +
                        std::to_string(source.kind));
    }
    Body body = to_body(source);
    if (body.kind != BodyKind::kRobot) {
      frame.bodies.push_back(body);
      continue;
    }
    auto robot = std::lower_bound(frame.robots.begin(), frame.robots.end(), body.id,
                                  [](const Robot& r, int id) { return r.id < id; });
    if (robot != frame.robots.end() && robot->id == body.id) {
      robot->has_body = true;
      robot->body = body;
    }
  }
}

void statics_of(const fleet::scene_t& scene, std::vector<Body>& statics) {
  statics.clear();
  for (const fleet::body_t& source : scene.statics) {
    if (protocol::body_kind_from_wire(source.kind)) statics.push_back(to_body(source));
  }
}

Frame to_frame(const fleet::world_state_t& message) {
  Frame frame;
  to_frame(message, frame);
  return frame;
}

}  // namespace fleet::render
