// Planar footprints for placement checks: what a box or robot covers on the
// floor (an oriented rectangle) plus the height band it occupies, and a grid
// index so checks over 100000 boxes stay fast.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "sim/geometry/planar_geometry.h"
#include "sim/scenario/scenario.h"

namespace fleet::sim {

// The rectangle on the floor (sim/geometry) plus the height band it occupies.
struct Footprint : OrientedRect {
  double z_min_m{0.0};  // height band, so a buried or floating box is not in a robot's way
  double z_max_m{0.0};
};

struct Aabb2 {
  Eigen::Vector2d min_m{Eigen::Vector2d::Zero()};
  Eigen::Vector2d max_m{Eigen::Vector2d::Zero()};
};

Footprint box_footprint(const BoxSpec& box);
// A robot of body `body` at `center_m`, `yaw_rad`; it stands on the floor.
Footprint robot_footprint(const RobotBodySpec& body, const Eigen::Vector2d& center_m,
                          double yaw_rad);
// A moving obstacle at its start (axis-aligned, on the floor).
Footprint moving_footprint(const MovingObstacleSpec& moving, const Eigen::Vector2d& center_m);

Aabb2 bounds(const Footprint& footprint);
// True when the two height bands share more than a touching plane.
bool heights_overlap(const Footprint& a, const Footprint& b);
// Separating-axis test of the two rectangles; touching (within 1e-9 m) is not overlap.
bool rectangles_overlap(const Footprint& a, const Footprint& b);
// Floor distance from `point_m` to the rectangle: negative inside (minus the depth).
double signed_distance(const Footprint& footprint, const Eigen::Vector2d& point_m);

// Uniform grid of AABBs, ids are insertion order. query() returns the ids whose
// cells meet `box` (candidates: the caller runs the exact test), each once.
class FootprintGrid {
 public:
  explicit FootprintGrid(double cell_m);
  int insert(const Aabb2& box);
  std::vector<int> query(const Aabb2& box) const;
  int size() const { return static_cast<int>(boxes_.size()); }

 private:
  int64_t key(int64_t cx, int64_t cy) const;
  bool cell_range(const Aabb2& box, int64_t* x0, int64_t* y0, int64_t* x1, int64_t* y1) const;

  double cell_m_;
  std::vector<Aabb2> boxes_;
  std::unordered_map<int64_t, std::vector<int>> cells_;
  std::vector<int> oversized_;  // too many cells to bucket: always a candidate
  mutable std::vector<uint32_t> stamp_;
  mutable uint32_t query_count_{0};
};

}  // namespace fleet::sim
