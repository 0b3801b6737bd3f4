// Who is near each pedestrian this step, for the social force
// (sim/world/social_force.h): the other pedestrians, the other moving bodies
// (robots, moving obstacles) and the static boxes within its reach.
//
// Built for a thousand pedestrians a step: the pedestrians and the other
// moving bodies are filed once a step in grids of their own (a counting sort
// of their indices by cell, O(N)); a pedestrian's static boxes are kept from
// step to step and looked up again only when it enters another 1 m cell.
// Every test compares squared distances. Neighbours are listed in index
// order, whatever the grids' cells, so the forces' sums are reproducible.
// Pure: no I/O; the world owns one.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "sim/geometry/planar_geometry.h"
#include "sim/world/body_grid.h"
#include "sim/world/social_force.h"

namespace fleet::sim {

class PedestrianNeighbours {
 public:
  // `reach_m`: how far beyond its own body a pedestrian feels anything (from
  // another pedestrian's body where it is or where it will be `step_time_s`
  // ahead; from the nearest point of a box or of a moving body).
  PedestrianNeighbours(double reach_m, double step_time_s);

  // The static boxes, indexed as `grid` files them, and each one's bottom
  // height (a pedestrian walks under a box whose bottom is above its head).
  void set_statics(const std::vector<OrientedRect>& rects, const std::vector<double>& bottom_z_m);

  struct Body {
    OrientedRect rect;
    bool robot{false};  // false: a moving obstacle that is no pedestrian (felt as a wall)
  };
  // This step's pedestrians (walker indices are their positions in
  // `walkers`, the same every step) and other moving bodies.
  void update(const std::vector<PedestrianState>& walkers, const std::vector<Body>& bodies);

  // Fills `around` for walker `w`, `height_m` tall: the other pedestrians
  // (in walker order, with `neighbour_walkers` their indices), the robots
  // when `sees_robots`, and as walls the static boxes and other moving
  // obstacles within reach. `around.group` is left alone.
  void gather(size_t w, double height_m, const BodyGrid& grid, bool sees_robots, Surroundings& around,
              std::vector<int>& neighbour_walkers);

  // What one gather works in: threads gathering for different walkers at once
  // each bring their own (a walker's cached boxes are its own).
  struct Scratch {
    std::vector<int> found;
    std::vector<int> statics;
    std::vector<int> dynamics;
    BodyGrid::Scratch grid;  // the grid's own marks of one query
  };
  void gather(size_t w, double height_m, const BodyGrid& grid, bool sees_robots, Surroundings& around,
              std::vector<int>& neighbour_walkers, Scratch& scratch);

 private:
  // Indices of points filed by cell: one counting sort per build.
  class PointGrid {
   public:
    void build(const std::vector<Eigen::Vector2d>& points, double cell_m);
    // Every index filed in the cells the box [min, max] overlaps.
    void collect(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m, std::vector<int>& out) const;

   private:
    Eigen::Vector2d origin_m_{Eigen::Vector2d::Zero()};
    double cell_m_{1.0};
    int nx_{0};
    int ny_{0};
    std::vector<int> start_;  // per cell, into order_; nx * ny + 1 entries
    std::vector<int> order_;
    std::vector<int> next_;   // build scratch: the next free slot of each cell
  };
  struct StaticBox {
    OrientedRect rect;
    Eigen::Vector2d axis_x{1.0, 0.0};
    double bottom_z_m{0.0};
  };
  struct StaticCache {
    long cell_x{0};
    long cell_y{0};
    bool valid{false};
    std::vector<int> boxes;
  };
  // Squared distance from `point_m` to the box (0 inside).
  static double squared_distance(const StaticBox& box, const Eigen::Vector2d& point_m);
  void refill(StaticCache& cache, long cx, long cy, double reach_m, double height_m, const BodyGrid& grid,
              Scratch& scratch) const;

  double reach_m_;
  double step_time_s_;
  std::vector<StaticBox> statics_;
  std::vector<StaticCache> caches_;  // per walker
  const std::vector<PedestrianState>* walkers_{nullptr};
  const std::vector<Body>* bodies_{nullptr};
  PointGrid walker_grid_;  // by the midpoint of where a walker is and where it will be
  PointGrid body_grid_;    // by centre
  double max_half_step_m_{0.0};
  double max_walker_radius_m_{0.0};
  double max_body_radius_m_{0.0};
  std::vector<Eigen::Vector2d> points_;  // scratch
  std::vector<Eigen::Vector2d> ahead_;   // per walker: where it will be one step time ahead
  Scratch scratch_;  // of the gather without a scratch of its own
};

}  // namespace fleet::sim
