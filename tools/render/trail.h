// Fading trails of the robots' paths: a fixed-capacity ring of recent points
// per robot, allocated once. Points closer than `min_spacing_m` to the last one
// are dropped, so a robot standing still does not flush its history.
#pragma once

#include <cstddef>
#include <map>
#include <vector>

namespace fleet::render {

struct TrailPoint {
  float x_m{};
  float y_m{};
  double time_s{};
};

class Trail {
 public:
  explicit Trail(size_t capacity = 600, float min_spacing_m = 0.05f);

  void push(float x_m, float y_m, double time_s);
  void clear() { size_ = 0; }
  size_t size() const { return size_; }
  // i = 0 is the oldest point kept.
  const TrailPoint& at(size_t i) const;

 private:
  std::vector<TrailPoint> points_;
  size_t head_{};  // where the next point goes
  size_t size_{};
  float min_spacing_m_{};
};

// How opaque a point of age `age_s` is in a trail that fades out over `fade_s`: 1 new, 0 gone.
float trail_alpha(double age_s, double fade_s);

// A trail per robot id.
class TrailSet {
 public:
  explicit TrailSet(size_t capacity = 600, float min_spacing_m = 0.05f)
      : capacity_(capacity), min_spacing_m_(min_spacing_m) {}
  void push(int robot_id, float x_m, float y_m, double time_s);
  const std::map<int, Trail>& trails() const { return trails_; }

 private:
  size_t capacity_;
  float min_spacing_m_;
  std::map<int, Trail> trails_;
};

}  // namespace fleet::render
