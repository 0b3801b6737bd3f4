#include "sim/scenario/footprint.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fleet::sim {
namespace {

constexpr double kTouchTolerance_m = 1e-9;
// A box spanning more cells than this is kept on a short always-checked list.
constexpr int64_t kMaxCellsPerBox = 4096;

}  // namespace

Footprint box_footprint(const BoxSpec& box) {
  return {{box.center_m.head<2>(), box.half_extents_m.head<2>(), box.yaw_rad},
          box.center_m.z() - box.half_extents_m.z(),
          box.center_m.z() + box.half_extents_m.z()};
}

Footprint robot_footprint(const RobotBodySpec& body, const Eigen::Vector2d& center_m,
                          double yaw_rad) {
  return {{center_m, body.half_extents_m.head<2>(), yaw_rad}, 0.0, 2.0 * body.half_extents_m.z()};
}

Footprint moving_footprint(const MovingObstacleSpec& moving, const Eigen::Vector2d& center_m) {
  return {{center_m, moving.half_extents_m.head<2>(), 0.0}, 0.0, 2.0 * moving.half_extents_m.z()};
}

Aabb2 bounds(const Footprint& f) {
  const Eigen::Vector2d reach = aabb_half_extents_m(f);
  return {f.center_m - reach, f.center_m + reach};
}

bool heights_overlap(const Footprint& a, const Footprint& b) {
  return std::min(a.z_max_m, b.z_max_m) - std::max(a.z_min_m, b.z_min_m) > kTouchTolerance_m;
}

bool rectangles_overlap(const Footprint& a, const Footprint& b) {
  return rects_overlap(a, b, kTouchTolerance_m);
}

double signed_distance(const Footprint& f, const Eigen::Vector2d& point_m) {
  return signed_distance_m(f, point_m);
}

FootprintGrid::FootprintGrid(double cell_m) : cell_m_(cell_m) {
  if (!(cell_m > 0.0) || !std::isfinite(cell_m)) {
    throw std::invalid_argument("FootprintGrid: cell size must be positive and finite");
  }
}

int64_t FootprintGrid::key(int64_t cx, int64_t cy) const {
  return static_cast<int64_t>((static_cast<uint64_t>(cx) << 32) ^
                              (static_cast<uint64_t>(cy) & 0xffffffffULL));
}

bool FootprintGrid::cell_range(const Aabb2& box, int64_t* x0, int64_t* y0, int64_t* x1,
                               int64_t* y1) const {
  // Cells are clamped to +-2^30 so the key packing cannot overflow.
  constexpr double kLimit = 1073741824.0;
  auto cell = [&](double v) {
    return static_cast<int64_t>(std::clamp(std::floor(v / cell_m_), -kLimit, kLimit));
  };
  *x0 = cell(box.min_m.x());
  *y0 = cell(box.min_m.y());
  *x1 = cell(box.max_m.x());
  *y1 = cell(box.max_m.y());
  return (*x1 - *x0 + 1) * (*y1 - *y0 + 1) <= kMaxCellsPerBox;
}

int FootprintGrid::insert(const Aabb2& box) {
  const int id = static_cast<int>(boxes_.size());
  boxes_.push_back(box);
  stamp_.push_back(0);
  int64_t x0, y0, x1, y1;
  if (!cell_range(box, &x0, &y0, &x1, &y1)) {
    oversized_.push_back(id);
    return id;
  }
  for (int64_t cx = x0; cx <= x1; ++cx) {
    for (int64_t cy = y0; cy <= y1; ++cy) cells_[key(cx, cy)].push_back(id);
  }
  return id;
}

std::vector<int> FootprintGrid::query(const Aabb2& box) const {
  std::vector<int> ids(oversized_);
  int64_t x0, y0, x1, y1;
  if (!cell_range(box, &x0, &y0, &x1, &y1)) {
    // The query itself is huge: every box is a candidate.
    ids.resize(boxes_.size());
    for (size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
    return ids;
  }
  if (++query_count_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    query_count_ = 1;
  }
  for (int id : oversized_) stamp_[static_cast<size_t>(id)] = query_count_;
  for (int64_t cx = x0; cx <= x1; ++cx) {
    for (int64_t cy = y0; cy <= y1; ++cy) {
      const auto it = cells_.find(key(cx, cy));
      if (it == cells_.end()) continue;
      for (int id : it->second) {
        if (stamp_[static_cast<size_t>(id)] == query_count_) continue;
        stamp_[static_cast<size_t>(id)] = query_count_;
        ids.push_back(id);
      }
    }
  }
  return ids;
}

}  // namespace fleet::sim
