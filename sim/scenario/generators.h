// Pure generators expanded at parse time: they turn a few parameters and a
// seed into boxes or moving obstacles. Bad parameters throw
// std::invalid_argument; a placement that cannot be met (keep-out zones too
// large for the region) throws std::runtime_error. The parser adds file and line.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "sim/scenario/scenario.h"

namespace fleet::sim {

// The largest count one generator may produce (the parser caps totals too).
inline constexpr int kMaxGeneratedBoxes = 100000;
inline constexpr int kMaxGeneratedMoving = 10000;

struct Region2 {
  Eigen::Vector2d min_m{Eigen::Vector2d::Zero()};
  Eigen::Vector2d max_m{Eigen::Vector2d::Zero()};
};

// Points no generated footprint may come closer to than `radius_m` (robot
// starts and goals). A footprint containing a point is always too close.
struct KeepOut {
  std::vector<Eigen::Vector2d> points_m;
  double radius_m{0.0};
};

struct RandomBoxesParams {
  int count{0};
  Region2 region;                 // box centres are drawn uniformly here
  double half_extent_min_m{0.5};  // half-extents drawn uniformly in [min, max]
  double half_extent_max_m{0.5};
  bool cubes{true};                  // one draw for x, y, z; otherwise one each
  bool random_yaw{false};            // yaw uniform in [-pi, pi); otherwise 0
  std::optional<double> center_z_m;  // default: resting on the floor (z = half z)
  uint64_t seed{1};
};
// Boxes may overlap each other (as in the thesis); a draw too close to a
// keep-out point is drawn again, up to 1000 tries per box.
std::vector<BoxSpec> random_boxes(const RandomBoxesParams& params, const KeepOut& keep_out);

struct WallOfCubesParams {
  Eigen::Vector2d from_m{Eigen::Vector2d::Zero()};
  Eigen::Vector2d to_m{Eigen::Vector2d::Zero()};
  int count{1};  // cube i at from + i / (count - 1) * (to - from)
  double half_extent_m{0.5};
  std::optional<double> center_z_m;  // default: resting on the floor
};
std::vector<BoxSpec> wall_of_cubes(const WallOfCubesParams& params);

// The thesis' random cubes (appendix InitNx): for i < count, four cubes at
// (r, r), (-r, r), (r, -r), (-r, -r) in that order, every r a fresh
// rand() % coordinate_limit; a seeded generator replaces rand().
struct QuadrantCubesParams {
  int count_per_quadrant{30};
  int coordinate_limit{90};
  double half_extent_m{3.0};
  double center_z_m{0.0};  // the thesis puts their centres on the floor plane
  uint64_t seed{1};
};
std::vector<BoxSpec> quadrant_cubes(const QuadrantCubesParams& params, const KeepOut& keep_out);

enum class CrowdMotion { kRandomWalk, kBackAndForth };
enum class CrowdAxis { kX, kY };

// Many moving obstacles in a region. Random walkers start at a random point
// (their single waypoint). Back-and-forth ones each get a lane across the
// region along `axis` at a random offset and start at a random point of it,
// heading a random way; they are emitted as 3-point loops (start, far end,
// near end), which is the same motion begun mid-lane.
struct CrowdParams {
  int count{0};
  Region2 region;
  CrowdMotion motion{CrowdMotion::kRandomWalk};
  CrowdAxis axis{CrowdAxis::kY};
  double speed_min_mps{1.0};
  double speed_max_mps{1.0};
  double half_extent_min_m{0.5};  // x and y (square obstacles)
  double half_extent_max_m{0.5};
  double half_height_m{1.0};
  uint64_t seed{1};
};
// Starts do not overlap each other nor come within the keep-out radius of a
// keep-out point; up to 1000 tries per obstacle.
std::vector<MovingObstacleSpec> crowd(const CrowdParams& params, const KeepOut& keep_out);

}  // namespace fleet::sim
