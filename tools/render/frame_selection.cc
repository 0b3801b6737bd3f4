#include "tools/render/frame_selection.h"

#include <cmath>
#include <stdexcept>

namespace fleet::render {

std::vector<int64_t> select_frames(const std::vector<double>& sim_times_s, double fps,
                                   double speed) {
  if (!(fps > 0.0) || !std::isfinite(fps)) throw std::invalid_argument("fps must be > 0");
  if (!(speed > 0.0) || !std::isfinite(speed)) throw std::invalid_argument("speed must be > 0");
  std::vector<int64_t> chosen;
  if (sim_times_s.empty()) return chosen;

  // Sim times are float sums of dt: a little slack keeps 1/60 s steps on a 1/30 s grid.
  constexpr double kSlack_s = 1e-6;
  const double step_s = speed / fps;
  const double start_s = sim_times_s.front();
  double latest_s = start_s;
  int64_t latest = 0;
  int64_t k = 0;
  for (size_t i = 1; i <= sim_times_s.size(); ++i) {
    const bool at_end = i == sim_times_s.size();
    const double time_s = at_end ? latest_s : sim_times_s[i];
    // Emit every video frame whose time falls before the next usable world frame.
    while (true) {
      const double target_s = start_s + static_cast<double>(k) * step_s;
      if (!at_end && target_s + kSlack_s >= time_s) break;
      if (at_end && target_s > latest_s + kSlack_s) break;
      chosen.push_back(latest);
      ++k;
    }
    if (at_end) break;
    if (time_s >= latest_s) {
      latest_s = time_s;
      latest = static_cast<int64_t>(i);
    }
  }
  return chosen;
}

}  // namespace fleet::render
