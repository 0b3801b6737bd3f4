#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "sim/scenario/footprint.h"
#include "sim/scenario/generators.h"
#include "sim/scenario/seeded_random.h"

namespace fleet::sim {
namespace {

RandomBoxesParams some_boxes(uint64_t seed) {
  RandomBoxesParams p;
  p.count = 200;
  p.region = {{-20.0, -10.0}, {30.0, 10.0}};
  p.half_extent_min_m = 0.5;
  p.half_extent_max_m = 1.5;
  p.seed = seed;
  return p;
}

bool same_boxes(const std::vector<BoxSpec>& a, const std::vector<BoxSpec>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].center_m != b[i].center_m || a[i].half_extents_m != b[i].half_extents_m ||
        a[i].yaw_rad != b[i].yaw_rad) {
      return false;
    }
  }
  return true;
}

TEST(ScenarioGenerators, RandomBoxesCountRegionSizesAndFloorRest) {
  const std::vector<BoxSpec> boxes = random_boxes(some_boxes(7), {});
  ASSERT_EQ(boxes.size(), 200u);
  for (const BoxSpec& b : boxes) {
    EXPECT_GE(b.center_m.x(), -20.0);
    EXPECT_LT(b.center_m.x(), 30.0);
    EXPECT_GE(b.center_m.y(), -10.0);
    EXPECT_LT(b.center_m.y(), 10.0);
    EXPECT_GE(b.half_extents_m.x(), 0.5);
    EXPECT_LE(b.half_extents_m.x(), 1.5);
    EXPECT_EQ(b.half_extents_m.x(), b.half_extents_m.y());  // cubes by default
    EXPECT_EQ(b.half_extents_m.x(), b.half_extents_m.z());
    EXPECT_DOUBLE_EQ(b.center_m.z(), b.half_extents_m.z());
    EXPECT_EQ(b.yaw_rad, 0.0);
  }
}

TEST(ScenarioGenerators, RandomBoxesDeterministicForASeedDifferentForAnother) {
  EXPECT_TRUE(same_boxes(random_boxes(some_boxes(7), {}), random_boxes(some_boxes(7), {})));
  EXPECT_FALSE(same_boxes(random_boxes(some_boxes(7), {}), random_boxes(some_boxes(8), {})));
}

TEST(ScenarioGenerators, RandomBoxesStayOutOfKeepOutZones) {
  KeepOut keep_out;
  keep_out.points_m = {{0.0, 0.0}, {10.0, 5.0}, {-15.0, -5.0}};
  keep_out.radius_m = 4.0;
  RandomBoxesParams p = some_boxes(3);
  p.count = 500;
  p.random_yaw = true;
  p.cubes = false;
  const std::vector<BoxSpec> boxes = random_boxes(p, keep_out);
  ASSERT_EQ(boxes.size(), 500u);
  bool some_rotated = false;
  for (const BoxSpec& b : boxes) {
    for (const Eigen::Vector2d& point : keep_out.points_m) {
      EXPECT_GE(signed_distance(box_footprint(b), point), 4.0);
    }
    some_rotated = some_rotated || b.yaw_rad != 0.0;
  }
  EXPECT_TRUE(some_rotated);
}

TEST(ScenarioGenerators, RandomBoxesThatCannotAvoidTheKeepOutThrow) {
  KeepOut keep_out;
  keep_out.points_m = {{0.0, 0.0}};
  keep_out.radius_m = 100.0;
  EXPECT_THROW(random_boxes(some_boxes(1), keep_out), std::runtime_error);
}

TEST(ScenarioGenerators, RandomBoxesRejectBadParameters) {
  RandomBoxesParams p = some_boxes(1);
  p.count = kMaxGeneratedBoxes + 1;
  EXPECT_THROW(random_boxes(p, {}), std::invalid_argument);
  p = some_boxes(1);
  p.region.max_m.x() = p.region.min_m.x();
  EXPECT_THROW(random_boxes(p, {}), std::invalid_argument);
  p = some_boxes(1);
  p.half_extent_min_m = 2.0;  // above max
  EXPECT_THROW(random_boxes(p, {}), std::invalid_argument);
  p = some_boxes(1);
  p.half_extent_min_m = -1.0;
  EXPECT_THROW(random_boxes(p, {}), std::invalid_argument);
}

TEST(ScenarioGenerators, WallOfCubesFollowsTheThesisFormula) {
  WallOfCubesParams p;
  p.from_m = {-120.0, 120.0};
  p.to_m = {120.0, 120.0};
  p.count = 30;
  p.half_extent_m = 4.0;
  const std::vector<BoxSpec> boxes = wall_of_cubes(p);
  ASSERT_EQ(boxes.size(), 30u);
  for (int i = 0; i < 30; ++i) {
    const BoxSpec& b = boxes[static_cast<size_t>(i)];
    EXPECT_NEAR(b.center_m.x(), (i / 29.0) * 240.0 - 120.0, 1e-9);
    EXPECT_DOUBLE_EQ(b.center_m.y(), 120.0);
    EXPECT_DOUBLE_EQ(b.center_m.z(), 4.0);  // default: resting on the floor
    EXPECT_EQ(b.half_extents_m, Eigen::Vector3d::Constant(4.0));
  }
  p.count = 1;
  EXPECT_EQ(wall_of_cubes(p).front().center_m.head<2>(), p.from_m);
  p.count = 0;
  EXPECT_THROW(wall_of_cubes(p), std::invalid_argument);
}

TEST(ScenarioGenerators, QuadrantCubesSignsAndIntegerCoordinates) {
  QuadrantCubesParams p;
  p.seed = 11;
  const std::vector<BoxSpec> boxes = quadrant_cubes(p, {});
  ASSERT_EQ(boxes.size(), 120u);
  const int signs[4][2] = {{1, 1}, {-1, 1}, {1, -1}, {-1, -1}};
  std::set<std::pair<double, double>> distinct;
  for (size_t i = 0; i < boxes.size(); ++i) {
    const BoxSpec& b = boxes[i];
    for (int axis = 0; axis < 2; ++axis) {
      const double v = b.center_m[axis];
      EXPECT_EQ(v, std::floor(v));
      EXPECT_LE(std::abs(v), 89.0);
      EXPECT_TRUE(v == 0.0 || (v > 0) == (signs[i % 4][axis] > 0)) << "cube " << i;
    }
    EXPECT_EQ(b.center_m.z(), 0.0);
    EXPECT_EQ(b.half_extents_m, Eigen::Vector3d::Constant(3.0));
    distinct.insert({b.center_m.x(), b.center_m.y()});
  }
  EXPECT_GT(distinct.size(), 100u);  // random, not a pattern
  QuadrantCubesParams other = p;
  other.seed = 12;
  EXPECT_TRUE(same_boxes(quadrant_cubes(p, {}), quadrant_cubes(p, {})));
  EXPECT_FALSE(same_boxes(quadrant_cubes(p, {}), quadrant_cubes(other, {})));
}

TEST(ScenarioGenerators, QuadrantCubesKeepOut) {
  QuadrantCubesParams p;
  KeepOut keep_out;
  keep_out.points_m = {{40.0, 40.0}, {-40.0, -40.0}};
  keep_out.radius_m = 10.0;
  for (const BoxSpec& b : quadrant_cubes(p, keep_out)) {
    for (const Eigen::Vector2d& point : keep_out.points_m) {
      EXPECT_GE(signed_distance(box_footprint(b), point), 10.0);
    }
  }
}

CrowdParams some_crowd(CrowdMotion motion, uint64_t seed) {
  CrowdParams p;
  p.count = 40;
  p.region = {{-20.0, -9.0}, {20.0, 9.0}};
  p.motion = motion;
  p.speed_min_mps = 0.5;
  p.speed_max_mps = 1.5;
  p.half_extent_min_m = 0.4;
  p.half_extent_max_m = 0.7;
  p.seed = seed;
  return p;
}

TEST(ScenarioGenerators, CrowdOfRandomWalkersInsideTheRegionNotOverlapping) {
  KeepOut keep_out;
  keep_out.points_m = {{0.0, 0.0}};
  keep_out.radius_m = 3.0;
  const std::vector<MovingObstacleSpec> crowd_specs =
      crowd(some_crowd(CrowdMotion::kRandomWalk, 5), keep_out);
  ASSERT_EQ(crowd_specs.size(), 40u);
  std::vector<Footprint> starts;
  std::set<uint64_t> seeds;
  for (const MovingObstacleSpec& m : crowd_specs) {
    EXPECT_EQ(m.pattern, MovingPattern::kRandomWalk);
    ASSERT_EQ(m.waypoints_m.size(), 1u);
    const Eigen::Vector2d s = m.waypoints_m[0];
    const double h = m.half_extents_m.x();
    EXPECT_GE(s.x() - h, -20.0);
    EXPECT_LE(s.x() + h, 20.0);
    EXPECT_GE(s.y() - h, -9.0);
    EXPECT_LE(s.y() + h, 9.0);
    EXPECT_GE(m.speed_mps, 0.5);
    EXPECT_LE(m.speed_mps, 1.5);
    EXPECT_GE(signed_distance(moving_footprint(m, s), {0.0, 0.0}), 3.0);
    for (const Footprint& other : starts)
      EXPECT_FALSE(rectangles_overlap(moving_footprint(m, s), other));
    starts.push_back(moving_footprint(m, s));
    seeds.insert(m.seed);
  }
  EXPECT_EQ(seeds.size(), 40u);
  EXPECT_EQ(crowd(some_crowd(CrowdMotion::kRandomWalk, 5), keep_out)[17].waypoints_m,
            crowd_specs[17].waypoints_m);
  EXPECT_NE(crowd(some_crowd(CrowdMotion::kRandomWalk, 6), keep_out)[17].waypoints_m,
            crowd_specs[17].waypoints_m);
}

TEST(ScenarioGenerators, CrowdBackAndForthLanesCrossTheRegion) {
  const std::vector<MovingObstacleSpec> lanes =
      crowd(some_crowd(CrowdMotion::kBackAndForth, 2), {});
  ASSERT_EQ(lanes.size(), 40u);
  for (const MovingObstacleSpec& m : lanes) {
    ASSERT_EQ(m.pattern, MovingPattern::kLoop);
    ASSERT_EQ(m.waypoints_m.size(), 3u);
    const double h = m.half_extents_m.x();
    const Eigen::Vector2d start = m.waypoints_m[0];
    const Eigen::Vector2d far_end = m.waypoints_m[1];
    const Eigen::Vector2d near_end = m.waypoints_m[2];
    // One lane at a fixed x, spanning the region's y extent, the start on it.
    EXPECT_EQ(far_end.x(), start.x());
    EXPECT_EQ(near_end.x(), start.x());
    EXPECT_NEAR(std::abs(far_end.y() - near_end.y()), 18.0 - 2.0 * h, 1e-9);
    EXPECT_LE(std::min(far_end.y(), near_end.y()), start.y());
    EXPECT_GE(std::max(far_end.y(), near_end.y()), start.y());
  }
}

TEST(ScenarioGenerators, CrowdRejectsARegionTooSmall) {
  CrowdParams p = some_crowd(CrowdMotion::kRandomWalk, 1);
  p.region = {{0.0, 0.0}, {1.0, 1.0}};
  EXPECT_THROW(crowd(p, {}), std::invalid_argument);
}

TEST(ScenarioGenerators, DerivedSeedsDifferPerSaltAndSeed) {
  EXPECT_NE(derive_seed(1, 0), derive_seed(1, 1));
  EXPECT_NE(derive_seed(1, 0), derive_seed(2, 0));
  EXPECT_EQ(derive_seed(9, 4), derive_seed(9, 4));
  EXPECT_NE(derive_seed(0, 0), 0u);
}

TEST(ScenarioGenerators, SeededRandomRanges) {
  SeededRandom random(3);
  for (int i = 0; i < 1000; ++i) {
    const double u = random.uniform(-2.0, 5.0);
    EXPECT_GE(u, -2.0);
    EXPECT_LT(u, 5.0);
    const int64_t k = random.below(90);
    EXPECT_GE(k, 0);
    EXPECT_LT(k, 90);
  }
  EXPECT_EQ(random.uniform(4.0, 4.0), 4.0);
  EXPECT_EQ(random.below(1), 0);
}

}  // namespace
}  // namespace fleet::sim
