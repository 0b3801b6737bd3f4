// The progress line of a long render: bar, frames done/total, rate, time left.
#pragma once

#include <cstdint>
#include <string>

namespace fleet::render {

// E.g. "[##########----------]  120/240 frames  58.3 fps  ETA 0:02". `elapsed_s`
// is the wall time since the first frame; rate and ETA show "--" until known.
std::string progress_line(int64_t done, int64_t total, double elapsed_s, int bar_width = 30);

}  // namespace fleet::render
