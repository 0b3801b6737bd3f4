// A uniform grid over the floor for min_clearance_m: the exact distance from a
// robot's hull to the nearest other body without testing every body. Static
// footprints are filed once, moving ones every tick; a query widens ring by
// ring and stops once no unvisited body can be closer than the best so far.
#pragma once

#include <vector>

#include "sim/world/planar_geometry.h"

namespace fleet::sim {

class ClearanceIndex {
 public:
  // The grid covers [-half_x, half_x] x [-half_y, half_y]; bodies outside are filed in the border cells.
  ClearanceIndex(double half_x_m, double half_y_m, double cell_m);

  void set_static(const std::vector<OrientedRect>& rects);
  // Moving bodies of this tick; `owner[i]` identifies rect i (a query skips its own).
  void set_dynamic(const std::vector<OrientedRect>& rects, const std::vector<int>& owner);

  // Distance from `hull` to the nearest static or dynamic rect other than the
  // dynamic one owned by `self`; infinity when there is none.
  double clearance_m(const OrientedRect& hull, int self) const;

 private:
  struct Cell {
    std::vector<int> statics;
    std::vector<int> dynamics;
  };
  int cell_x(double x_m) const;
  int cell_y(double y_m) const;
  template <class Visit>
  void for_cells_of(const OrientedRect& rect, Visit visit);

  double half_x_m_;
  double half_y_m_;
  double cell_m_;
  int nx_;
  int ny_;
  std::vector<Cell> cells_;
  std::vector<OrientedRect> statics_;
  std::vector<OrientedRect> dynamics_;
  std::vector<int> owners_;
  mutable std::vector<int> seen_static_;   // query stamps: no clearing between queries
  mutable std::vector<int> seen_dynamic_;
  mutable int stamp_{0};
};

}  // namespace fleet::sim
