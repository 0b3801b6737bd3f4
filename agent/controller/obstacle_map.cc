#include "agent/controller/obstacle_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fleet::agent {

ObstacleMap::ObstacleMap(const Eigen::Vector2d& start_m, const Eigen::Vector2d& goal_m, const ObstacleMapSpec& spec) {
  const Eigen::Vector2d lo = start_m.cwiseMin(goal_m) - Eigen::Vector2d::Constant(spec.margin_m);
  const Eigen::Vector2d hi = start_m.cwiseMax(goal_m) + Eigen::Vector2d::Constant(spec.margin_m);
  const Eigen::Vector2d extent = hi - lo;
  cell_m_ = spec.cell_m;
  const double area_cells = extent.x() * extent.y() / (cell_m_ * cell_m_);
  if (area_cells > static_cast<double>(spec.max_cells)) cell_m_ *= std::sqrt(area_cells / static_cast<double>(spec.max_cells));
  width_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cell_m_)));
  height_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cell_m_)));
  origin_m_ = lo;
  const size_t cells = static_cast<size_t>(width_) * static_cast<size_t>(height_);
  cells_.assign(cells, Cell{});
  hard_radius_m_ = spec.hard_radius_m;
  close_radius_m_ = std::max(spec.close_radius_m, spec.hard_radius_m);
  soft_radius_m_ = std::max(spec.soft_radius_m, close_radius_m_);
}

Eigen::Vector2i ObstacleMap::cell_of(const Eigen::Vector2d& point_m) const {
  const Eigen::Vector2d local = (point_m - origin_m_) / cell_m_;
  return {static_cast<int>(std::floor(local.x())), static_cast<int>(std::floor(local.y()))};
}

Eigen::Vector2d ObstacleMap::centre_of(int ix, int iy) const {
  return origin_m_ + cell_m_ * Eigen::Vector2d(ix + 0.5, iy + 0.5);
}

void ObstacleMap::count_disks(int ix, int iy, int delta) {
  // Distances between cell centres: a hit anywhere in a cell counts as its centre.
  const Eigen::Vector2d point_m = centre_of(ix, iy);
  const Eigen::Vector2i lo = cell_of(point_m - Eigen::Vector2d::Constant(soft_radius_m_));
  const Eigen::Vector2i hi = cell_of(point_m + Eigen::Vector2d::Constant(soft_radius_m_));
  const double hard2 = hard_radius_m_ * hard_radius_m_ + 1e-9;
  const double close2 = close_radius_m_ * close_radius_m_ + 1e-9;
  const double soft2 = soft_radius_m_ * soft_radius_m_ + 1e-9;
  const auto bump = [delta](uint8_t& count) {
    if (count == std::numeric_limits<uint8_t>::max()) return;  // saturated: stays
    if (delta > 0) ++count;
    else if (count > 0) --count;
  };
  for (int y = std::max(0, lo.y()); y <= std::min(height_ - 1, hi.y()); ++y) {
    for (int x = std::max(0, lo.x()); x <= std::min(width_ - 1, hi.x()); ++x) {
      const double d2 = (centre_of(x, y) - point_m).squaredNorm();
      if (d2 > soft2) continue;
      Cell& cell = cells_[index(x, y)];
      bump(cell.soft);
      if (d2 <= close2) bump(cell.close);
      if (d2 <= hard2) bump(cell.hard);
    }
  }
}

bool ObstacleMap::mark_guessed(const Eigen::Vector2d& point_m) {
  const Eigen::Vector2i cell = cell_of(point_m);
  if (!inside(cell.x(), cell.y())) return false;
  const size_t i = index(cell.x(), cell.y());
  // Guessed again, or seen already: as it was (mark_occupied would take a
  // second guess for a sighting, and the guess would stay for good).
  if (occupants_.count(static_cast<uint32_t>(i)) != 0) return false;
  mark_occupied(point_m);
  occupants_.at(static_cast<uint32_t>(i)).guessed = true;
  guessed_.push_back(i);
  return true;
}

int ObstacleMap::clear_guesses() {
  int freed = 0;
  for (const size_t i : guessed_) {
    const auto occupant = occupants_.find(static_cast<uint32_t>(i));
    if (occupant == occupants_.end() || !occupant->second.guessed) continue;  // seen by a ray since
    occupants_.erase(occupant);  // its point stays in hits_, unreferenced
    count_disks(static_cast<int>(i % static_cast<size_t>(width_)), static_cast<int>(i / static_cast<size_t>(width_)), -1);
    --occupied_total_;
    ++freed;
  }
  guessed_.clear();
  return freed;
}

bool ObstacleMap::mark_occupied(const Eigen::Vector2d& point_m) {
  const Eigen::Vector2i cell = cell_of(point_m);
  if (!inside(cell.x(), cell.y())) return false;
  const auto [occupant, fresh] = occupants_.try_emplace(static_cast<uint32_t>(index(cell.x(), cell.y())),
                                                        Occupant{static_cast<uint32_t>(hits_.size()), false});
  if (!fresh) {
    occupant->second.guessed = false;  // seen now, whether guessed before or not
    return false;
  }
  hits_.push_back(point_m);
  ++occupied_total_;
  count_disks(cell.x(), cell.y(), +1);
  return true;
}

void ObstacleMap::hits_near(const Eigen::Vector2d& centre_m, double radius_m, std::vector<Eigen::Vector2d>& out) const {
  const Eigen::Vector2i lo = cell_of(centre_m - Eigen::Vector2d::Constant(radius_m));
  const Eigen::Vector2i hi = cell_of(centre_m + Eigen::Vector2d::Constant(radius_m));
  for (int iy = std::max(0, lo.y()); iy <= std::min(height_ - 1, hi.y()); ++iy) {
    for (int ix = std::max(0, lo.x()); ix <= std::min(width_ - 1, hi.x()); ++ix) {
      const auto occupant = occupants_.find(static_cast<uint32_t>(index(ix, iy)));
      if (occupant == occupants_.end()) continue;
      const Eigen::Vector2d& hit = hits_[occupant->second.hit];
      if ((hit - centre_m).norm() <= radius_m) out.push_back(hit);
    }
  }
}

bool ObstacleMap::add_static_hits(const Observation& o) {
  constexpr double kSweepGapM = 0.6;  // hits of one ray this near on consecutive ticks: one face
  const double nan = std::numeric_limits<double>::quiet_NaN();
  last_hit_.resize(o.rays.size(), Eigen::Vector2d(nan, nan));
  bool changed = false;
  const double c = std::cos(o.yaw_rad);
  const double s = std::sin(o.yaw_rad);
  for (size_t i = 0; i < o.rays.size(); ++i) {
    const RayReading& ray = o.rays[i];
    if (ray.hit != HitKind::kStatic) {
      last_hit_[i] = Eigen::Vector2d(nan, nan);
      continue;
    }
    const double a = ray.angle_rad;
    const Eigen::Vector2d direction(c * std::cos(a) - s * std::sin(a), s * std::cos(a) + c * std::sin(a));
    const Eigen::Vector2d hit = Eigen::Vector2d(o.x_m, o.y_m) + ray.range_m * direction;
    changed = mark_occupied(hit) || changed;
    const Eigen::Vector2d before = last_hit_[i];
    const double gap_m = (hit - before).norm();  // NaN without a hit before
    if (gap_m > 0.5 * cell_m_ && gap_m < kSweepGapM) {
      const int steps = static_cast<int>(std::ceil(gap_m / (0.5 * cell_m_)));
      for (int k = 1; k < steps; ++k) changed = mark_occupied(before + (hit - before) * (double(k) / steps)) || changed;
    }
    last_hit_[i] = hit;
  }
  return changed;
}

}  // namespace fleet::agent
