// The fleet controller's memory of where it has seen static things: a grid in
// the world frame over the start, the goal and a margin, in which every cell a
// ray's static hit fell into stays occupied (static things do not move; the
// rays tell static hits from robots and moving obstacles). Unknown cells count
// as free, so a plan on this map is optimistic: it tries the way it has not
// yet seen blocked, and learns. Pure: no I/O, no clock.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "agent/controller/observation.h"

namespace fleet::agent {

struct ObstacleMapSpec {
  double cell_m{0.4};
  double hard_radius_m{1.05};   // a cell this near (centre to centre) an occupied one is not traversable
  double close_radius_m{1.25};  // a cell this near one costs much more to cross (a last resort)
  double soft_radius_m{2.5};    // a cell this near one costs more to cross
  double margin_m{30.0};       // around the start-goal box
  int64_t max_cells{4'000'000};  // cells grow beyond cell_m to stay under this
};

class ObstacleMap {
 public:
  // A map covering start and goal, margin_m around them.
  ObstacleMap(const Eigen::Vector2d& start_m, const Eigen::Vector2d& goal_m, const ObstacleMapSpec& spec);

  // Files this observation's static hits (the rays' hit points in the world frame),
  // and the face between a ray's hit and its hit of the tick before when they lie
  // close together (the ray swept along a face). Returns true when a cell became occupied.
  bool add_static_hits(const Observation& observation);
  // Marks the cell of a world point occupied (no-op outside the map). Returns true when new.
  bool mark_occupied(const Eigen::Vector2d& point_m);
  // Marks it occupied as a guess (something the rays did not see, inferred from
  // a stall): a ray's hit in the cell later makes it seen; clear_guesses()
  // frees the cells still guessed. Returns true when new.
  bool mark_guessed(const Eigen::Vector2d& point_m);
  // Frees every cell occupied only by a guess; returns how many.
  int clear_guesses();
  int64_t guessed_cells() const { return static_cast<int64_t>(guessed_.size()); }

  int width() const { return width_; }
  int height() const { return height_; }
  double cell_m() const { return cell_m_; }
  bool inside(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }
  // The cell of a world point; may lie outside (check inside()).
  Eigen::Vector2i cell_of(const Eigen::Vector2d& point_m) const;
  Eigen::Vector2d centre_of(int ix, int iy) const;
  bool occupied(int ix, int iy) const { return occupants_.count(static_cast<uint32_t>(index(ix, iy))) != 0; }
  // Not traversable: within hard_radius_m of an occupied cell, or outside the map.
  bool blocked(int ix, int iy) const { return !inside(ix, iy) || cells_[index(ix, iy)].hard > 0; }
  // Within close_radius_m / soft_radius_m of an occupied cell.
  bool close_to_obstacle(int ix, int iy) const { return cells_[index(ix, iy)].close > 0; }
  bool near_obstacle(int ix, int iy) const { return cells_[index(ix, iy)].soft > 0; }
  int64_t occupied_cells() const { return occupied_total_; }
  // Appends the first hit point of every occupied cell within radius_m of centre_m.
  void hits_near(const Eigen::Vector2d& centre_m, double radius_m, std::vector<Eigen::Vector2d>& out) const;

 private:
  size_t index(int ix, int iy) const { return static_cast<size_t>(iy) * static_cast<size_t>(width_) + static_cast<size_t>(ix); }
  // Counts (delta +1) or uncounts (-1) an occupied cell in every cell whose
  // centre lies within each radius of its centre.
  void count_disks(int ix, int iy, int delta);

  Eigen::Vector2d origin_m_;  // the corner of cell (0, 0)
  double cell_m_;
  int width_;
  int height_;
  // Three bytes a cell, the few occupied cells apart (a map of 750,000 cells
  // took 8 MB with a hit index and 16-bit counts per cell): a count saturates
  // at 255 and then stays, which a soft disk reaches only with radii above about
  // 9 cells.
  struct Cell {
    uint8_t hard{0};   // occupied cells within hard_radius_m
    uint8_t close{0};  // occupied cells within close_radius_m
    uint8_t soft{0};   // occupied cells within soft_radius_m
  };
  struct Occupant {
    uint32_t hit;  // its point in hits_
    bool guessed;  // occupied by a guess only
  };
  std::vector<Cell> cells_;
  std::unordered_map<uint32_t, Occupant> occupants_;  // by cell index
  std::vector<Eigen::Vector2d> hits_;   // the first hit point that fell into each occupied cell
  double hard_radius_m_;
  double close_radius_m_;
  double soft_radius_m_;
  int64_t occupied_total_{0};
  std::vector<size_t> guessed_;          // cells occupied by a guess (Occupant::guessed while only by one)
  std::vector<Eigen::Vector2d> last_hit_;  // per ray: its static hit of the last tick (NaN: none)
};

}  // namespace fleet::agent
