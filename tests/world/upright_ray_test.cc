// Horizontal rays against upright boxes and capsules: every face, a yawed
// box, misses, a ray from inside, bodies under and over the ray's height,
// a capsule at its cylinder's and its caps' heights, the range limit.
#include "sim/geometry/upright_ray.h"

#include <cmath>

#include <gtest/gtest.h>

namespace fleet::sim {
namespace {

HorizontalRay ray_at(double x, double y, double z, double yaw_rad, double length_m = 10.0) {
  return {{x, y, z}, ray_direction(yaw_rad), length_m};
}

// A 2 x 4 x 2 m box centred at (5, 1, 1), not turned.
UprightBox box_ahead() { return {{5.0, 1.0, 1.0}, yaw_axis(0.0), {1.0, 2.0, 1.0}}; }

TEST(UprightRay, DirectionIsTheUnitVectorOfTheYaw) {
  for (double yaw : {0.0, 0.3, M_PI / 4.0, 1.2, M_PI / 2.0, 2.5, M_PI, -0.7, -M_PI / 2.0}) {
    const Eigen::Vector2d d = ray_direction(yaw);
    EXPECT_NEAR(d.norm(), 1.0, 1e-15) << yaw;
    EXPECT_NEAR(d.x(), std::cos(yaw), 1e-15) << yaw;
    EXPECT_NEAR(d.y(), std::sin(yaw), 1e-15) << yaw;
  }
}

TEST(UprightRay, HitsEachFaceOfABoxAtItsDistance) {
  const UprightBox box = box_ahead();  // faces at x = 4 and 6, y = -1 and 3
  EXPECT_DOUBLE_EQ(*ray_box_distance_m(ray_at(0.0, 1.0, 1.0, 0.0), box), 4.0);             // west face, heading east
  EXPECT_DOUBLE_EQ(*ray_box_distance_m(ray_at(9.0, 1.0, 1.0, M_PI), box), 3.0);            // east face
  EXPECT_NEAR(*ray_box_distance_m(ray_at(5.0, -4.0, 1.0, M_PI / 2.0), box), 3.0, 1e-15);   // south face
  EXPECT_NEAR(*ray_box_distance_m(ray_at(5.0, 8.0, 1.0, -M_PI / 2.0), box), 5.0, 1e-15);  // north face
}

TEST(UprightRay, SeesAYawedBoxByItsCorner) {
  // Turned 45 degrees, the 2 x 2 footprint reaches sqrt(2) m along x.
  const UprightBox box{{5.0, 0.0, 1.0}, yaw_axis(M_PI / 4.0), {1.0, 1.0, 1.0}};
  EXPECT_NEAR(*ray_box_distance_m(ray_at(0.0, 0.0, 0.5, 0.0), box), 5.0 - std::sqrt(2.0), 1e-12);
  // Off the corner by 0.5 m the face is 0.5 m farther: |x - 5| + |y| = sqrt(2).
  EXPECT_NEAR(*ray_box_distance_m(ray_at(0.0, 0.5, 0.5, 0.0), box), 5.5 - std::sqrt(2.0), 1e-12);
  // Turned 90 degrees, a 1 x 3 box is 3 x 1 seen from above.
  const UprightBox long_one{{5.0, 0.0, 1.0}, yaw_axis(M_PI / 2.0), {0.5, 1.5, 1.0}};
  EXPECT_NEAR(*ray_box_distance_m(ray_at(0.0, 0.0, 1.0, 0.0), long_one), 3.5, 1e-12);
  EXPECT_NEAR(*ray_box_distance_m(ray_at(5.0, -3.0, 1.0, M_PI / 2.0), long_one), 2.5, 1e-12);
}

TEST(UprightRay, MissesABoxItPassesOrPointsAwayFrom) {
  const UprightBox box = box_ahead();
  EXPECT_FALSE(ray_box_distance_m(ray_at(0.0, 1.0, 1.0, M_PI), box));        // pointing away
  EXPECT_FALSE(ray_box_distance_m(ray_at(0.0, 3.5, 1.0, 0.0), box));         // passing north of it
  EXPECT_FALSE(ray_box_distance_m(ray_at(0.0, -8.0, 1.0, M_PI / 4.0), box));  // south-east of its corner (6, -1)
  EXPECT_FALSE(ray_box_distance_m(ray_at(7.0, 1.0, 1.0, 0.0), box));         // beyond it, heading on
}

TEST(UprightRay, FromInsideABoxHitsWhereItLeaves) {
  const UprightBox box = box_ahead();
  EXPECT_DOUBLE_EQ(*ray_box_distance_m(ray_at(5.5, 1.0, 1.0, 0.0), box), 0.5);
  EXPECT_DOUBLE_EQ(*ray_box_distance_m(ray_at(5.5, 1.0, 1.0, M_PI), box), 1.5);
  EXPECT_NEAR(*ray_box_distance_m(ray_at(5.0, 1.0, 1.0, M_PI / 2.0), box), 2.0, 1e-15);
}

TEST(UprightRay, ABoxUnderOrOverTheRaysHeightIsNotHit) {
  const UprightBox box = box_ahead();  // from z = 0 to z = 2
  EXPECT_FALSE(ray_box_distance_m(ray_at(0.0, 1.0, 2.01, 0.0), box));
  EXPECT_FALSE(ray_box_distance_m(ray_at(0.0, 1.0, -0.01, 0.0), box));
  const UprightBox lifted{{5.0, 1.0, 3.0}, yaw_axis(0.0), {1.0, 2.0, 0.5}};  // from z = 2.5 to 3.5
  EXPECT_FALSE(ray_box_distance_m(ray_at(0.0, 1.0, 1.0, 0.0), lifted));
  // In the plane of the top or the bottom face the box is seen (as ODE does).
  EXPECT_DOUBLE_EQ(*ray_box_distance_m(ray_at(0.0, 1.0, 2.0, 0.0), box), 4.0);
  EXPECT_DOUBLE_EQ(*ray_box_distance_m(ray_at(0.0, 1.0, 0.0, 0.0), box), 4.0);
}

TEST(UprightRay, TheRangeLimitIsInclusive) {
  const UprightBox box = box_ahead();
  EXPECT_DOUBLE_EQ(*ray_box_distance_m(ray_at(0.0, 1.0, 1.0, 0.0, 4.0), box), 4.0);
  EXPECT_FALSE(ray_box_distance_m(ray_at(0.0, 1.0, 1.0, 0.0, 3.999), box));
  // From inside, the way out counts against the limit too.
  EXPECT_FALSE(ray_box_distance_m(ray_at(4.5, 1.0, 1.0, 0.0, 1.0), box));
}

// A pedestrian: radius 0.3 m, 1.8 m tall, standing on the floor (cap centres at 0.3 and 1.5 m).
UprightCapsule walker_at(double x, double y) { return {{x, y, 0.9}, 0.3, 0.6}; }

TEST(UprightRay, SeesACapsulesCylinderAtItsRadius) {
  const UprightCapsule walker = walker_at(5.0, 0.0);
  for (double z : {0.3, 0.5, 0.9, 1.5}) {
    EXPECT_NEAR(*ray_capsule_distance_m(ray_at(0.0, 0.0, z, 0.0), walker), 4.7, 1e-12) << z;
  }
  // Off its axis by 0.2 m: the chord's near end.
  EXPECT_NEAR(*ray_capsule_distance_m(ray_at(0.0, 0.2, 0.9, 0.0), walker), 5.0 - std::sqrt(0.09 - 0.04), 1e-12);
  EXPECT_FALSE(ray_capsule_distance_m(ray_at(0.0, 0.31, 0.9, 0.0), walker));
  EXPECT_FALSE(ray_capsule_distance_m(ray_at(0.0, 0.0, 0.9, M_PI), walker));
}

TEST(UprightRay, ACapsulesSectionShrinksInItsCaps) {
  const UprightCapsule walker = walker_at(5.0, 0.0);
  // 0.2 m above the top cap's centre the section's radius is sqrt(0.3^2 - 0.2^2).
  const double r_top = std::sqrt(0.09 - 0.04);
  EXPECT_NEAR(*ray_capsule_distance_m(ray_at(0.0, 0.0, 1.7, 0.0), walker), 5.0 - r_top, 1e-12);
  // 0.1 m below the bottom cap's centre: sqrt(0.3^2 - 0.1^2).
  EXPECT_NEAR(*ray_capsule_distance_m(ray_at(0.0, 0.0, 0.2, 0.0), walker), 5.0 - std::sqrt(0.08), 1e-12);
  // Off the axis by more than the section's radius, it misses.
  EXPECT_FALSE(ray_capsule_distance_m(ray_at(0.0, r_top + 0.01, 1.7, 0.0), walker));
  // Over its head and under its feet, nothing.
  EXPECT_FALSE(ray_capsule_distance_m(ray_at(0.0, 0.0, 1.81, 0.0), walker));
  EXPECT_FALSE(ray_capsule_distance_m(ray_at(0.0, 0.0, -0.01, 0.0), walker));
}

TEST(UprightRay, SeesACapFromBesideItsAxisAboveTheCylinder) {
  // The origin is inside the infinite cylinder but outside the capsule, in
  // the corner above the cylinder beside the top cap: only the cap is hit.
  const UprightCapsule walker = walker_at(0.0, 0.0);
  const double r_section = std::sqrt(0.09 - 0.0625);  // 0.25 m above the top cap's centre
  EXPECT_NEAR(*ray_capsule_distance_m(ray_at(0.25, 0.0, 1.75, M_PI), walker), 0.25 - r_section, 1e-12);
  EXPECT_FALSE(ray_capsule_distance_m(ray_at(0.25, 0.0, 1.75, 0.0), walker));
}

TEST(UprightRay, FromInsideACapsuleHitsWhereItLeaves) {
  const UprightCapsule walker = walker_at(0.0, 0.0);
  EXPECT_NEAR(*ray_capsule_distance_m(ray_at(0.1, 0.0, 0.9, 0.0), walker), 0.2, 1e-12);
  EXPECT_NEAR(*ray_capsule_distance_m(ray_at(0.1, 0.0, 0.9, M_PI), walker), 0.4, 1e-12);
  // Inside a cap.
  const double r_section = std::sqrt(0.09 - 0.04);
  EXPECT_NEAR(*ray_capsule_distance_m(ray_at(0.0, 0.0, 1.7, 0.0), walker), r_section, 1e-12);
}

TEST(UprightRay, ACapsulesRangeLimitIsInclusive) {
  const UprightCapsule walker = walker_at(5.0, 0.0);
  const double d = *ray_capsule_distance_m(ray_at(0.0, 0.0, 0.9, 0.0), walker);
  EXPECT_TRUE(ray_capsule_distance_m(ray_at(0.0, 0.0, 0.9, 0.0, d), walker));
  EXPECT_FALSE(ray_capsule_distance_m(ray_at(0.0, 0.0, 0.9, 0.0, 4.69), walker));
}

TEST(UprightRay, ACapsuleWithoutCylinderIsASphere) {
  const UprightCapsule ball{{5.0, 0.0, 0.5}, 0.5, 0.0};
  EXPECT_NEAR(*ray_capsule_distance_m(ray_at(0.0, 0.0, 0.5, 0.0), ball), 4.5, 1e-12);
  EXPECT_NEAR(*ray_capsule_distance_m(ray_at(0.0, 0.0, 0.8, 0.0), ball), 5.0 - 0.4, 1e-12);
  EXPECT_FALSE(ray_capsule_distance_m(ray_at(0.0, 0.0, 1.01, 0.0), ball));
}

}  // namespace
}  // namespace fleet::sim
