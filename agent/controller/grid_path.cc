#include "agent/controller/grid_path.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <memory>
#include <queue>
#include <utility>

namespace fleet::agent {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

// The nearest free cell to a blocked start, within reach (breadth first).
bool escape_start(const ObstacleMap& map, Eigen::Vector2i* cell, double reach_m) {
  const int reach = static_cast<int>(std::ceil(reach_m / map.cell_m()));
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2i found = *cell;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const int x = cell->x() + dx;
      const int y = cell->y() + dy;
      const double d = std::hypot(dx, dy);
      if (d * map.cell_m() > reach_m || d >= best || map.blocked(x, y)) continue;
      best = d;
      found = {x, y};
    }
  }
  if (!std::isfinite(best)) return false;
  *cell = found;
  return true;
}

// The cost and parent of each cell the search has reached, in pages of 16 x 16
// cells allocated when the search first reaches one: memory follows what the
// search reaches, not the map's area (dense arrays of a 750,000-cell map took
// 9 MB a plan, and filling them was much of a plan's time), and neighbours stay
// neighbours in memory.
class ReachedCells {
 public:
  ReachedCells(int width, int height)
      : pages_x_((width + kSide - 1) / kSide), pages_(static_cast<size_t>(pages_x_) * ((height + kSide - 1) / kSide)) {}

  double cost(int x, int y) const {
    const Page* page = pages_[page_of(x, y)].get();
    return page == nullptr ? std::numeric_limits<double>::infinity() : page->cost[slot_of(x, y)];
  }
  int32_t parent(int x, int y) const {
    const Page* page = pages_[page_of(x, y)].get();
    return page == nullptr ? -1 : page->parent[slot_of(x, y)];
  }
  // Records a cheaper way to (x, y); false when its recorded cost is not above `cost`.
  bool improve(int x, int y, double cost, int32_t parent) {
    std::unique_ptr<Page>& page = pages_[page_of(x, y)];
    if (page == nullptr) page = std::make_unique<Page>();
    const size_t slot = slot_of(x, y);
    if (!(cost + 1e-12 < page->cost[slot])) return false;
    page->cost[slot] = cost;
    page->parent[slot] = parent;
    return true;
  }

 private:
  static constexpr int kSide = 16;
  struct Page {
    Page() {
      std::fill(std::begin(cost), std::end(cost), std::numeric_limits<double>::infinity());
      std::fill(std::begin(parent), std::end(parent), -1);
    }
    double cost[kSide * kSide];
    int32_t parent[kSide * kSide];
  };
  size_t page_of(int x, int y) const {
    return static_cast<size_t>(y / kSide) * static_cast<size_t>(pages_x_) + static_cast<size_t>(x / kSide);
  }
  static size_t slot_of(int x, int y) { return static_cast<size_t>((y % kSide) * kSide + (x % kSide)); }

  int pages_x_;
  std::vector<std::unique_ptr<Page>> pages_;
};

}  // namespace

std::vector<Eigen::Vector2d> plan_path(const ObstacleMap& map, const PathQuery& q) {
  Eigen::Vector2i start = map.cell_of(q.start_m);
  if (!map.inside(start.x(), start.y())) return {};
  const Eigen::Vector2i given_start = start;
  if (map.blocked(start.x(), start.y()) && !escape_start(map, &start, q.start_escape_m)) return {};
  const int w = map.width();
  const size_t cells = static_cast<size_t>(w) * static_cast<size_t>(map.height());  // also "none"
  const auto id = [w](int x, int y) { return static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x); };
  const double cell = map.cell_m();
  const auto heuristic = [&](int x, int y) {
    const double d = (map.centre_of(x, y) - q.goal_m).norm() - q.goal_slack_m;
    return std::max(0.0, d);
  };
  ReachedCells reached_cells(w, map.height());
  // Ordered by f, then by cell; each entry also keeps the estimate it was
  // pushed with, so a pop needs no square root.
  struct Entry {
    double f;
    size_t cell;
    double h;
    bool operator>(const Entry& other) const { return f != other.f ? f > other.f : cell > other.cell; }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const size_t start_id = id(start.x(), start.y());
  reached_cells.improve(start.x(), start.y(), 0.0, -1);
  const double start_h = heuristic(start.x(), start.y());
  open.push({start_h, start_id, start_h});
  int64_t expansions = 0;
  size_t reached = cells;  // none
  while (!open.empty() && expansions < q.max_expansions) {
    const Entry top = open.top();
    open.pop();
    const size_t current = top.cell;
    const int cx = static_cast<int>(current % static_cast<size_t>(w));
    const int cy = static_cast<int>(current / static_cast<size_t>(w));
    const double cost_here = reached_cells.cost(cx, cy);
    if (top.f > cost_here + top.h + 1e-9) continue;  // a stale entry
    ++expansions;
    // The estimate is zero exactly where the cell's centre is within the goal's slack.
    if (top.h == 0.0) {
      reached = current;
      break;
    }
    for (int k = 0; k < 8; ++k) {
      const int nx = cx + kDx[k];
      const int ny = cy + kDy[k];
      if (map.blocked(nx, ny)) continue;
      // A diagonal step may not cut the corner of a blocked cell.
      if (k >= 4 && (map.blocked(cx + kDx[k], cy) || map.blocked(cx, cy + kDy[k]))) continue;
      const double step = (k >= 4 ? kSqrt2 : 1.0) * cell;
      const double extra = map.close_to_obstacle(nx, ny) ? q.close_cost : map.near_obstacle(nx, ny) ? q.near_cost : 0.0;
      const double next = cost_here + step * (1.0 + extra);
      const size_t n = id(nx, ny);
      if (reached_cells.improve(nx, ny, next, static_cast<int32_t>(current))) {
        const double h = heuristic(nx, ny);
        open.push({next + h, n, h});
      }
    }
  }
  if (reached == cells) return {};
  std::vector<Eigen::Vector2d> path;
  for (int64_t c = static_cast<int64_t>(reached); c >= 0;
       c = reached_cells.parent(static_cast<int>(c % w), static_cast<int>(c / w))) {
    path.push_back(map.centre_of(static_cast<int>(c % w), static_cast<int>(c / w)));
  }
  if (start != given_start) path.push_back(q.start_m);
  std::reverse(path.begin(), path.end());
  return path;
}

Eigen::Vector2d carrot_on_path(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& position_m,
                               double lookahead_m, size_t* from_index) {
  if (path.empty()) return position_m;
  // The nearest path point, looking a little way on from the last one (the
  // robot moves forward along the path; a full search could jump back).
  size_t best = std::min(*from_index, path.size() - 1);
  double best_d = (path[best] - position_m).norm();
  double walked = 0.0;
  for (size_t i = best + 1; i < path.size() && walked < 3.0 * lookahead_m + 5.0; ++i) {
    walked += (path[i] - path[i - 1]).norm();
    const double d = (path[i] - position_m).norm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  *from_index = best;
  double left = lookahead_m;
  for (size_t i = best + 1; i < path.size(); ++i) {
    const double step = (path[i] - path[i - 1]).norm();
    if (step >= left) return path[i - 1] + (path[i] - path[i - 1]) * (left / step);
    left -= step;
  }
  return path.back();
}

namespace {

// 2 blocked, 1 close to an obstacle, 0 neither.
int clearance_level(const ObstacleMap& map, const Eigen::Vector2d& point_m) {
  const Eigen::Vector2i cell = map.cell_of(point_m);
  if (map.blocked(cell.x(), cell.y())) return 2;
  return map.close_to_obstacle(cell.x(), cell.y()) ? 1 : 0;
}

// The highest clearance_level along the segment, sampled every half cell.
int segment_level(const ObstacleMap& map, const Eigen::Vector2d& from_m, const Eigen::Vector2d& to_m) {
  const double length_m = (to_m - from_m).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length_m / (0.5 * map.cell_m()))));
  int level = 0;
  for (int k = 1; k <= steps && level < 2; ++k) {
    level = std::max(level, clearance_level(map, from_m + (to_m - from_m) * (static_cast<double>(k) / steps)));
  }
  return level;
}

// Visits the path every half cell from path index `from` on, up to lookahead_m
// along it, with the highest clearance_level met so far (from start_level on).
template <typename Visit>
void sample_path(const ObstacleMap& map, const std::vector<Eigen::Vector2d>& path, size_t from, double lookahead_m,
                 int start_level, Visit visit) {
  const double step_m = 0.5 * map.cell_m();
  int level = start_level;
  double left_m = lookahead_m;
  for (size_t i = from + 1; i < path.size() && left_m > 0.0; ++i) {
    const Eigen::Vector2d a = path[i - 1];
    const double length_m = (path[i] - a).norm();
    const double span_m = std::min(length_m, left_m);
    for (double d = step_m; d <= span_m + 1e-9; d += step_m) {
      const Eigen::Vector2d point = a + (path[i] - a) * (d / std::max(length_m, 1e-9));
      level = std::max(level, clearance_level(map, point));
      visit(point, level);
    }
    left_m -= length_m;
  }
}

}  // namespace

Eigen::Vector2d carrot_in_sight(const ObstacleMap& map, const std::vector<Eigen::Vector2d>& path,
                                const Eigen::Vector2d& position_m, const Eigen::Vector2d& far_m, double lookahead_m,
                                size_t from_index) {
  if (path.size() < 2) return far_m;
  const int start_level = clearance_level(map, position_m);
  // The far point first (it may lie between samples), against the highest
  // level the path meets up to it: in the open nothing more is needed.
  size_t count = 0;
  int path_level = start_level;
  sample_path(map, path, from_index, lookahead_m, start_level, [&](const Eigen::Vector2d&, int level) {
    ++count;
    path_level = level;
  });
  if (count == 0 || segment_level(map, position_m, far_m) <= path_level) return far_m;
  // Then nearer samples, but none nearer than half the look-ahead: the
  // heading to so near a point swings with every step.
  std::vector<Eigen::Vector2d> samples;
  std::vector<int> allowed;
  samples.reserve(count);
  allowed.reserve(count);
  sample_path(map, path, from_index, lookahead_m, start_level, [&](const Eigen::Vector2d& point, int level) {
    samples.push_back(point);
    allowed.push_back(level);
  });
  const size_t nearest = std::min(samples.size() - 1, static_cast<size_t>(0.5 * lookahead_m / (0.5 * map.cell_m())));
  for (size_t k = samples.size(); k-- > nearest + 1;) {
    if (segment_level(map, position_m, samples[k]) <= allowed[k]) return samples[k];
  }
  return samples[nearest];
}

bool path_blocked_ahead(const ObstacleMap& map, const std::vector<Eigen::Vector2d>& path, size_t from, double reach_m) {
  double walked = 0.0;
  for (size_t i = from; i < path.size() && walked <= reach_m; ++i) {
    if (i > from) walked += (path[i] - path[i - 1]).norm();
    const Eigen::Vector2i cell = map.cell_of(path[i]);
    if (i > 0 && map.blocked(cell.x(), cell.y())) return true;
  }
  return false;
}

}  // namespace fleet::agent
