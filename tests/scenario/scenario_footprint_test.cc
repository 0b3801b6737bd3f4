#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/scenario/footprint.h"

namespace fleet::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

Footprint square(double x, double y, double half, double yaw = 0.0) {
  return {{{x, y}, {half, half}, yaw}, 0.0, 2.0};
}

TEST(ScenarioFootprint, SignedDistanceOutsideInsideAndOnTheFace) {
  const Footprint f = square(0.0, 0.0, 1.0);
  EXPECT_NEAR(signed_distance(f, {3.0, 0.0}), 2.0, 1e-12);
  EXPECT_NEAR(signed_distance(f, {2.0, 2.0}), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(signed_distance(f, {0.5, 0.0}), -0.5, 1e-12);
  EXPECT_NEAR(signed_distance(f, {1.0, 0.3}), 0.0, 1e-12);
}

TEST(ScenarioFootprint, RotatedRectangleDistance) {
  // A 45 degree square: its corner points along +x at sqrt(2).
  const Footprint f = square(0.0, 0.0, 1.0, kPi / 4);
  EXPECT_NEAR(signed_distance(f, {std::sqrt(2.0) + 1.0, 0.0}), 1.0, 1e-9);
}

TEST(ScenarioFootprint, OverlapTouchAndSeparation) {
  EXPECT_TRUE(rectangles_overlap(square(0, 0, 1), square(1.5, 0, 1)));
  EXPECT_FALSE(rectangles_overlap(square(0, 0, 1), square(2.0, 0, 1)));  // touching faces
  EXPECT_FALSE(rectangles_overlap(square(0, 0, 1), square(2.5, 0, 1)));
  // Axis-aligned bounds would overlap; the rotated square's corner does not reach.
  EXPECT_FALSE(rectangles_overlap(square(0, 0, 1), square(2.3, 2.3, 1, kPi / 4)));
  EXPECT_TRUE(rectangles_overlap(square(0, 0, 1), square(2.3, 0, 1, kPi / 4)));
}

TEST(ScenarioFootprint, HeightBands) {
  Footprint low = square(0, 0, 1);
  Footprint high = square(0, 0, 1);
  high.z_min_m = 2.0;
  high.z_max_m = 4.0;
  EXPECT_FALSE(heights_overlap(low, high));
  high.z_min_m = 1.5;
  EXPECT_TRUE(heights_overlap(low, high));
}

TEST(ScenarioFootprint, BoxFootprintUsesCentreHeight) {
  BoxSpec buried;
  buried.center_m = {0.0, 0.0, -5.0};
  buried.half_extents_m = {1.0, 1.0, 1.0};
  const Footprint f = box_footprint(buried);
  EXPECT_DOUBLE_EQ(f.z_min_m, -6.0);
  EXPECT_DOUBLE_EQ(f.z_max_m, -4.0);
}

TEST(ScenarioFootprint, GridFindsNeighboursOnceAndSkipsFarOnes) {
  FootprintGrid grid(2.0);
  const int near_id = grid.insert(bounds(square(0, 0, 3)));  // spans several cells
  const int far_id = grid.insert(bounds(square(50, 50, 1)));
  const int huge_id =
      grid.insert({{-1e5, -1e5}, {1e5, 1e5}});  // too many cells: always a candidate
  std::vector<int> hits = grid.query({{-1.0, -1.0}, {1.0, 1.0}});
  std::sort(hits.begin(), hits.end());
  EXPECT_EQ(hits, (std::vector<int>{near_id, huge_id}));
  hits = grid.query({{49.0, 49.0}, {51.0, 51.0}});
  std::sort(hits.begin(), hits.end());
  EXPECT_EQ(hits, (std::vector<int>{far_id, huge_id}));
}

TEST(ScenarioFootprint, GridRejectsBadCellSize) {
  EXPECT_THROW(FootprintGrid(0.0), std::invalid_argument);
  EXPECT_THROW(FootprintGrid(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace fleet::sim
