#include "sim/world/contact_tracker.h"

#include <algorithm>

namespace fleet::sim {

void ContactTracker::begin_tick() {
  ++tick_;
  touched_.clear();
}

void ContactTracker::touch(int robot_id, const BodyTag& other) {
  touched_.emplace_back(robot_id, static_cast<int>(other.kind), other.id);
}

std::vector<Collision> ContactTracker::end_tick() {
  std::sort(touched_.begin(), touched_.end());
  touched_.erase(std::unique(touched_.begin(), touched_.end()), touched_.end());
  std::vector<Collision> began;
  for (const Key& key : touched_) {
    auto [it, first] = last_touch_tick_.try_emplace(key, tick_);
    if (first || tick_ - it->second > gap_ticks_) {
      began.push_back({std::get<0>(key), {static_cast<BodyKind>(std::get<1>(key)), std::get<2>(key)}});
    }
    it->second = tick_;
  }
  return began;
}

}  // namespace fleet::sim
