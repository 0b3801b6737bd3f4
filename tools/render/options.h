// fleet-render's command line as a value, parsed without side effects.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "tools/render/camera.h"

namespace fleet::render {

struct RenderOptions {
  std::string log_path;
  std::string out_path;     // MP4; defaults to LOG with .mp4 when no output is named
  std::string paths_path;   // top-view path PNG
  std::string frames_dir;   // PNG frame sequence instead of (or with) a video
  double fps{30.0};
  int width{1280};
  int height{720};
  double speed{1.0};        // video time = sim time / speed
  ViewMode view{ViewMode::kTop};
  int robot_id{0};          // followed by the chase view
  std::string diff_path;    // another run's log: its robots drawn as ghosts in the same video
  int pedestrian_id{-1};    // >= 0: the chase view follows this pedestrian instead, its speed in the overlay
  bool progress{false};     // force the progress bar even when stderr is not a tty
  bool null_output{false};  // render every frame, write none (measures rendering alone)
  bool help{false};
};

// A bad command line; what() is the one-line message (exit 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `args` excludes the program name. Throws UsageError.
RenderOptions parse_options(const std::vector<std::string>& args);

// The --help text.
std::string usage();

}  // namespace fleet::render
