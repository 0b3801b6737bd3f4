#include "tools/render/options.h"

#include <cstdlib>

#include "common/cli.h"

namespace fleet::render {
namespace {

constexpr const char* kDescription =
    "fleet-render: replay a Fleet LCM log (lcm-logger) offscreen to an MP4 video and/or a path picture.";

// An integer of [lo, hi] for a part of a flag's value (--size width).
int parse_int(const std::string& flag, const std::string& text, long lo, long hi) {
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || value < lo || value > hi) {
    throw UsageError(flag + " wants an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got '" + text + "'");
  }
  return static_cast<int>(value);
}

void parse_size(const std::string& text, RenderOptions& options) {
  const size_t x = text.find('x');
  if (x == std::string::npos) throw UsageError("--size wants WxH (e.g. 1280x720), got '" + text + "'");
  options.width = parse_int("--size width", text.substr(0, x), 16, 8192);
  options.height = parse_int("--size height", text.substr(x + 1), 16, 8192);
}

std::string with_mp4_extension(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
  return (has_ext ? path.substr(0, dot) : path) + ".mp4";
}

}  // namespace

// Every flag, declared once; `size` and `view` are read as text and checked
// after parsing (WxH, a view name).
void declare(CLI::App& app, RenderOptions& o, std::string& log, std::string& size, std::string& view) {
  common::use_fleet_conventions(app);
  app.footer(R"(exit status: 0 rendered (a cut or partly corrupt log renders what it can and says what it
skipped on stderr), 1 the log cannot be rendered (missing, empty, no FLEET_WORLD) or an output
fails, 2 bad command line.)");
  app.add_option("LOG", log, "an LCM event log with FLEET_WORLD messages (fleet::world_state_t)");
  app.add_option("--out", o.out_path,
                 "H.264 video (ffmpeg, libx264, yuv420p); the default output is LOG with .mp4 when none of "
                 "--out, --paths, --frames is given")
      ->type_name("FILE.mp4");
  app.add_option("--paths", o.paths_path, "top view of every robot's path over the scenario (start, goal, boxes)")
      ->type_name("FILE.png");
  app.add_option("--frames", o.frames_dir, "write the frames as DIR/frame_000000.png ... (with or instead of a video)")
      ->type_name("DIR");
  app.add_flag("--null", o.null_output, "render every frame and write none: the cost of rendering alone");
  app.add_option("--fps", o.fps, "video frame rate")->type_name("F")->check(common::within(1.0, 240.0));
  app.add_option("--size", size, "frame size in pixels, 16..8192 each, even for a video")->type_name("WxH");
  app.add_option("--speed", o.speed, "play X times real (sim) time: video frame k shows sim time t0 + k*X/F")
      ->type_name("X")->check(common::within(0.01, 1000.0));
  app.add_option("--view", view,
                 "top: orthographic over the whole arena; chase: behind and above robot --robot; orbit: circles "
                 "the arena centre")
      ->type_name("chase|top|orbit")
      ->check(CLI::Validator(
          [](std::string& name) {
            try {
              parse_view_mode(name);
            } catch (const std::invalid_argument& error) {
              return std::string(error.what());
            }
            return std::string();
          },
          "", "view"));
  app.add_option("--robot", o.robot_id, "the robot the chase view follows")->type_name("ID")
      ->check(common::at_least(0));
  app.add_option("--pedestrian", o.pedestrian_id,
                 "the chase view follows this pedestrian instead, its speed in the overlay")
      ->type_name("ID")->check(common::at_least(0));
  app.add_option("--diff", o.diff_path,
                 "another run's log (e.g. tools/fleet resim's): its robots drawn as ghosts, tick by tick")
      ->type_name("OTHER_LOG");
  app.add_flag("--progress", o.progress, "show the progress bar even when stderr is not a terminal");
}

RenderOptions parse_options(const std::vector<std::string>& args) {
  RenderOptions options;
  std::string log;
  std::string size = std::to_string(options.width) + "x" + std::to_string(options.height);
  std::string view = "top";
  CLI::App app(kDescription, "fleet-render");
  declare(app, options, log, size, view);
  try {
    app.parse(std::vector<std::string>(args.rbegin(), args.rend()));  // CLI11 takes them last first
  } catch (const CLI::CallForHelp&) {
    options.help = true;
    return options;
  } catch (const CLI::ParseError& error) {
    throw UsageError(common::flag_error_message(error));
  }
  if (log.empty()) throw UsageError("no log given (usage: fleet-render LOG [flags], see --help)");
  options.log_path = log;
  parse_size(size, options);
  options.view = parse_view_mode(view);
  if (options.out_path.empty() && options.paths_path.empty() && options.frames_dir.empty() &&
      !options.null_output) {
    options.out_path = with_mp4_extension(options.log_path);
  }
  if (!options.out_path.empty() && (options.width % 2 != 0 || options.height % 2 != 0)) {
    throw UsageError("--size must be even for an H.264 video, got " + std::to_string(options.width) +
                     "x" + std::to_string(options.height));
  }
  return options;
}

std::string usage() {
  RenderOptions options;
  std::string log;
  std::string size = std::to_string(options.width) + "x" + std::to_string(options.height);
  std::string view = "top";
  CLI::App app(kDescription, "fleet-render");
  declare(app, options, log, size, view);
  return app.help();
}

}  // namespace fleet::render
