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
  hit_index_.assign(cells, -1);
  guess_flag_.assign(cells, 0);
  hard_count_.assign(cells, 0);
  close_count_.assign(cells, 0);
  soft_count_.assign(cells, 0);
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
  const auto bump = [delta](uint16_t& count) {
    if (count == std::numeric_limits<uint16_t>::max()) return;  // saturated: stays
    if (delta > 0) ++count;
    else if (count > 0) --count;
  };
  for (int y = std::max(0, lo.y()); y <= std::min(height_ - 1, hi.y()); ++y) {
    for (int x = std::max(0, lo.x()); x <= std::min(width_ - 1, hi.x()); ++x) {
      const double d2 = (centre_of(x, y) - point_m).squaredNorm();
      if (d2 > soft2) continue;
      const size_t i = index(x, y);
      bump(soft_count_[i]);
      if (d2 <= close2) bump(close_count_[i]);
      if (d2 <= hard2) bump(hard_count_[i]);
    }
  }
}

bool ObstacleMap::mark_guessed(const Eigen::Vector2d& point_m) {
  if (!mark_occupied(point_m)) return false;
  const Eigen::Vector2i cell = cell_of(point_m);
  const size_t i = index(cell.x(), cell.y());
  guess_flag_[i] = 1;
  guessed_.push_back(i);
  return true;
}

int ObstacleMap::clear_guesses() {
  int freed = 0;
  for (const size_t i : guessed_) {
    if (!guess_flag_[i]) continue;  // seen by a ray since
    guess_flag_[i] = 0;
    count_disks(static_cast<int>(i % static_cast<size_t>(width_)), static_cast<int>(i / static_cast<size_t>(width_)), -1);
    hit_index_[i] = -1;  // its point stays in hits_, unreferenced
    --occupied_total_;
    ++freed;
  }
  guessed_.clear();
  return freed;
}

bool ObstacleMap::mark_occupied(const Eigen::Vector2d& point_m) {
  const Eigen::Vector2i cell = cell_of(point_m);
  if (!inside(cell.x(), cell.y())) return false;
  int32_t& hit = hit_index_[index(cell.x(), cell.y())];
  if (hit >= 0) {
    guess_flag_[index(cell.x(), cell.y())] = 0;  // seen now, whether guessed before or not
    return false;
  }
  hit = static_cast<int32_t>(hits_.size());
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
      const int32_t hit = hit_index_[index(ix, iy)];
      if (hit >= 0 && (hits_[static_cast<size_t>(hit)] - centre_m).norm() <= radius_m) {
        out.push_back(hits_[static_cast<size_t>(hit)]);
      }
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
