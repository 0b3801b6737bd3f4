#include "sim/world/body_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fleet::sim {
namespace {

// The floor-plane box around a rect.
void rect_bounds(const OrientedRect& rect, Eigen::Vector2d* min_m, Eigen::Vector2d* max_m) {
  *min_m = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  *max_m = -*min_m;
  for (const Eigen::Vector2d& c : rect.corners()) {
    *min_m = min_m->cwiseMin(c);
    *max_m = max_m->cwiseMax(c);
  }
}

}  // namespace

void BodyGrid::CellBox::add(const CellBox& other) {
  if (other.empty()) return;
  if (empty()) {
    *this = other;
    return;
  }
  x0 = std::min(x0, other.x0);
  y0 = std::min(y0, other.y0);
  x1 = std::max(x1, other.x1);
  y1 = std::max(y1, other.y1);
}

BodyGrid::CellBox BodyGrid::CellBox::clipped(const CellBox& other) const {
  return {std::max(x0, other.x0), std::max(y0, other.y0), std::min(x1, other.x1), std::min(y1, other.y1)};
}

BodyGrid::BodyGrid(const Eigen::Vector2d& origin_m, double cell_m)
    : origin_m_(origin_m), cell_m_(cell_m), per_cell_(1.0 / cell_m) {}

BodyGrid::CellBox BodyGrid::cells_of(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m) const {
  return {cell_of(min_m.x(), origin_m_.x()), cell_of(min_m.y(), origin_m_.y()), cell_of(max_m.x(), origin_m_.x()),
          cell_of(max_m.y(), origin_m_.y())};
}

void BodyGrid::Layer::file(const std::vector<OrientedRect>& new_rects, const BodyGrid& grid) {
  rects = new_rects;
  cells.clear();
  oversized.clear();
  oversized_min_m.clear();
  oversized_max_m.clear();
  bounds = {};
  for (size_t i = 0; i < rects.size(); ++i) {
    Eigen::Vector2d lo;
    Eigen::Vector2d hi;
    rect_bounds(rects[i], &lo, &hi);
    const CellBox box = grid.cells_of(lo, hi);
    if (box.count() > kMaxCellsPerBody) {
      oversized.push_back(static_cast<int>(i));
      oversized_min_m.push_back(lo);
      oversized_max_m.push_back(hi);
      continue;
    }
    bounds.add(box);
    for (int32_t y = box.y0; y <= box.y1; ++y) {
      for (int32_t x = box.x0; x <= box.x1; ++x) {
        const int before = cells.size();
        const size_t slot = static_cast<size_t>(cells.insert(x, y));
        if (cells.size() != before) {  // a new cell: its list is reused from an earlier filing
          if (slot == lists.size()) lists.emplace_back();
          lists[slot].clear();
        }
        lists[slot].push_back(static_cast<int>(i));
      }
    }
  }
}

void BodyGrid::set_static(const std::vector<OrientedRect>& rects) { statics_.file(rects, *this); }

void BodyGrid::set_dynamic(const std::vector<OrientedRect>& rects, const std::vector<int>& owner) {
  dynamics_.file(rects, *this);
  owners_ = owner;
}

void BodyGrid::begin_query(Scratch& scratch) const {
  if (scratch.seen_static.size() < statics_.rects.size()) scratch.seen_static.resize(statics_.rects.size(), 0);
  if (scratch.seen_dynamic.size() < dynamics_.rects.size()) scratch.seen_dynamic.resize(dynamics_.rects.size(), 0);
  if (++scratch.stamp == 0) {
    std::fill(scratch.seen_static.begin(), scratch.seen_static.end(), 0);
    std::fill(scratch.seen_dynamic.begin(), scratch.seen_dynamic.end(), 0);
    scratch.stamp = 1;
  }
}

double BodyGrid::clearance_m(const OrientedRect& hull, int self, Scratch& scratch) const {
  begin_query(scratch);
  const uint32_t stamp = scratch.stamp;
  double best = std::numeric_limits<double>::infinity();
  const double hull_radius = hull.bounding_radius_m();
  const auto consider = [&](const OrientedRect& other) {
    // Bounding circles first: the exact test only where it could beat the best.
    const double lower_bound = (other.center_m - hull.center_m).norm() - other.bounding_radius_m() - hull_radius;
    if (lower_bound < best) best = std::min(best, rect_distance_m(hull, other));
  };
  const auto consider_static = [&](int i) {
    uint32_t& seen = scratch.seen_static[static_cast<size_t>(i)];
    if (seen == stamp) return;
    seen = stamp;
    consider(statics_.rects[static_cast<size_t>(i)]);
  };
  const auto consider_dynamic = [&](int i) {
    uint32_t& seen = scratch.seen_dynamic[static_cast<size_t>(i)];
    if (seen == stamp || owners_[static_cast<size_t>(i)] == self) return;
    seen = stamp;
    consider(dynamics_.rects[static_cast<size_t>(i)]);
  };
  const auto visit = [&](int64_t x, int64_t y) {
    const int s = statics_.cells.find(static_cast<int32_t>(x), static_cast<int32_t>(y));
    if (s >= 0) {
      for (int i : statics_.lists[static_cast<size_t>(s)]) consider_static(i);
    }
    const int d = dynamics_.cells.find(static_cast<int32_t>(x), static_cast<int32_t>(y));
    if (d >= 0) {
      for (int i : dynamics_.lists[static_cast<size_t>(d)]) consider_dynamic(i);
    }
  };
  CellBox occupied = statics_.bounds;
  occupied.add(dynamics_.bounds);
  const int64_t cx = cell_of(hull.center_m.x(), origin_m_.x());
  const int64_t cy = cell_of(hull.center_m.y(), origin_m_.y());
  // Beyond this ring no cell holds a body.
  const int64_t max_ring = occupied.empty() ? -1
                                            : std::max({cx - occupied.x0, occupied.x1 - cx, cy - occupied.y0,
                                                        occupied.y1 - cy});
  const int64_t budget = visit_budget();
  int64_t visited = 0;
  for (int64_t ring = 0; ring <= max_ring; ++ring) {
    // Everything not yet visited lies outside the block of rings < ring.
    if (best <= static_cast<double>(ring) * cell_m_ - cell_m_ - hull_radius) break;
    if (visited > budget) {
      // Far from everything: the rings would visit mostly empty cells.
      for (size_t i = 0; i < statics_.rects.size(); ++i) consider_static(static_cast<int>(i));
      for (size_t i = 0; i < dynamics_.rects.size(); ++i) consider_dynamic(static_cast<int>(i));
      break;
    }
    const int64_t y_first = std::max<int64_t>(cy - ring, occupied.y0);
    const int64_t y_last = std::min<int64_t>(cy + ring, occupied.y1);
    for (int64_t y = y_first; y <= y_last; ++y) {
      if (y == cy - ring || y == cy + ring) {
        const int64_t x_first = std::max<int64_t>(cx - ring, occupied.x0);
        const int64_t x_last = std::min<int64_t>(cx + ring, occupied.x1);
        for (int64_t x = x_first; x <= x_last; ++x) visit(x, y);
        visited += std::max<int64_t>(0, x_last - x_first + 1);
      } else {
        if (cx - ring >= occupied.x0) visit(cx - ring, y);
        if (cx + ring <= occupied.x1) visit(cx + ring, y);
        visited += 2;
      }
    }
  }
  // The oversized bodies last, each skipped when its box is farther than the best.
  Eigen::Vector2d hull_min;
  Eigen::Vector2d hull_max;
  rect_bounds(hull, &hull_min, &hull_max);
  const auto gap_m = [&](const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
    return (lo - hull_max).cwiseMax(hull_min - hi).cwiseMax(0.0).norm();
  };
  for (size_t k = 0; k < statics_.oversized.size(); ++k) {
    if (gap_m(statics_.oversized_min_m[k], statics_.oversized_max_m[k]) < best) consider_static(statics_.oversized[k]);
  }
  for (size_t k = 0; k < dynamics_.oversized.size(); ++k) {
    if (gap_m(dynamics_.oversized_min_m[k], dynamics_.oversized_max_m[k]) < best) {
      consider_dynamic(dynamics_.oversized[k]);
    }
  }
  return best;
}

void BodyGrid::candidates(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m, std::vector<int>& statics,
                          std::vector<int>& dynamics, Scratch& scratch) const {
  begin_query(scratch);
  const uint32_t stamp = scratch.stamp;
  statics.clear();
  dynamics.clear();
  CellBox occupied = statics_.bounds;
  occupied.add(dynamics_.bounds);
  const CellBox box = cells_of(min_m, max_m).clipped(occupied);
  if (box.count() > visit_budget()) {
    // A box wider than the grid holds: every body is a candidate, in index order.
    for (size_t i = 0; i < statics_.rects.size(); ++i) statics.push_back(static_cast<int>(i));
    for (size_t i = 0; i < dynamics_.rects.size(); ++i) dynamics.push_back(static_cast<int>(i));
    return;
  }
  for (int32_t y = box.y0; y <= box.y1; ++y) {
    for (int32_t x = box.x0; x <= box.x1; ++x) {
      const int s = statics_.cells.find(x, y);
      if (s >= 0) {
        for (int i : statics_.lists[static_cast<size_t>(s)]) {
          uint32_t& seen = scratch.seen_static[static_cast<size_t>(i)];
          if (seen == stamp) continue;
          seen = stamp;
          statics.push_back(i);
        }
      }
      const int d = dynamics_.cells.find(x, y);
      if (d >= 0) {
        for (int i : dynamics_.lists[static_cast<size_t>(d)]) {
          uint32_t& seen = scratch.seen_dynamic[static_cast<size_t>(i)];
          if (seen == stamp) continue;
          seen = stamp;
          dynamics.push_back(i);
        }
      }
    }
  }
  // The oversized bodies whose box meets the query's.
  const auto meets = [&](const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
    return (lo.array() <= max_m.array()).all() && (min_m.array() <= hi.array()).all();
  };
  for (size_t k = 0; k < statics_.oversized.size(); ++k) {
    if (meets(statics_.oversized_min_m[k], statics_.oversized_max_m[k])) statics.push_back(statics_.oversized[k]);
  }
  for (size_t k = 0; k < dynamics_.oversized.size(); ++k) {
    if (meets(dynamics_.oversized_min_m[k], dynamics_.oversized_max_m[k])) dynamics.push_back(dynamics_.oversized[k]);
  }
}

}  // namespace fleet::sim
