// A sparse grid of square cells over the floor holding every body's
// footprint: static ones filed once, moving ones every step. It answers the
// world's two spatial questions without testing every body: which bodies may
// a ray or a robot touch (candidates), and how far is the nearest other body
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

#include <cstdint>
#include <vector>

#include "sim/geometry/planar_geometry.h"
#include "sim/world/cell_table.h"

namespace fleet::sim {

class BodyGrid {
 public:
  static constexpr int64_t kMaxCellsPerBody = 4096;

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

  int32_t cell_of(double v_m, double origin_m) const;
  CellBox cells_of(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m) const;
  void begin_query(Scratch& scratch) const;
  // Most cells a query visits before it tests every body instead.
  int64_t visit_budget() const { return 4 * filed_cells() + 64; }

  Eigen::Vector2d origin_m_;
  double cell_m_;
  Layer statics_;
  Layer dynamics_;
  std::vector<int> owners_;
  mutable Scratch scratch_;
};

}  // namespace fleet::sim
