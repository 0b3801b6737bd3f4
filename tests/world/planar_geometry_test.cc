#include "sim/geometry/planar_geometry.h"

#include <cmath>

#include <gtest/gtest.h>

namespace fleet::sim {
namespace {

TEST(RectDistance, SeparatedAlongX) {
  const OrientedRect a{{0.0, 0.0}, {1.0, 1.0}, 0.0};
  const OrientedRect b{{5.0, 0.0}, {1.0, 1.0}, 0.0};
  EXPECT_NEAR(rect_distance_m(a, b), 3.0, 1e-12);
}

TEST(RectDistance, RotatedCornerTowardsFace) {
  // b rotated 45 deg: its corner points at a's face from sqrt(2) away from its centre.
  const OrientedRect a{{0.0, 0.0}, {1.0, 1.0}, 0.0};
  const OrientedRect b{{5.0, 0.0}, {1.0, 1.0}, M_PI / 4.0};
  EXPECT_NEAR(rect_distance_m(a, b), 4.0 - std::sqrt(2.0), 1e-12);
}

TEST(RectDistance, OverlapAndContainmentAreZero) {
  const OrientedRect a{{0.0, 0.0}, {1.0, 1.0}, 0.0};
  EXPECT_EQ(rect_distance_m(a, {{1.5, 0.5}, {1.0, 1.0}, 0.3}), 0.0);
  EXPECT_EQ(rect_distance_m(a, {{0.0, 0.0}, {5.0, 5.0}, 0.0}), 0.0);
}

TEST(RayRect, HitsNearFace) {
  const OrientedRect box{{10.0, 0.0}, {2.0, 3.0}, 0.0};
  const auto d = ray_rect_distance_m({0.0, 0.0}, {1.0, 0.0}, box);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(*d, 8.0, 1e-12);
  EXPECT_FALSE(ray_rect_distance_m({0.0, 0.0}, {-1.0, 0.0}, box).has_value());
  EXPECT_FALSE(ray_rect_distance_m({0.0, 0.0}, {0.0, 1.0}, box).has_value());
}

}  // namespace
}  // namespace fleet::sim
