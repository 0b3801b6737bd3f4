#include "tools/render/render_app.h"

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fleet/fleet_event_t.hpp>
#include <fleet/world_state_t.hpp>

#include "tools/log/log_reader.h"
#include "tools/render/frame_decode.h"
#include "tools/render/frame_selection.h"
#include "tools/render/overlay.h"
#include "tools/render/path_picture.h"
#include "tools/render/png.h"
#include "tools/render/progress.h"
#include "tools/render/scene_renderer.h"
#include "tools/render/video_encoder.h"

namespace fleet::render {
namespace {

constexpr const char* kWorldChannel = "FLEET_WORLD";
constexpr const char* kSceneChannel = "FLEET_SCENE";  // the statics, before the frames that need them
constexpr const char* kEventsChannel = "FLEET_EVENTS";  // contacts, for the path picture's crosses

// The world says who caused a contact only in the event's text (run_coordinator.cc).
bool at_fault_contact(const fleet::fleet_event_t& event) {
  return event.kind == fleet::fleet_event_t::COLLISION && event.text.find("at fault") != std::string::npos;
}

// Feeds each decodable FLEET_WORLD frame of the log to `visit(index, frame)`.
struct WorldPass {
  int64_t world_messages{};
  int64_t undecodable{};
  int64_t other_events{};
  log::ReadReport report;
};

template <class Visit>
WorldPass for_each_world_frame(const std::string& path, Visit&& visit) {
  WorldPass pass;
  log::LogReader reader(path);
  log::LogEvent event;
  fleet::world_state_t message;
  fleet::scene_t scene;
  fleet::fleet_event_t fleet_event;
  std::vector<Body> statics;
  std::vector<int> at_fault_robots;  // since the last frame
  Frame frame;
  int64_t index = 0;
  while (reader.next(event)) {
    if (event.channel == kEventsChannel) {
      const int size = static_cast<int>(event.data.size());
      if (fleet_event.decode(event.data.data(), 0, size) == size && at_fault_contact(fleet_event)) {
        at_fault_robots.push_back(fleet_event.robot_id);
      }
      ++pass.other_events;
      continue;
    }
    if (event.channel == kSceneChannel) {
      const int size = static_cast<int>(event.data.size());
      if (scene.decode(event.data.data(), 0, size) == size) {
        statics_of(scene, statics);
      } else {
        ++pass.undecodable;
      }
      continue;
    }
    if (event.channel != kWorldChannel) {
      ++pass.other_events;
      continue;
    }
    ++pass.world_messages;
    const int size = static_cast<int>(event.data.size());
    bool ok = message.decode(event.data.data(), 0, size) == size;
    if (ok) {
      try {
        to_frame(message, frame);
        frame.bodies.insert(frame.bodies.begin(), statics.begin(), statics.end());
      } catch (const std::runtime_error&) {
        ok = false;
      }
    }
    if (!ok) {
      ++pass.undecodable;
      continue;
    }
    frame.at_fault_robots.swap(at_fault_robots);
    at_fault_robots.clear();
    visit(index++, frame);
  }
  pass.report = reader.report();
  return pass;
}

class Progress {
 public:
  Progress(std::ostream& err, bool enabled, int64_t total)
      : err_(err), enabled_(enabled), total_(total), start_(Clock::now()), last_(start_) {}
  void update(int64_t done) {
    if (!enabled_) return;
    const auto now = Clock::now();
    if (done < total_ && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    const double elapsed_s = std::chrono::duration<double>(now - start_).count();
    err_ << "\r" << progress_line(done, total_, elapsed_s) << std::flush;
    shown_ = true;
  }
  void end() {
    if (shown_) err_ << "\n";
    shown_ = false;
  }
  double elapsed_s() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  using Clock = std::chrono::steady_clock;
  std::ostream& err_;
  bool enabled_;
  int64_t total_;
  Clock::time_point start_;
  Clock::time_point last_;
  bool shown_{false};
};

std::string skipped_note(const std::string& path, const WorldPass& pass) {
  std::ostringstream note;
  if (!pass.report.problem.empty()) note << pass.report.problem;
  if (pass.undecodable > 0) {
    note << (note.tellp() > 0 ? "; " : "log '" + path + "': ") << pass.undecodable << " of "
         << pass.world_messages << " FLEET_WORLD messages undecodable";
  }
  return note.str();
}

// Fails early with the reason, rather than after ffmpeg has read the first frames.
void check_writable(const std::string& file, const char* what) {
  FILE* probe = std::fopen(file.c_str(), "ab");
  if (probe == nullptr) {
    throw std::runtime_error(std::string("cannot write ") + what + " '" + file +
                             "': " + std::strerror(errno));
  }
  std::fclose(probe);
}

std::string robot_list(const std::set<int>& ids) {
  std::string list;
  for (int id : ids) list += (list.empty() ? "" : ", ") + std::to_string(id);
  return list.empty() ? "none" : list;
}

// The chase camera's memory: smoothed heading, and the last place the robot was seen.
struct ChaseState {
  bool started{false};
  float yaw_rad{};
  Eigen::Vector3f position_m{Eigen::Vector3f::Zero()};
  // A followed pedestrian: its speed from the last two frames it was seen in
  // (bodies carry no velocity), its heading the direction it walked.
  double seen_s{0.0};
  float speed_mps{0.0f};
};

// Follows pedestrian `id` of the frame, if it is there.
void follow_pedestrian(const Frame& frame, int id, ChaseState& chase) {
  for (const Body& body : frame.bodies) {
    if (body.kind != BodyKind::kPedestrian || body.id != id) continue;
    if (chase.started && frame.sim_time_s > chase.seen_s) {
      const Eigen::Vector2f step = body.center_m.head<2>() - chase.position_m.head<2>();
      chase.speed_mps = step.norm() / static_cast<float>(frame.sim_time_s - chase.seen_s);
      if (step.norm() > 1e-4f) {
        chase.yaw_rad = approach_angle(chase.yaw_rad, std::atan2(step.y(), step.x()), 0.2f);
      }
    }
    chase.started = true;
    chase.seen_s = frame.sim_time_s;
    chase.position_m = body.center_m;
  }
}

// The extent the top and orbit views frame: the arena, grown to any wall or box outside it.
Eigen::Vector2f view_extent(const Frame& frame) {
  Eigen::Vector2f half(0.5f * frame.arena_x_m, 0.5f * frame.arena_y_m);
  for (const Body& body : frame.bodies) {
    if (body.kind != BodyKind::kStatic) continue;
    const float c = std::fabs(std::cos(body.yaw_rad)), s = std::fabs(std::sin(body.yaw_rad));
    const float hx = body.half_extents_m.x(), hy = body.half_extents_m.y();
    const Eigen::Vector2f reach(c * hx + s * hy, s * hx + c * hy);
    half = half.cwiseMax(body.center_m.head<2>().cwiseAbs() + reach);
  }
  return 2.0f * half;
}

Camera camera_for(const RenderOptions& options, const Frame& frame, float aspect,
                  ChaseState& chase) {
  const Eigen::Vector2f extent = view_extent(frame);
  const float view_x_m = extent.x();
  const float view_y_m = extent.y();
  switch (options.view) {
    case ViewMode::kTop: return top_camera(view_x_m, view_y_m, aspect);
    case ViewMode::kOrbit: return orbit_camera(view_x_m, view_y_m, frame.sim_time_s);
    case ViewMode::kChase: break;
  }
  if (options.pedestrian_id >= 0) {
    follow_pedestrian(frame, options.pedestrian_id, chase);
    return chase_camera(chase.position_m, chase.yaw_rad);
  }
  for (const Robot& robot : frame.robots) {
    if (robot.id != options.robot_id || !robot.has_body) continue;
    chase.yaw_rad = chase.started ? approach_angle(chase.yaw_rad, robot.body.yaw_rad, 0.2f)
                                  : robot.body.yaw_rad;
    chase.started = true;
    chase.position_m = robot.body.center_m;
  }
  return chase_camera(chase.position_m, chase.yaw_rad);
}

}  // namespace

int run_render(const RenderOptions& options, std::ostream& out, std::ostream& err) {
  const std::string& path = options.log_path;
  try {
    // Pass 1: sim times, robots, paths.
    std::vector<double> sim_times_s;
    std::set<int> robot_ids;
    PathRecorder paths;
    const WorldPass first = for_each_world_frame(path, [&](int64_t, const Frame& frame) {
      sim_times_s.push_back(frame.sim_time_s);
      for (const Robot& robot : frame.robots) robot_ids.insert(robot.id);
      paths.add(frame);
    });
    if (first.report.events_read == 0) {
      err << "fleet-render: log '" << path << "' "
          << (first.report.problem.empty() ? "is empty" : "has no readable events: " +
                                                               first.report.problem)
          << "\n";
      return 1;
    }
    if (sim_times_s.empty()) {
      err << "fleet-render: log '" << path << "' has no " << kWorldChannel << " frames ("
          << first.report.events_read << " events read, " << first.world_messages
          << " on " << kWorldChannel << ", " << first.undecodable << " undecodable)\n";
      return 1;
    }
    if (options.view == ViewMode::kChase && options.pedestrian_id < 0 && robot_ids.count(options.robot_id) == 0) {
      err << "fleet-render: --robot " << options.robot_id << " is not in log '" << path
          << "' (robots: " << robot_list(robot_ids) << ")\n";
      return 1;
    }

    // --diff: the other run's robot bodies by tick, drawn as ghosts.
    std::map<int64_t, std::vector<Body>> ghosts;
    if (!options.diff_path.empty()) {
      const WorldPass other = for_each_world_frame(options.diff_path, [&](int64_t, const Frame& frame) {
        std::vector<Body>& bodies = ghosts[frame.tick];
        for (const Robot& robot : frame.robots) {
          if (robot.has_body) bodies.push_back(robot.body);
        }
      });
      if (ghosts.empty()) {
        err << "fleet-render: --diff log '" << options.diff_path << "' has no " << kWorldChannel << " frames ("
            << other.report.events_read << " events read)\n";
        return 1;
      }
    }

    if (!options.paths_path.empty()) {
      write_png(options.paths_path, draw_paths(paths.scene(), options.width, options.height));
      out << "wrote " << options.paths_path << " (" << paths.scene().robots.size()
          << " robot paths)\n";
    }

    const bool video = !options.out_path.empty();
    const bool frames = !options.frames_dir.empty();
    if (video || frames || options.null_output) {
      const std::vector<int64_t> chosen = select_frames(sim_times_s, options.fps, options.speed);
      if (frames) std::filesystem::create_directories(options.frames_dir);
      SceneRenderer renderer(options.width, options.height);
      std::unique_ptr<VideoEncoder> encoder;
      if (video) {
        check_writable(options.out_path, "video");
        encoder = std::make_unique<VideoEncoder>(options.out_path, options.width, options.height,
                                                 options.fps);
      }
      const bool show_progress = options.progress || ::isatty(STDERR_FILENO) == 1;
      Progress progress(err, show_progress, static_cast<int64_t>(chosen.size()));
      TrailSet trails;
      const float aspect = static_cast<float>(options.width) / static_cast<float>(options.height);
      const std::string view_label = to_string(options.view);
      ChaseState chase;
      size_t next = 0;
      char name[64];
      for_each_world_frame(path, [&](int64_t index, const Frame& frame) {
        for (const Robot& robot : frame.robots) {
          if (robot.has_body) {
            trails.push(robot.id, robot.body.center_m.x(), robot.body.center_m.y(),
                        frame.sim_time_s);
          }
        }
        if (next >= chosen.size() || chosen[next] != index) return;
        const Camera camera = camera_for(options, frame, aspect, chase);
        const Frame* drawn = &frame;
        Frame with_ghosts;
        if (!ghosts.empty()) {
          with_ghosts = frame;
          const auto other = ghosts.find(frame.tick);
          if (other != ghosts.end()) with_ghosts.ghosts = other->second;
          drawn = &with_ghosts;
        }
        Image& image = renderer.render(*drawn, camera, trails);
        if (options.view == ViewMode::kChase && options.pedestrian_id >= 0) {
          char label[96];
          std::snprintf(label, sizeof label, "%s  P%d %.2f M/S", view_label.c_str(), options.pedestrian_id,
                        chase.speed_mps);
          draw_overlay(image, frame, label);
        } else {
          draw_overlay(image, frame, view_label);
        }
        // A world frame shown by several video frames (slow world, fast video) is drawn once.
        for (; next < chosen.size() && chosen[next] == index; ++next) {
          if (encoder) encoder->write(image);
          if (frames) {
            std::snprintf(name, sizeof name, "/frame_%06zu.png", next);
            write_png(options.frames_dir + name, image, 1);
          }
          progress.update(static_cast<int64_t>(next + 1));
        }
      });
      progress.end();
      if (encoder) {
        encoder->finish();
        char took[32];
        std::snprintf(took, sizeof took, "%.1f", progress.elapsed_s());
        out << "wrote " << options.out_path << " (" << chosen.size() << " frames, "
            << options.width << "x" << options.height << ", " << options.fps << " fps, view "
            << view_label << ", rendered in " << took << " s)\n";
      }
      if (frames) out << "wrote " << chosen.size() << " frames to " << options.frames_dir << "\n";
      if (options.null_output) {
        char took[32];
        std::snprintf(took, sizeof took, "%.2f", progress.elapsed_s());
        out << "rendered " << chosen.size() << " frames in " << took << " s, wrote none (--null)\n";
      }
    }

    const std::string note = skipped_note(path, first);
    if (!note.empty()) {
      err << "fleet-render: rendered what could be read; " << note << " (" << sim_times_s.size()
          << " frames used)\n";
    }
    return 0;
  } catch (const std::exception& error) {
    err << "fleet-render: " << error.what() << "\n";
    return 1;
  }
}

}  // namespace fleet::render
