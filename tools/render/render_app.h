// fleet-render's pipeline, called by main after flag parsing:
//
//   log file -> LogReader -> world_state_t -> Frame -+-> PathRecorder -> draw_paths -> PNG
//                                                    +-> frame selection -> SceneRenderer
//                                                          + overlay -> VideoEncoder (ffmpeg) / PNGs
//
// Pass 1 reads the log for sim times, robots and paths; pass 2 (only for video
// or frames) reads it again and renders the chosen frames.
#pragma once

#include <ostream>

#include "tools/render/options.h"

namespace fleet::render {

// Exit status: 0 rendered (maybe with a one-line note about skipped data on
// `err`), 1 nothing renderable or an output failed (one line on `err`).
int run_render(const RenderOptions& options, std::ostream& out, std::ostream& err);

}  // namespace fleet::render
