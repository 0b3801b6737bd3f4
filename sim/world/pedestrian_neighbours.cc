#include "sim/world/pedestrian_neighbours.h"

#include <algorithm>
#include <cmath>

namespace fleet::sim {
namespace {

// The cell of a walker's static-box cache, and its half diagonal.
constexpr double kStaticCell_m = 1.0;
constexpr double kStaticCellHalfDiagonal_m = 0.7071067811865476 * kStaticCell_m;
// Cells of the walker and body grids; coarser when the points spread far.
constexpr double kPointCell_m = 1.0;

}  // namespace

void PedestrianNeighbours::PointGrid::build(const std::vector<Eigen::Vector2d>& points, double cell_m) {
  order_.resize(points.size());
  if (points.empty()) {
    nx_ = ny_ = 0;
    start_.assign(1, 0);
    return;
  }
  Eigen::Vector2d lo = points.front();
  Eigen::Vector2d hi = points.front();
  for (const Eigen::Vector2d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // At most about four cells per point: a few far-flung points do not make a huge grid.
  const double cells_cap = 4.0 * static_cast<double>(points.size()) + 16.0;
  const Eigen::Vector2d extent = hi - lo;
  cell_m_ = std::max(cell_m, std::sqrt(std::max(extent.x(), 1e-9) * std::max(extent.y(), 1e-9) / cells_cap));
  while ((std::floor(extent.x() / cell_m_) + 1.0) * (std::floor(extent.y() / cell_m_) + 1.0) > cells_cap) {
    cell_m_ *= 2.0;
  }
  origin_m_ = lo;
  nx_ = static_cast<int>(extent.x() / cell_m_) + 1;
  ny_ = static_cast<int>(extent.y() / cell_m_) + 1;
  start_.assign(static_cast<size_t>(nx_) * static_cast<size_t>(ny_) + 1, 0);
  auto cell_of = [&](const Eigen::Vector2d& p) {
    const int cx = std::min(nx_ - 1, static_cast<int>((p.x() - origin_m_.x()) / cell_m_));
    const int cy = std::min(ny_ - 1, static_cast<int>((p.y() - origin_m_.y()) / cell_m_));
    return static_cast<size_t>(cy) * static_cast<size_t>(nx_) + static_cast<size_t>(cx);
  };
  for (const Eigen::Vector2d& p : points) ++start_[cell_of(p) + 1];
  for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  next_.assign(start_.begin(), start_.end() - 1);
  for (size_t i = 0; i < points.size(); ++i) {
    order_[static_cast<size_t>(next_[cell_of(points[i])]++)] = static_cast<int>(i);
  }
}

void PedestrianNeighbours::PointGrid::collect(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m,
                                              std::vector<int>& out) const {
  if (nx_ == 0) return;
  auto clamp_cell = [](double v, int n) {
    if (v < 0.0) return 0;
    if (v >= static_cast<double>(n)) return n - 1;
    return static_cast<int>(v);
  };
  const Eigen::Vector2d a = (min_m - origin_m_) / cell_m_;
  const Eigen::Vector2d b = (max_m - origin_m_) / cell_m_;
  if (b.x() < 0.0 || b.y() < 0.0 || a.x() >= nx_ || a.y() >= ny_) return;
  const int x0 = clamp_cell(a.x(), nx_);
  const int x1 = clamp_cell(b.x(), nx_);
  const int y0 = clamp_cell(a.y(), ny_);
  const int y1 = clamp_cell(b.y(), ny_);
  for (int cy = y0; cy <= y1; ++cy) {
    const size_t row = static_cast<size_t>(cy) * static_cast<size_t>(nx_);
    const int from = start_[row + static_cast<size_t>(x0)];
    const int to = start_[row + static_cast<size_t>(x1) + 1];
    out.insert(out.end(), order_.begin() + from, order_.begin() + to);
  }
}

PedestrianNeighbours::PedestrianNeighbours(double reach_m, double step_time_s)
    : reach_m_(reach_m), step_time_s_(step_time_s) {}

void PedestrianNeighbours::set_statics(const std::vector<OrientedRect>& rects, const std::vector<double>& bottom_z_m) {
  statics_.clear();
  for (size_t i = 0; i < rects.size(); ++i) {
    statics_.push_back({rects[i], {std::cos(rects[i].yaw_rad), std::sin(rects[i].yaw_rad)}, bottom_z_m.at(i)});
  }
  for (StaticCache& c : caches_) c.valid = false;
}

double PedestrianNeighbours::squared_distance(const StaticBox& box, const Eigen::Vector2d& point_m) {
  const Eigen::Vector2d d = point_m - box.rect.center_m;
  const Eigen::Vector2d local{d.dot(box.axis_x), box.axis_x.x() * d.y() - box.axis_x.y() * d.x()};
  return (local.cwiseAbs() - box.rect.half_extents_m).cwiseMax(0.0).squaredNorm();
}

void PedestrianNeighbours::update(const std::vector<PedestrianState>& walkers, const std::vector<Body>& bodies) {
  walkers_ = &walkers;
  bodies_ = &bodies;
  if (caches_.size() != walkers.size()) caches_.assign(walkers.size(), StaticCache{});
  max_half_step_m_ = 0.0;
  max_walker_radius_m_ = 0.0;
  points_.clear();
  ahead_.clear();
  for (const PedestrianState& w : walkers) {
    const Eigen::Vector2d half_step = 0.5 * step_time_s_ * w.velocity_mps;
    max_half_step_m_ = std::max(max_half_step_m_, half_step.norm());
    max_walker_radius_m_ = std::max(max_walker_radius_m_, w.radius_m);
    points_.push_back(w.position_m + half_step);
    ahead_.push_back(w.position_m + step_time_s_ * w.velocity_mps);
  }
  walker_grid_.build(points_, kPointCell_m);
  max_body_radius_m_ = 0.0;
  points_.clear();
  for (const Body& b : bodies) {
    max_body_radius_m_ = std::max(max_body_radius_m_, b.rect.bounding_radius_m());
    points_.push_back(b.rect.center_m);
  }
  body_grid_.build(points_, kPointCell_m);
}

void PedestrianNeighbours::refill(StaticCache& cache, long cx, long cy, double reach_m, double height_m,
                                  const BodyGrid& grid, Scratch& scratch) const {
  cache.cell_x = cx;
  cache.cell_y = cy;
  cache.valid = true;
  cache.boxes.clear();
  const Eigen::Vector2d centre{(static_cast<double>(cx) + 0.5) * kStaticCell_m,
                               (static_cast<double>(cy) + 0.5) * kStaticCell_m};
  const double within_m = reach_m + kStaticCellHalfDiagonal_m;
  const Eigen::Vector2d box = Eigen::Vector2d::Constant(within_m);
  grid.candidates(centre - box, centre + box, scratch.statics, scratch.dynamics, scratch.grid);
  std::sort(scratch.statics.begin(), scratch.statics.end());
  for (int k : scratch.statics) {
    const StaticBox& s = statics_.at(static_cast<size_t>(k));
    if (s.bottom_z_m >= height_m) continue;  // overhead
    if (squared_distance(s, centre) > within_m * within_m) continue;
    cache.boxes.push_back(k);
  }
}

void PedestrianNeighbours::gather(size_t w, double height_m, const BodyGrid& grid, bool sees_robots,
                                  Surroundings& around, std::vector<int>& neighbour_walkers) {
  gather(w, height_m, grid, sees_robots, around, neighbour_walkers, scratch_);
}

void PedestrianNeighbours::gather(size_t w, double height_m, const BodyGrid& grid, bool sees_robots,
                                  Surroundings& around, std::vector<int>& neighbour_walkers, Scratch& scratch) {
  std::vector<int>& found = scratch.found;
  const std::vector<PedestrianState>& walkers = *walkers_;
  const PedestrianState& self = walkers[w];
  const Eigen::Vector2d p = self.position_m;
  const double reach_m = reach_m_ + self.radius_m;
  around.pedestrians.clear();
  around.robots.clear();
  around.walls.clear();
  neighbour_walkers.clear();

  // Static boxes: the cell's cached list, then the exact distance.
  StaticCache& cache = caches_[w];
  const long cx = static_cast<long>(std::floor(p.x() / kStaticCell_m));
  const long cy = static_cast<long>(std::floor(p.y() / kStaticCell_m));
  if (!cache.valid || cache.cell_x != cx || cache.cell_y != cy) refill(cache, cx, cy, reach_m, height_m, grid, scratch);
  for (int k : cache.boxes) {
    const StaticBox& s = statics_[static_cast<size_t>(k)];
    if (squared_distance(s, p) <= reach_m * reach_m) around.walls.push_back(s.rect);
  }

  // Other pedestrians: where they are or where they will be one step time ahead.
  found.clear();
  const Eigen::Vector2d walker_box = Eigen::Vector2d::Constant(reach_m + max_walker_radius_m_ + max_half_step_m_);
  walker_grid_.collect(p - walker_box, p + walker_box, found);
  for (int k : found) {
    if (static_cast<size_t>(k) == w) continue;
    const PedestrianState& other = walkers[static_cast<size_t>(k)];
    const double near_m = reach_m + other.radius_m;
    const double near2 = near_m * near_m;
    if ((other.position_m - p).squaredNorm() > near2 && (ahead_[static_cast<size_t>(k)] - p).squaredNorm() > near2) {
      continue;
    }
    neighbour_walkers.push_back(k);
  }
  std::sort(neighbour_walkers.begin(), neighbour_walkers.end());
  for (int k : neighbour_walkers) around.pedestrians.push_back(walkers[static_cast<size_t>(k)]);

  // Robots and the moving obstacles that are no pedestrians: their bounding circles.
  if (bodies_->empty()) return;
  found.clear();
  const Eigen::Vector2d body_box = Eigen::Vector2d::Constant(reach_m + max_body_radius_m_);
  body_grid_.collect(p - body_box, p + body_box, found);
  size_t kept = 0;
  for (int k : found) {
    const Body& b = (*bodies_)[static_cast<size_t>(k)];
    const double within_m = reach_m + b.rect.bounding_radius_m();
    if ((b.rect.center_m - p).squaredNorm() <= within_m * within_m) found[kept++] = k;
  }
  found.resize(kept);
  std::sort(found.begin(), found.end());
  for (int k : found) {
    const Body& b = (*bodies_)[static_cast<size_t>(k)];
    if (!b.robot) {
      around.walls.push_back(b.rect);
    } else if (sees_robots) {
      around.robots.push_back(b.rect);
    }
  }
}

}  // namespace fleet::sim
