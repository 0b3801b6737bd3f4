// A uniform grid over the floor holding every body's footprint: static ones
// filed once, moving ones every tick. It answers the world's two spatial
// questions without testing every body: which bodies may a ray or a robot
// touch (candidates), and how far is the nearest other body from a robot's
// hull (min_clearance_m: the query widens ring by ring and stops once no
// unvisited body can be closer than the best so far).
#pragma once

#include <vector>

#include "sim/geometry/planar_geometry.h"

namespace fleet::sim {

class BodyGrid {
 public:
  // The grid covers [-half_x, half_x] x [-half_y, half_y]; bodies outside are filed in the border cells.
  BodyGrid(double half_x_m, double half_y_m, double cell_m);

  void set_static(const std::vector<OrientedRect>& rects);
  // Moving bodies of this tick; `owner[i]` identifies rect i (a query skips its own).
  void set_dynamic(const std::vector<OrientedRect>& rects, const std::vector<int>& owner);

  // Distance from `hull` to the nearest static or dynamic rect other than the
  // dynamic one owned by `self`; infinity when there is none.
  double clearance_m(const OrientedRect& hull, int self) const;

  // Indices of the static and dynamic rects filed in the cells that the box
  // [min, max] overlaps, each once; the vectors are cleared first.
  void candidates(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m, std::vector<int>& statics,
                  std::vector<int>& dynamics) const;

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
