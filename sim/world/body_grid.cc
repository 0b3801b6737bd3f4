#include "sim/world/body_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fleet::sim {

BodyGrid::BodyGrid(double half_x_m, double half_y_m, double cell_m)
    : half_x_m_(half_x_m),
      half_y_m_(half_y_m),
      cell_m_(cell_m),
      nx_(std::max(1, static_cast<int>(std::ceil(2.0 * half_x_m / cell_m)))),
      ny_(std::max(1, static_cast<int>(std::ceil(2.0 * half_y_m / cell_m)))),
      cells_(static_cast<size_t>(nx_) * static_cast<size_t>(ny_)) {}

int BodyGrid::cell_x(double x_m) const {
  return std::clamp(static_cast<int>(std::floor((x_m + half_x_m_) / cell_m_)), 0, nx_ - 1);
}

int BodyGrid::cell_y(double y_m) const {
  return std::clamp(static_cast<int>(std::floor((y_m + half_y_m_) / cell_m_)), 0, ny_ - 1);
}

template <class Visit>
void BodyGrid::for_cells_of(const OrientedRect& rect, Visit visit) {
  double min_x = std::numeric_limits<double>::infinity();
  double min_y = min_x;
  double max_x = -min_x;
  double max_y = -min_x;
  for (const Eigen::Vector2d& c : rect.corners()) {
    min_x = std::min(min_x, c.x());
    max_x = std::max(max_x, c.x());
    min_y = std::min(min_y, c.y());
    max_y = std::max(max_y, c.y());
  }
  for (int y = cell_y(min_y); y <= cell_y(max_y); ++y) {
    for (int x = cell_x(min_x); x <= cell_x(max_x); ++x) visit(cells_[static_cast<size_t>(y * nx_ + x)]);
  }
}

void BodyGrid::set_static(const std::vector<OrientedRect>& rects) {
  statics_ = rects;
  for (Cell& cell : cells_) cell.statics.clear();
  for (size_t i = 0; i < statics_.size(); ++i) {
    for_cells_of(statics_[i], [i](Cell& cell) { cell.statics.push_back(static_cast<int>(i)); });
  }
  seen_static_.assign(statics_.size(), 0);
}

void BodyGrid::set_dynamic(const std::vector<OrientedRect>& rects, const std::vector<int>& owner) {
  dynamics_ = rects;
  owners_ = owner;
  for (Cell& cell : cells_) cell.dynamics.clear();
  for (size_t i = 0; i < dynamics_.size(); ++i) {
    for_cells_of(dynamics_[i], [i](Cell& cell) { cell.dynamics.push_back(static_cast<int>(i)); });
  }
  seen_dynamic_.resize(dynamics_.size(), 0);
}

double BodyGrid::clearance_m(const OrientedRect& hull, int self) const {
  ++stamp_;
  double best = std::numeric_limits<double>::infinity();
  const int cx = cell_x(hull.center_m.x());
  const int cy = cell_y(hull.center_m.y());
  const double hull_radius = hull.bounding_radius_m();
  const int max_ring = std::max(nx_, ny_);
  const auto consider = [&](const OrientedRect& other) {
    // Bounding circles first: the exact test only where it could beat the best.
    const double lower_bound = (other.center_m - hull.center_m).norm() - other.bounding_radius_m() - hull_radius;
    if (lower_bound < best) best = std::min(best, rect_distance_m(hull, other));
  };
  for (int ring = 0; ring <= max_ring; ++ring) {
    // Everything not yet visited lies outside the block of rings < ring.
    if (best <= ring * cell_m_ - cell_m_ - hull_radius) break;
    for (int y = cy - ring; y <= cy + ring; ++y) {
      if (y < 0 || y >= ny_) continue;
      const bool edge_row = y == cy - ring || y == cy + ring;
      for (int x = cx - ring; x <= cx + ring; x += edge_row ? 1 : 2 * ring) {
        if (x >= 0 && x < nx_) {
          const Cell& cell = cells_[static_cast<size_t>(y * nx_ + x)];
          for (int i : cell.statics) {
            if (seen_static_[static_cast<size_t>(i)] == stamp_) continue;
            seen_static_[static_cast<size_t>(i)] = stamp_;
            consider(statics_[static_cast<size_t>(i)]);
          }
          for (int i : cell.dynamics) {
            if (seen_dynamic_[static_cast<size_t>(i)] == stamp_ || owners_[static_cast<size_t>(i)] == self) continue;
            seen_dynamic_[static_cast<size_t>(i)] = stamp_;
            consider(dynamics_[static_cast<size_t>(i)]);
          }
        }
        if (ring == 0) break;
      }
    }
  }
  return best;
}

void BodyGrid::candidates(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m, std::vector<int>& statics,
                          std::vector<int>& dynamics) const {
  ++stamp_;
  statics.clear();
  dynamics.clear();
  for (int y = cell_y(min_m.y()); y <= cell_y(max_m.y()); ++y) {
    for (int x = cell_x(min_m.x()); x <= cell_x(max_m.x()); ++x) {
      const Cell& cell = cells_[static_cast<size_t>(y * nx_ + x)];
      for (int i : cell.statics) {
        if (seen_static_[static_cast<size_t>(i)] == stamp_) continue;
        seen_static_[static_cast<size_t>(i)] = stamp_;
        statics.push_back(i);
      }
      for (int i : cell.dynamics) {
        if (seen_dynamic_[static_cast<size_t>(i)] == stamp_) continue;
        seen_dynamic_[static_cast<size_t>(i)] = stamp_;
        dynamics.push_back(i);
      }
    }
  }
}

}  // namespace fleet::sim
