#include "sim/world/body_grid.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace fleet::sim {
namespace {

TEST(BodyGrid, EqualsBruteForceOverRandomScenes) {
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> pos(-50.0, 50.0);
  std::uniform_real_distribution<double> size(0.3, 6.0);
  std::uniform_real_distribution<double> yaw(-3.14, 3.14);
  for (int scene = 0; scene < 20; ++scene) {
    std::vector<OrientedRect> statics;
    std::vector<OrientedRect> dynamics;
    std::vector<int> owners;
    for (int i = 0; i < 40; ++i) statics.push_back({{pos(random), pos(random)}, {size(random), size(random)}, yaw(random)});
    for (int i = 0; i < 30; ++i) {
      dynamics.push_back({{pos(random), pos(random)}, {1.0, 1.0}, yaw(random)});
      owners.push_back(i);
    }
    BodyGrid dut({-60.0, -60.0}, 4.0);
    dut.set_static(statics);
    dut.set_dynamic(dynamics, owners);
    for (int self = 0; self < 30; ++self) {
      double expected = std::numeric_limits<double>::infinity();
      for (const auto& r : statics) expected = std::min(expected, rect_distance_m(dynamics[self], r));
      for (int j = 0; j < 30; ++j) {
        if (j != self) expected = std::min(expected, rect_distance_m(dynamics[self], dynamics[j]));
      }
      ASSERT_DOUBLE_EQ(dut.clearance_m(dynamics[self], self), expected) << "scene " << scene << " robot " << self;
    }
  }
}

// Brute force over everything: what every clearance query must equal.
double brute_clearance(const std::vector<OrientedRect>& statics, const std::vector<OrientedRect>& dynamics,
                       size_t self) {
  double expected = std::numeric_limits<double>::infinity();
  for (const auto& r : statics) expected = std::min(expected, rect_distance_m(dynamics[self], r));
  for (size_t j = 0; j < dynamics.size(); ++j) {
    if (j != self) expected = std::min(expected, rect_distance_m(dynamics[self], dynamics[j]));
  }
  return expected;
}

TEST(BodyGrid, MegametreArenaEqualsBruteForceAndHoldsOnlyOccupiedCells) {
  // A 10^6 m arena: its four walls, a cluster of boxes in the middle and
  // robots both among them and hundreds of kilometres away.
  const double half = 5e5;
  std::vector<OrientedRect> statics{{{0.0, half - 0.5}, {half, 0.5}, 0.0},
                                    {{0.0, -half + 0.5}, {half, 0.5}, 0.0},
                                    {{half - 0.5, 0.0}, {0.5, half}, 0.0},
                                    {{-half + 0.5, 0.0}, {0.5, half}, 0.0}};
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> near(-90.0, 90.0);
  std::uniform_real_distribution<double> far(-half + 5.0, half - 5.0);
  std::uniform_real_distribution<double> yaw(-3.14, 3.14);
  for (int i = 0; i < 120; ++i) statics.push_back({{near(random), near(random)}, {3.0, 3.0}, yaw(random)});
  std::vector<OrientedRect> dynamics;
  std::vector<int> owners;
  for (int i = 0; i < 20; ++i) {
    const bool away = i % 2 == 1;
    dynamics.push_back({{away ? far(random) : near(random), away ? far(random) : near(random)}, {1.0, 1.0}, yaw(random)});
    owners.push_back(i);
  }
  dynamics.push_back({{half - 3.0, 0.0}, {1.0, 1.0}, 0.0});  // beside a wall, far from the rest
  owners.push_back(20);
  BodyGrid dut({-half - 20.0, -half - 20.0}, 4.0);
  dut.set_static(statics);
  dut.set_dynamic(dynamics, owners);
  EXPECT_LT(dut.filed_cells(), 2000);  // a dense grid would hold 6.25e10 cells
  for (size_t self = 0; self < dynamics.size(); ++self) {
    ASSERT_DOUBLE_EQ(dut.clearance_m(dynamics[self], static_cast<int>(self)), brute_clearance(statics, dynamics, self))
        << "robot " << self;
  }
  EXPECT_NEAR(dut.clearance_m(dynamics.back(), 20), 1.0, 1e-9);  // its face at half - 2, the east wall's at half - 1
  // Candidates: the boxes near a ray in the middle, the wall beside the last robot, nothing far out.
  std::vector<int> near_statics;
  std::vector<int> near_dynamics;
  dut.candidates({half - 10.0, -5.0}, {half - 0.5, 5.0}, near_statics, near_dynamics);
  EXPECT_EQ(near_statics, std::vector<int>{2});
  EXPECT_EQ(near_dynamics, std::vector<int>{20});
  dut.candidates({1e5, 1e5}, {1e5 + 10.0, 1e5 + 10.0}, near_statics, near_dynamics);
  EXPECT_TRUE(near_statics.empty());
}

TEST(BodyGrid, QueriesWithTheirOwnScratchAgree) {
  std::mt19937_64 random(9);
  std::uniform_real_distribution<double> pos(-40.0, 40.0);
  std::vector<OrientedRect> statics;
  std::vector<OrientedRect> dynamics;
  std::vector<int> owners;
  for (int i = 0; i < 30; ++i) statics.push_back({{pos(random), pos(random)}, {2.0, 1.0}, 0.3});
  for (int i = 0; i < 30; ++i) {
    dynamics.push_back({{pos(random), pos(random)}, {1.0, 1.0}, 0.0});
    owners.push_back(i);
  }
  BodyGrid dut({-60.0, -60.0}, 4.0);
  dut.set_static(statics);
  dut.set_dynamic(dynamics, owners);
  BodyGrid::Scratch a;
  BodyGrid::Scratch b;
  std::vector<int> s1, d1, s2, d2;
  for (int self = 0; self < 30; ++self) {
    EXPECT_EQ(dut.clearance_m(dynamics[static_cast<size_t>(self)], self, a), dut.clearance_m(dynamics[static_cast<size_t>(self)], self));
    const Eigen::Vector2d c = dynamics[static_cast<size_t>(self)].center_m;
    dut.candidates(c - Eigen::Vector2d(6.0, 6.0), c + Eigen::Vector2d(6.0, 6.0), s1, d1, b);
    dut.candidates(c - Eigen::Vector2d(6.0, 6.0), c + Eigen::Vector2d(6.0, 6.0), s2, d2);
    EXPECT_EQ(s1, s2);
    EXPECT_EQ(d1, d2);
  }
}

TEST(BodyGrid, RefilingForgetsWhereBodiesWere) {
  BodyGrid dut({-10.0, -10.0}, 4.0);
  dut.set_static({});
  std::vector<int> statics;
  std::vector<int> dynamics;
  for (int step = 0; step < 100; ++step) {
    // One body walking 1 km east: only its current cells are held.
    dut.set_dynamic({{{10.0 * step, 0.0}, {1.0, 1.0}, 0.0}}, {0});
    EXPECT_LE(dut.filed_cells(), 4);
    dut.candidates({10.0 * step - 1.0, -1.0}, {10.0 * step + 1.0, 1.0}, statics, dynamics);
    EXPECT_EQ(dynamics, std::vector<int>{0});
    dut.candidates({10.0 * step - 30.0, -1.0}, {10.0 * step - 20.0, 1.0}, statics, dynamics);
    EXPECT_TRUE(dynamics.empty());
  }
}

// The nearest body a segment meets, walking the grid as the world's rays do
// (stopping once the nearest hit is nearer than the cells ahead), and by
// brute force over every body; both with the same exact test.
struct Nearest {
  double distance_m{std::numeric_limits<double>::infinity()};
  int offered{0};
};

Nearest nearest_by_walk(const BodyGrid& grid, const std::vector<OrientedRect>& statics,
                        const std::vector<OrientedRect>& dynamics, const Eigen::Vector2d& from,
                        const Eigen::Vector2d& direction, double length_m, BodyGrid::Scratch& scratch) {
  Nearest best;
  grid.along_segment(
      from, direction, length_m, scratch,
      [&](bool is_static, int i) {
        ++best.offered;
        const auto d = ray_rect_distance_m(from, direction, (is_static ? statics : dynamics)[static_cast<size_t>(i)]);
        if (d && *d <= length_m) best.distance_m = std::min(best.distance_m, *d);
      },
      [&](double ahead_m) { return best.distance_m < ahead_m; });
  return best;
}

double nearest_by_brute_force(const std::vector<OrientedRect>& statics, const std::vector<OrientedRect>& dynamics,
                              const Eigen::Vector2d& from, const Eigen::Vector2d& direction, double length_m) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto* rects : {&statics, &dynamics}) {
    for (const OrientedRect& r : *rects) {
      const auto d = ray_rect_distance_m(from, direction, r);
      if (d && *d <= length_m) best = std::min(best, *d);
    }
  }
  return best;
}

TEST(BodyGrid, AlongSegmentFindsTheNearestBodyOfBruteForce) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> pos(-50.0, 50.0);
  std::uniform_real_distribution<double> size(0.2, 5.0);
  std::uniform_real_distribution<double> yaw(-3.14, 3.14);
  std::uniform_real_distribution<double> length(0.5, 40.0);
  std::uniform_int_distribution<int> pick(0, 9);
  int hits = 0;
  for (int scene = 0; scene < 20; ++scene) {
    std::vector<OrientedRect> statics;
    std::vector<OrientedRect> dynamics;
    std::vector<int> owners;
    for (int i = 0; i < 60; ++i) {
      statics.push_back({{pos(random), pos(random)}, {size(random), size(random)}, yaw(random)});
    }
    for (int i = 0; i < 80; ++i) {
      dynamics.push_back({{pos(random), pos(random)}, {0.5, 0.3}, yaw(random)});
      owners.push_back(i);
    }
    BodyGrid dut({-60.0, -60.0}, 4.0);
    dut.set_static(statics);
    dut.set_dynamic(dynamics, owners);
    BodyGrid::Scratch scratch;
    for (int ray = 0; ray < 400; ++ray) {
      // Along the axes and the diagonals as well as anywhere; from inside the grid and from outside it.
      const int kind = pick(random);
      const double a = kind < 4 ? kind * M_PI / 2.0 : kind < 6 ? (2 * kind - 7) * M_PI / 4.0 : yaw(random);
      const Eigen::Vector2d direction(std::cos(a), std::sin(a));
      const double scale = kind == 9 ? 1.6 : 1.0;
      const Eigen::Vector2d from(scale * pos(random), scale * pos(random));
      const double reach = length(random);
      const double expected = nearest_by_brute_force(statics, dynamics, from, direction, reach);
      const Nearest walked = nearest_by_walk(dut, statics, dynamics, from, direction, reach, scratch);
      ASSERT_EQ(walked.distance_m, expected) << "scene " << scene << " ray " << ray;
      hits += std::isfinite(expected) ? 1 : 0;
    }
  }
  EXPECT_GT(hits, 2000);  // most rays meet something: the test is not vacuous
}

TEST(BodyGrid, AlongSegmentOffersOnlyWhatLiesAlongTheWay) {
  // A row of boxes 2 m apart along x; a ray along the row stops at the first.
  std::vector<OrientedRect> statics;
  for (int i = 0; i < 20; ++i) statics.push_back({{2.0 * i, 0.0}, {0.5, 0.5}, 0.0});
  std::vector<OrientedRect> dynamics{{{0.0, 30.0}, {0.5, 0.5}, 0.0}};  // far off to the side
  BodyGrid dut({-10.0, -10.0}, 4.0);
  dut.set_static(statics);
  dut.set_dynamic(dynamics, {0});
  BodyGrid::Scratch scratch;
  const Nearest first = nearest_by_walk(dut, statics, dynamics, {-3.0, 0.0}, {1.0, 0.0}, 40.0, scratch);
  EXPECT_DOUBLE_EQ(first.distance_m, 2.5);
  EXPECT_LE(first.offered, 4);  // the boxes of the first cells, not the 20 of the row
  // Across the row between two boxes: nothing, and the far body is never offered.
  const Nearest across = nearest_by_walk(dut, statics, dynamics, {1.0, -5.0}, {0.0, 1.0}, 20.0, scratch);
  EXPECT_EQ(across.distance_m, std::numeric_limits<double>::infinity());
  EXPECT_LE(across.offered, 4);
}

TEST(BodyGrid, AlongSegmentSeesOversizedWallsAndLongRays) {
  const double half = 5e5;
  const std::vector<OrientedRect> statics{{{0.0, half - 0.5}, {half, 0.5}, 0.0},
                                          {{0.0, -half + 0.5}, {half, 0.5}, 0.0},
                                          {{half - 0.5, 0.0}, {0.5, half}, 0.0},
                                          {{-half + 0.5, 0.0}, {0.5, half}, 0.0},
                                          {{10.0, 10.0}, {1.0, 1.0}, 0.0}};
  const std::vector<OrientedRect> dynamics{{{half - 3.0, 0.0}, {1.0, 1.0}, 0.0}, {{-20.0, 0.0}, {1.0, 1.0}, 0.0}};
  BodyGrid dut({-half - 20.0, -half - 20.0}, 4.0);
  dut.set_static(statics);
  dut.set_dynamic(dynamics, {0, 1});
  BodyGrid::Scratch scratch;
  // Beside the east wall (its face at half - 1), heading for it.
  const Nearest east = nearest_by_walk(dut, statics, dynamics, {half - 3.5, 5.0}, {1.0, 0.0}, 10.0, scratch);
  EXPECT_DOUBLE_EQ(east.distance_m, 2.5);
  // A ray 10^6 m long, corner to corner: its box holds more cells than the grid; the answer is brute force's.
  const Eigen::Vector2d diagonal = Eigen::Vector2d(1.0, 1.0).normalized();
  for (const Eigen::Vector2d& from : {Eigen::Vector2d(-30.0, -30.0), Eigen::Vector2d(-half + 5.0, -half + 5.0)}) {
    EXPECT_EQ(nearest_by_walk(dut, statics, dynamics, from, diagonal, 2e6, scratch).distance_m,
              nearest_by_brute_force(statics, dynamics, from, diagonal, 2e6));
  }
}

TEST(BodyGrid, NothingElseIsInfinity) {
  BodyGrid dut({-10.0, -10.0}, 4.0);
  dut.set_static({});
  dut.set_dynamic({{{0.0, 0.0}, {1.0, 1.0}, 0.0}}, {0});
  EXPECT_EQ(dut.clearance_m({{0.0, 0.0}, {1.0, 1.0}, 0.0}, 0), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace fleet::sim
