// A sparse grid of square cells over the floor holding every body's
// footprint: static ones filed once, moving ones every step. It answers the
// world's spatial questions without testing every body: which bodies may a
// robot touch (candidates), which may a ray meet, nearest cells first
// (along_segment), and how far is the nearest other body
// from a robot's hull (min_clearance_m: the query widens ring by ring and
// stops once no unvisited body can be closer than the best so far).
//
// Sparse: only cells that hold a body exist (hashed, cell_table.h), so memory
// and the cost of refiling grow with the bodies, not with the arena's area; a
// body anywhere on the plane is filed exactly. A body spanning more than
// kMaxCellsPerBody cells (an arena wall kilometres long) is filed in no cell
// but kept in a short list that every query tests by its bounding box first. A query that would visit
// more cells than the grid holds tests every body instead (the same answer).
//
// Queries are const and thread-safe when each thread passes its own Scratch;
// the overloads without one share the grid's own (one thread only).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sim/geometry/planar_geometry.h"
#include "sim/world/cell_table.h"

namespace fleet::sim {

class BodyGrid {
 public:
  static constexpr int64_t kMaxCellsPerBody = 4096;
  // How far along_segment looks beside a segment [m]: far more than rounding moves anything.
  static constexpr double kSegmentSlack_m = 1e-6;
  static constexpr double kCellLimit = 1073741824.0;  // 2^30: cell numbers stay far from int32 overflow

  // Marks of one query thread: which bodies a query has already seen.
  struct Scratch {
    std::vector<uint32_t> seen_static;
    std::vector<uint32_t> seen_dynamic;
    uint32_t stamp{0};
  };

  // Cells are `cell_m` squares with a corner at `origin_m`.
  BodyGrid(const Eigen::Vector2d& origin_m, double cell_m);

  void set_static(const std::vector<OrientedRect>& rects);
  // Moving bodies of this step; `owner[i]` identifies rect i (a query skips its own).
  void set_dynamic(const std::vector<OrientedRect>& rects, const std::vector<int>& owner);

  // Distance from `hull` to the nearest static or dynamic rect other than the
  // dynamic one owned by `self`; infinity when there is none.
  double clearance_m(const OrientedRect& hull, int self, Scratch& scratch) const;
  double clearance_m(const OrientedRect& hull, int self) const { return clearance_m(hull, self, scratch_); }

  // Indices of the static and dynamic rects filed in the cells that the box
  // [min, max] overlaps (and of the oversized ones), each once; the vectors
  // are cleared first.
  void candidates(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m, std::vector<int>& statics,
                  std::vector<int>& dynamics, Scratch& scratch) const;
  void candidates(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m, std::vector<int>& statics,
                  std::vector<int>& dynamics) const {
    candidates(min_m, max_m, statics, dynamics, scratch_);
  }

  // The bodies a floor segment may meet: those filed in the cells it passes
  // through (widened by kSegmentSlack_m against rounding), each once, walked
  // a strip of cells at a time away from `from_m` (strips across the
  // segment's longer axis; the oversized bodies first). offer(is_static,
  // index) gets each; after each strip, stop(t_m) may end the walk: no body
  // filed only in the strips still ahead meets the segment closer than t_m
  // to `from_m`. A segment whose box spans more cells than the grid holds
  // offers every body instead. `direction` is a unit vector.
  template <class Offer, class Stop>
  void along_segment(const Eigen::Vector2d& from_m, const Eigen::Vector2d& direction, double length_m,
                     Scratch& scratch, Offer&& offer, Stop&& stop) const;

  // Cells that hold a body now (what memory grows with).
  int64_t filed_cells() const { return int64_t{statics_.cells.size()} + dynamics_.cells.size(); }

 private:
  // An inclusive range of cells; empty when x0 > x1.
  struct CellBox {
    int32_t x0{1};
    int32_t y0{1};
    int32_t x1{0};
    int32_t y1{0};
    bool empty() const { return x0 > x1 || y0 > y1; }
    int32_t first(int axis) const { return axis == 0 ? x0 : y0; }
    int32_t last(int axis) const { return axis == 0 ? x1 : y1; }
    int64_t count() const { return empty() ? 0 : (int64_t{x1} - x0 + 1) * (int64_t{y1} - y0 + 1); }
    void add(const CellBox& other);
    CellBox clipped(const CellBox& other) const;
  };
  struct Layer {  // the static or the dynamic bodies
    std::vector<OrientedRect> rects;
    CellTable cells;
    std::vector<std::vector<int>> lists;  // by cell slot; reused between steps
    std::vector<int> oversized;
    std::vector<Eigen::Vector2d> oversized_min_m;  // their floor-plane boxes
    std::vector<Eigen::Vector2d> oversized_max_m;
    CellBox bounds;
    void file(const std::vector<OrientedRect>& rects, const BodyGrid& grid);
  };

  int32_t cell_of(double v_m, double origin_m) const {
    const double c = std::floor((v_m - origin_m) / cell_m_);
    if (!(c == c)) return 0;  // NaN
    return static_cast<int32_t>(std::clamp(c, -kCellLimit, kCellLimit));
  }
  // cell_of by a product, not a quotient: it may differ by rounding where
  // v_m is a cell's edge, so only for bounds already widened by kSegmentSlack_m.
  int32_t widened_cell_of(double v_m, double origin_m) const {
    const double c = (v_m - origin_m) * per_cell_;
    if (!(c == c)) return 0;  // NaN
    const double clamped = std::clamp(c, -kCellLimit, kCellLimit);
    const auto truncated = static_cast<int32_t>(clamped);  // the floor, but for negatives with a fraction
    return truncated - (clamped < truncated ? 1 : 0);
  }
  CellBox cells_of(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m) const;
  void begin_query(Scratch& scratch) const;
  // Most cells a query visits before it tests every body instead.
  int64_t visit_budget() const { return 4 * filed_cells() + 64; }

  Eigen::Vector2d origin_m_;
  double cell_m_;
  double per_cell_;  // 1 / cell_m_
  Layer statics_;
  Layer dynamics_;
  std::vector<int> owners_;
  mutable Scratch scratch_;
};

template <class Offer, class Stop>
void BodyGrid::along_segment(const Eigen::Vector2d& from_m, const Eigen::Vector2d& direction, double length_m,
                             Scratch& scratch, Offer&& offer, Stop&& stop) const {
  begin_query(scratch);
  const uint32_t stamp = scratch.stamp;
  const auto offer_static = [&](int i) {
    uint32_t& seen = scratch.seen_static[static_cast<size_t>(i)];
    if (seen == stamp) return;
    seen = stamp;
    offer(true, i);
  };
  const auto offer_dynamic = [&](int i) {
    uint32_t& seen = scratch.seen_dynamic[static_cast<size_t>(i)];
    if (seen == stamp) return;
    seen = stamp;
    offer(false, i);
  };
  const Eigen::Vector2d slack = Eigen::Vector2d::Constant(kSegmentSlack_m);
  const Eigen::Vector2d to_m = from_m + length_m * direction;
  const Eigen::Vector2d lo = from_m.cwiseMin(to_m) - slack;
  const Eigen::Vector2d hi = from_m.cwiseMax(to_m) + slack;
  const auto meets = [&](const Eigen::Vector2d& box_lo, const Eigen::Vector2d& box_hi) {
    return (box_lo.array() <= hi.array()).all() && (lo.array() <= box_hi.array()).all();
  };
  for (size_t k = 0; k < statics_.oversized.size(); ++k) {
    if (meets(statics_.oversized_min_m[k], statics_.oversized_max_m[k])) offer_static(statics_.oversized[k]);
  }
  for (size_t k = 0; k < dynamics_.oversized.size(); ++k) {
    if (meets(dynamics_.oversized_min_m[k], dynamics_.oversized_max_m[k])) offer_dynamic(dynamics_.oversized[k]);
  }
  CellBox occupied = statics_.bounds;
  occupied.add(dynamics_.bounds);
  const CellBox box = CellBox{widened_cell_of(lo.x(), origin_m_.x()), widened_cell_of(lo.y(), origin_m_.y()),
                              widened_cell_of(hi.x(), origin_m_.x()), widened_cell_of(hi.y(), origin_m_.y())}
                          .clipped(occupied);
  if (box.empty()) return;
  if (box.count() > visit_budget()) {
    for (size_t i = 0; i < statics_.rects.size(); ++i) offer_static(static_cast<int>(i));
    for (size_t i = 0; i < dynamics_.rects.size(); ++i) offer_dynamic(static_cast<int>(i));
    return;
  }
  const auto visit = [&](int32_t x, int32_t y) {
    const int s = statics_.cells.find(x, y);
    if (s >= 0) {
      for (int i : statics_.lists[static_cast<size_t>(s)]) offer_static(i);
    }
    const int d = dynamics_.cells.find(x, y);
    if (d >= 0) {
      for (int i : dynamics_.lists[static_cast<size_t>(d)]) offer_dynamic(i);
    }
  };
  // Strips across axis a (the longer one of the direction), walked from from_m on.
  const int a = std::abs(direction.x()) >= std::abs(direction.y()) ? 0 : 1;
  const int b = 1 - a;
  const double da = direction[a];
  if (da == 0.0) {  // no direction: a point
    for (int32_t y = box.y0; y <= box.y1; ++y) {
      for (int32_t x = box.x0; x <= box.x1; ++x) visit(x, y);
    }
    return;
  }
  const bool forward = da > 0.0;
  const int32_t step = forward ? 1 : -1;
  const int32_t first = forward ? box.first(a) : box.last(a);
  const int32_t last = forward ? box.last(a) : box.first(a);
  const double per_m = 1.0 / da;  // distance along the segment per metre along a
  const double widen_m = forward ? kSegmentSlack_m : -kSegmentSlack_m;
  // Strip k's edge that the segment reaches first, and the one it leaves by.
  const auto near_edge_m = [&](int32_t k) { return origin_m_[a] + cell_m_ * (forward ? k : k + 1) - widen_m; };
  const auto far_edge_m = [&](int32_t k) { return origin_m_[a] + cell_m_ * (forward ? k + 1 : k) + widen_m; };
  for (int32_t k = first;; k += step) {
    // The part of the segment within the strip (widened), and the cells across it.
    const double t0 = std::max(0.0, (near_edge_m(k) - from_m[a]) * per_m);
    const double t1 = std::min(length_m, (far_edge_m(k) - from_m[a]) * per_m);
    if (t0 <= t1) {
      const double b0 = from_m[b] + t0 * direction[b];
      const double b1 = from_m[b] + t1 * direction[b];
      const int32_t c0 = std::max(box.first(b), widened_cell_of(std::min(b0, b1) - kSegmentSlack_m, origin_m_[b]));
      const int32_t c1 = std::min(box.last(b), widened_cell_of(std::max(b0, b1) + kSegmentSlack_m, origin_m_[b]));
      for (int32_t c = c0; c <= c1; ++c) {
        if (a == 0) {
          visit(k, c);
        } else {
          visit(c, k);
        }
      }
    }
    if (k == last) return;
    // A body filed only in the strips ahead lies beyond the next strip's near edge.
    if (stop((near_edge_m(k + step) - from_m[a]) * per_m)) return;
  }
}

}  // namespace fleet::sim
