#include "tests/render/test_log.h"

#include <lcm/eventlog.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <fleet/robot_command_t.hpp>
#include <fleet/fleet_event_t.hpp>

namespace fleet::test {

void write_log(const std::string& path, const std::vector<RawEvent>& events) {
  lcm_eventlog_t* log = lcm_eventlog_create(path.c_str(), "w");
  if (log == nullptr) throw std::runtime_error("cannot write log '" + path + "'");
  for (const RawEvent& source : events) {
    lcm_eventlog_event_t event{};
    event.timestamp = source.timestamp_us;
    event.channellen = static_cast<int32_t>(source.channel.size());
    event.datalen = static_cast<int32_t>(source.data.size());
    event.channel = const_cast<char*>(source.channel.data());
    event.data = const_cast<uint8_t*>(source.data.data());
    if (lcm_eventlog_write_event(log, &event) != 0) {
      lcm_eventlog_destroy(log);
      throw std::runtime_error("cannot write an event to '" + path + "'");
    }
  }
  lcm_eventlog_destroy(log);
}

namespace {

body_t make_body(int32_t id, int8_t kind, float x, float y, float half_x, float half_y,
                 float half_z, float yaw) {
  body_t body{};
  body.id = id;
  body.kind = kind;
  body.x_m = x;
  body.y_m = y;
  body.z_m = half_z;
  body.yaw_rad = yaw;
  body.half_x_m = half_x;
  body.half_y_m = half_y;
  body.half_z_m = half_z;
  return body;
}

}  // namespace

world_state_t synthetic_frame(int64_t tick, int robots) {
  constexpr double kDt = 1.0 / 60.0;
  world_state_t world{};
  world.sim_time_s = static_cast<double>(tick) * kDt;
  world.utime = static_cast<int64_t>(std::llround(world.sim_time_s * 1e6));
  world.run_id = "test-run";
  world.tick = tick;
  world.scenario = "synthetic";
  world.arena_x_m = 20.0f;
  world.arena_y_m = 14.0f;

  int32_t wall = 0;
  world.bodies.push_back(make_body(wall++, body_t::KIND_STATIC, 0, 7.25f, 10, 0.25f, 1, 0));
  world.bodies.push_back(make_body(wall++, body_t::KIND_STATIC, 0, -7.25f, 10, 0.25f, 1, 0));
  world.bodies.push_back(make_body(wall++, body_t::KIND_STATIC, 10.25f, 0, 0.25f, 7, 1, 0));
  world.bodies.push_back(make_body(wall++, body_t::KIND_STATIC, -10.25f, 0, 0.25f, 7, 1, 0));
  world.bodies.push_back(make_body(wall++, body_t::KIND_STATIC, 0, 0, 1, 1, 1, 0.3f));
  world.bodies.push_back(make_body(wall++, body_t::KIND_STATIC, 4, 1, 0.5f, 0.5f, 0.5f, 0));
  world.bodies.push_back(make_body(wall++, body_t::KIND_STATIC, -4, -1, 0.5f, 0.5f, 0.5f, 0));
  const float moving_y = static_cast<float>(5.0 * std::sin(world.sim_time_s));
  world.bodies.push_back(make_body(0, body_t::KIND_MOVING, 6.5f, moving_y, 0.4f, 0.4f, 0.4f, 0));

  for (int id = 0; id < robots; ++id) {
    const float lane_y = static_cast<float>((id % 2 == 0 ? -4.0 : 4.0) + 1.5 * (id / 2));
    const float x = static_cast<float>(-8.0 + 16.0 * std::min(1.0, world.sim_time_s / 1.0));
    world.bodies.push_back(make_body(id, body_t::KIND_ROBOT, x, lane_y, 0.5f, 0.5f, 0.5f, 0));
    robot_state_t robot{};
    robot.robot_id = id;
    robot.status = x >= 8.0f ? robot_state_t::STATUS_REACHED : robot_state_t::STATUS_RUNNING;
    robot.behavior = (tick / 10) % 2 == 0 ? robot_command_t::BEHAVIOR_GOAL_SEEKING
                                          : robot_command_t::BEHAVIOR_BACKWARD_MOVE;
    robot.goal_x_m = 8.0f;
    robot.goal_y_m = lane_y;
    robot.speed_mps = 16.0f;
    robot.active_rays_mask = robot.behavior == robot_command_t::BEHAVIOR_GOAL_SEEKING ? 0 : 0x1;
    for (int ray = 0; ray < 7; ++ray) {
      ray_reading_t reading{};
      static constexpr float kAngles[7] = {0.0f, -0.785f, -0.785f, 0.785f, 0.785f, -1.571f,
                                           1.571f};
      reading.angle_rad = kAngles[ray];
      reading.max_range_m = (ray == 2 || ray == 4) ? 2.0f : 4.0f;
      reading.range_m = ray == 0 ? 2.5f : reading.max_range_m;
      reading.hit_kind = ray == 0 ? ray_reading_t::HIT_STATIC : ray_reading_t::HIT_NONE;
      robot.rays.push_back(reading);
    }
    robot.num_rays = static_cast<int32_t>(robot.rays.size());
    world.robots.push_back(robot);
  }
  world.num_bodies = static_cast<int32_t>(world.bodies.size());
  world.num_robots = static_cast<int32_t>(world.robots.size());
  return world;
}

std::vector<RawEvent> synthetic_run(int frames, int robots) {
  std::vector<RawEvent> events;
  const int64_t wall_start_us = 1'700'000'000'000'000;
  for (int tick = 0; tick < frames; ++tick) {
    const world_state_t world = synthetic_frame(tick, robots);
    const int64_t stamp = wall_start_us + tick * 2000;  // lockstep: faster than real time
    for (int id = 0; id < robots; ++id) {
      robot_command_t command{};
      command.tick = tick;
      command.robot_id = id;
      command.run_id = world.run_id;
      events.push_back(encode_event("FLEET_COMMAND_" + std::to_string(id), command, stamp));
    }
    events.push_back(encode_event("FLEET_WORLD", world, stamp + 1000));
  }
  fleet_event_t end{};
  end.kind = fleet_event_t::RUN_END;
  end.run_id = "test-run";
  end.robot_id = -1;
  end.other_id = -1;
  events.push_back(encode_event("FLEET_EVENTS", end, wall_start_us + frames * 2000));
  return events;
}

std::vector<uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

std::string make_temp_dir(const std::string& tag) {
  namespace fs = std::filesystem;
  const std::string stem = "fleet-" + tag + "-" + std::to_string(::getpid()) + "-";
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const fs::path dir = fs::temp_directory_path() / (stem + std::to_string(attempt));
    if (fs::create_directory(dir)) return dir.string();
  }
  throw std::runtime_error("cannot create a temp dir for " + tag);
}

}  // namespace fleet::test
