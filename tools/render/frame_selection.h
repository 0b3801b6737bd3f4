// Which world frames become video frames: video frame k shows sim time
// t0 + k * speed / fps, i.e. the video plays `speed` times real (sim) time.
#pragma once

#include <cstdint>
#include <vector>

namespace fleet::render {

// For each video frame, the index into `sim_times_s` of the latest world frame
// at or before its sim time. A world frame that steps back in time (a log of
// two runs, a stale message) is never chosen. Empty input gives no frames.
// Throws std::invalid_argument when fps or speed is not positive and finite.
std::vector<int64_t> select_frames(const std::vector<double>& sim_times_s, double fps,
                                   double speed);

}  // namespace fleet::render
