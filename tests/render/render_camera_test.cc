#include "tools/render/camera.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace fleet::render {
namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;
constexpr float kAspect = static_cast<float>(kWidth) / kHeight;

Eigen::Vector2f pixel_of(const Camera& camera, const Eigen::Vector3f& point) {
  Eigen::Vector2f pixel(-1, -1);
  EXPECT_TRUE(project_to_pixel(camera, kWidth, kHeight, point, pixel)) << point.transpose();
  return pixel;
}

bool inside(const Eigen::Vector2f& p) {
  return p.x() >= 0 && p.x() <= kWidth && p.y() >= 0 && p.y() <= kHeight;
}

TEST(RenderCameraTest, TopViewShowsTheWholeArenaWithXRightAndYUp) {
  const Camera camera = top_camera(60.0f, 40.0f, kAspect);
  EXPECT_TRUE(camera.orthographic);
  const Eigen::Vector2f centre = pixel_of(camera, {0, 0, 0});
  EXPECT_NEAR(centre.x(), kWidth / 2.0f, 0.5f);
  EXPECT_NEAR(centre.y(), kHeight / 2.0f, 0.5f);
  for (float sx : {-1.0f, 1.0f}) {
    for (float sy : {-1.0f, 1.0f}) {
      EXPECT_TRUE(inside(pixel_of(camera, {30.0f * sx, 20.0f * sy, 0.0f})));
    }
  }
  EXPECT_GT(pixel_of(camera, {10, 0, 0}).x(), centre.x()) << "+x is to the right";
  EXPECT_LT(pixel_of(camera, {0, 10, 0}).y(), centre.y()) << "+y is up the image";
}

TEST(RenderCameraTest, TopViewOfAWideArenaIsLimitedByItsWidth) {
  const Camera camera = top_camera(200.0f, 10.0f, kAspect);
  const Eigen::Vector2f right = pixel_of(camera, {100, 0, 0});
  EXPECT_TRUE(inside(right));
  EXPECT_GT(right.x(), 0.9f * kWidth) << "the arena fills the width";
}

TEST(RenderCameraTest, ChaseViewSitsBehindAndAboveTheRobotAndSeesItCentred) {
  const Eigen::Vector3f robot(5.0f, -3.0f, 0.5f);
  for (float heading : {0.0f, 1.2f, -2.5f, 3.1f}) {
    const Camera camera = chase_camera(robot, heading);
    const Eigen::Vector3f forward(std::cos(heading), std::sin(heading), 0.0f);
    EXPECT_LT((camera.eye_m - robot).dot(forward), -1.0f) << "behind, heading " << heading;
    EXPECT_GT(camera.eye_m.z(), robot.z() + 1.0f) << "above";
    const Eigen::Vector2f p = pixel_of(camera, robot);
    EXPECT_NEAR(p.x(), kWidth / 2.0f, 1.0f);
    EXPECT_GT(p.y(), kHeight / 2.0f) << "the robot is in the lower half, the way ahead above it";
    EXPECT_TRUE(inside(p));
    Eigen::Vector2f ahead;
    ASSERT_TRUE(project_to_pixel(camera, kWidth, kHeight, robot + 6.0f * forward, ahead));
    EXPECT_LT(ahead.y(), p.y()) << "what lies ahead is higher in the image";
  }
}

TEST(RenderCameraTest, OrbitCirclesTheCentreAtAFixedDistance) {
  const Camera a = orbit_camera(40.0f, 40.0f, 0.0, 60.0);
  const Camera b = orbit_camera(40.0f, 40.0f, 15.0, 60.0);
  const Camera c = orbit_camera(40.0f, 40.0f, 60.0, 60.0);
  EXPECT_NEAR(a.eye_m.norm(), b.eye_m.norm(), 1e-3f);
  EXPECT_NEAR(a.eye_m.head<2>().normalized().dot(b.eye_m.head<2>().normalized()), 0.0f, 1e-3f)
      << "a quarter period is a quarter turn";
  EXPECT_NEAR((a.eye_m - c.eye_m).norm(), 0.0f, 1e-3f) << "one period is a full turn";
  for (double t = 0.0; t < 60.0; t += 2.5) {
    const Camera camera = orbit_camera(40.0f, 40.0f, t, 60.0);
    for (float sx : {-1.0f, 1.0f}) {
      for (float sy : {-1.0f, 1.0f}) {
        EXPECT_TRUE(inside(pixel_of(camera, {20.0f * sx, 20.0f * sy, 0.0f}))) << "t " << t;
      }
    }
  }
}

TEST(RenderCameraTest, ApproachAngleTakesTheShortWayAcrossPi) {
  const float kPi = 3.14159265f;
  // From 3.0 to -3.0 the short way is 0.283 rad through pi, not 6 rad back through 0.
  EXPECT_NEAR(std::remainder(approach_angle(3.0f, -3.0f, 0.5f) - kPi, 2 * kPi), 0.0f, 1e-3f);
  EXPECT_NEAR(std::remainder(approach_angle(3.0f, -3.0f, 0.25f) - 3.0708f, 2 * kPi), 0.0f, 1e-3f);
  EXPECT_LE(std::fabs(approach_angle(3.0f, -3.0f, 0.75f)), kPi) << "stays in [-pi, pi]";
  EXPECT_NEAR(approach_angle(0.0f, 1.0f, 0.25f), 0.25f, 1e-6f);
  EXPECT_NEAR(approach_angle(0.5f, 1.0f, 1.0f), 1.0f, 1e-6f);
  EXPECT_NEAR(approach_angle(0.5f, 1.0f, 7.0f), 1.0f, 1e-6f) << "fraction clamped";
}

TEST(RenderCameraTest, PointsBehindTheCameraDoNotProject) {
  const Camera camera = chase_camera({0, 0, 0.5f}, 0.0f);
  Eigen::Vector2f pixel;
  EXPECT_FALSE(project_to_pixel(camera, kWidth, kHeight, {-30, 0, 0.5f}, pixel));
}

TEST(RenderCameraTest, ViewNamesRoundTripAndBadNamesThrow) {
  for (ViewMode mode : {ViewMode::kChase, ViewMode::kTop, ViewMode::kOrbit}) {
    EXPECT_EQ(parse_view_mode(to_string(mode)), mode);
  }
  EXPECT_THROW(parse_view_mode("side"), std::invalid_argument);
  EXPECT_THROW(parse_view_mode(""), std::invalid_argument);
}

}  // namespace
}  // namespace fleet::render
