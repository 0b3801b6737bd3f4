#include "tools/logcheck/tick_continuity.h"

#include <algorithm>
#include <sstream>

namespace fleet::logcheck {

void TickContinuity::on_world_frame(const std::string& run_id, int64_t tick) {
  if (report_.world_frames == 0 && report_.foreign_frames == 0) report_.run_id = run_id;
  if (run_id != report_.run_id) {
    ++report_.foreign_frames;
    return;
  }
  ++report_.world_frames;
  if (tick < 0) return;
  if (static_cast<size_t>(tick) >= seen_.size()) seen_.resize(static_cast<size_t>(tick) + 1, false);
  if (seen_[static_cast<size_t>(tick)]) {
    ++report_.repeated_ticks;
    return;
  }
  seen_[static_cast<size_t>(tick)] = true;
  if (report_.first_tick < 0 || tick < report_.first_tick) report_.first_tick = tick;
  if (tick > report_.last_tick) report_.last_tick = tick;
}

ContinuityReport TickContinuity::report() const {
  ContinuityReport r = report_;
  for (int64_t t = std::max<int64_t>(r.first_tick, 0); t <= r.last_tick; ++t) {
    if (seen_[static_cast<size_t>(t)]) continue;
    ++r.missing_ticks;
    if (r.first_gaps.size() < 10) r.first_gaps.push_back(t);
  }
  return r;
}

void TickContinuity::on_run_end(const std::string& run_id) {
  if (report_.run_id.empty() || run_id == report_.run_id) report_.run_end_seen = true;
}

std::string describe(const ContinuityReport& r) {
  std::ostringstream out;
  if (r.world_frames == 0) return "no FLEET_WORLD frames";
  out << r.world_frames << " FLEET_WORLD frames, ticks " << r.first_tick << ".." << r.last_tick;
  if (r.continuous()) {
    out << ", continuous";
  } else {
    if (r.first_tick > 0) out << ", ticks before " << r.first_tick << " missing";
    if (r.missing_ticks > 0) {
      out << ", " << r.missing_ticks << " missing (first:";
      for (int64_t t : r.first_gaps) out << " " << t;
      out << ")";
    }
    if (r.repeated_ticks > 0) out << ", " << r.repeated_ticks << " repeated";
  }
  if (!r.run_end_seen) out << ", no run end";
  return out.str();
}

}  // namespace fleet::logcheck
