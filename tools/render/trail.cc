#include "tools/render/trail.h"

#include <algorithm>
#include <stdexcept>

namespace fleet::render {

Trail::Trail(size_t capacity, float min_spacing_m)
    : points_(std::max<size_t>(capacity, 2)), min_spacing_m_(min_spacing_m) {}

void Trail::push(float x_m, float y_m, double time_s) {
  if (size_ > 0) {
    const TrailPoint& last = at(size_ - 1);
    const float dx = x_m - last.x_m;
    const float dy = y_m - last.y_m;
    if (dx * dx + dy * dy < min_spacing_m_ * min_spacing_m_) return;
  }
  points_[head_] = TrailPoint{x_m, y_m, time_s};
  head_ = (head_ + 1) % points_.size();
  size_ = std::min(size_ + 1, points_.size());
}

const TrailPoint& Trail::at(size_t i) const {
  if (i >= size_) throw std::out_of_range("trail point out of range");
  const size_t oldest = (head_ + points_.size() - size_) % points_.size();
  return points_[(oldest + i) % points_.size()];
}

float trail_alpha(double age_s, double fade_s) {
  if (fade_s <= 0.0) return 1.0f;
  return static_cast<float>(std::clamp(1.0 - age_s / fade_s, 0.0, 1.0));
}

void TrailSet::push(int robot_id, float x_m, float y_m, double time_s) {
  auto it = trails_.find(robot_id);
  if (it == trails_.end()) it = trails_.emplace(robot_id, Trail(capacity_, min_spacing_m_)).first;
  it->second.push(x_m, y_m, time_s);
}

}  // namespace fleet::render
