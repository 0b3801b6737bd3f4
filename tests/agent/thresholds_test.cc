#include "agent/controller/thresholds.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "agent/controller/controller.h"
#include "agent/controller/ray_activation.h"
#include "tests/agent/synthetic.h"

namespace fleet::agent {
namespace {

using testing::clear_observation;
using testing::error_of;
using testing::default_rays;
using ::testing::HasSubstr;
using testing::hit;

class AgentThresholdsTest : public ::testing::Test {
 protected:
  ControllerParams params_;
  Thresholds dut_{compute_thresholds(params_)};
};

TEST_F(AgentThresholdsTest, DefaultsEqualAHandComputationOfEquations1And2) {
  // r = 1.41421, Vmax 2, Vsafe 1.2, a_s 2, t1 0.4, t2 0.6, t3 0.1, eps 0.1:
  // R = 2 (1.41421 + 0.8 - 0.16 - 0.72 + 0.36 + 0.2 + 0.1) = 3.98843
  // d = 2 (0.72 - 0.36 + 0.12 + 0.1) = 1.16
  EXPECT_NEAR(dut_.long_m, 3.98843, 1e-5);
  EXPECT_NEAR(dut_.short_m, 1.16, 1e-9);
  EXPECT_NEAR(dut_.side_m, 1.25 * 3.98843 * 0.707107, 1e-4);  // 3.52533 > R cos45 = 2.82
  EXPECT_GT(dut_.side_m, dut_.long_m * std::cos(kQuarterPi));
}

TEST_F(AgentThresholdsTest, EachRayComparesItsCentreRangeWithItsThreshold) {
  EXPECT_NEAR(dut_.static_m[kFront], 1.0 + 1.16, 1e-9);                      // hull at 1 m ahead
  EXPECT_NEAR(dut_.static_m[kFrontLeftShort], std::sqrt(2.0) + 1.16, 1e-9);  // hull corner
  EXPECT_NEAR(dut_.static_m[kFrontRightShort], std::sqrt(2.0) + 1.16, 1e-9);
  EXPECT_NEAR(dut_.static_m[kFrontLeftLong], 3.98843, 1e-5);  // R contains r
  EXPECT_NEAR(dut_.static_m[kLeft], 3.52533, 1e-4);
}

TEST_F(AgentThresholdsTest, RobotAndMovingHitsDoubleTheThresholds) {
  EXPECT_NEAR(dut_.dynamic_m[kFront], 1.0 + 2.32, 1e-9);
  EXPECT_NEAR(dut_.dynamic_m[kFrontLeftLong], 2.0 * 3.98843, 1e-4);
  EXPECT_NEAR(ray_threshold_m(dut_, kRight, HitKind::kMoving), 2.0 * dut_.side_m, 1e-9);
  EXPECT_NEAR(ray_threshold_m(dut_, kRight, HitKind::kStatic), dut_.side_m, 1e-9);
}

TEST_F(AgentThresholdsTest, RobotBetweenDAnd2DTriggersAStaticBoxDoesNot) {
  const double between = 1.0 + 1.5 * dut_.short_m;  // clearance 1.5 d from the hull
  Observation robot = clear_observation();
  hit(robot, kFront, between, HitKind::kRobot);
  Observation moving = clear_observation();
  hit(moving, kFront, between, HitKind::kMoving);
  Observation box = clear_observation();
  hit(box, kFront, between, HitKind::kStatic);
  EXPECT_EQ(active_mask(dut_, robot.rays), 1u << kFront);
  EXPECT_EQ(dynamic_mask(dut_, robot.rays), 1u << kFront);
  EXPECT_EQ(active_mask(dut_, moving.rays), 1u << kFront);
  EXPECT_EQ(active_mask(dut_, box.rays), 0u);
}

TEST_F(AgentThresholdsTest, NothingHitIsNeverActiveEvenWithAShortRay) {
  Observation o = clear_observation();
  o.rays[kFront].max_range_m = o.rays[kFront].range_m = 0.5;  // kNone at its reach
  EXPECT_EQ(active_mask(dut_, o.rays), 0u);
}


TEST_F(AgentThresholdsTest, CheckRaysAcceptsTheWorldsDefaultRays) {
  EXPECT_NO_THROW(check_rays(params_, default_rays()));
}

TEST_F(AgentThresholdsTest, CheckRaysRefusesAWrongCount) {
  std::vector<RayReading> rays = default_rays();
  rays.pop_back();
  EXPECT_THAT(
      error_of([&] { check_rays(params_, rays); }),
      HasSubstr("needs the 7 rays of sensor_layout.h in its order, the sensor message has 6"));
}

TEST_F(AgentThresholdsTest, CheckRaysRefusesAWrongAngle) {
  std::vector<RayReading> rays = default_rays();
  std::swap(rays[kLeft], rays[kRight]);
  EXPECT_THAT(error_of([&] { check_rays(params_, rays); }),
              HasSubstr("ray 5 (right, thesis 90) points at 90 deg, expected -90 deg"));
}

TEST_F(AgentThresholdsTest, CheckRaysRefusesARayShorterThanItsDoubledThreshold) {
  std::vector<RayReading> rays = default_rays();
  rays[kFrontLeftLong].max_range_m = 6.0;  // R = 3.99 fits, 2R = 7.98 does not
  EXPECT_THAT(error_of([&] { check_rays(params_, rays); }),
              HasSubstr("ray 3 (front_left_long, thesis -45L) reaches 6 m, shorter than the 7.97"));
  rays = default_rays();
  rays[kFrontRightShort].max_range_m = 3.0;  // static 2.57 fits, dynamic 3.73 does not
  EXPECT_THAT(error_of([&] { check_rays(params_, rays); }), HasSubstr("ray 2 (front_right_short"));
}

TEST_F(AgentThresholdsTest, CheckRaysFollowsTheParameters) {
  ControllerParams faster = params_;
  faster.v_max_mps = 4.0;
  faster.t1_s = (4.0 - 1.2) / 2.0;
  EXPECT_THAT(error_of([&] { check_rays(faster, default_rays()); }), HasSubstr("lengthen the ray"));
  ControllerParams no_front_long = params_;
  no_front_long.dynamic_front_long = false;
  std::vector<RayReading> rays = default_rays();
  rays[kFront].max_range_m = 4.0;  // enough for 1 + 2d = 3.32, not for the fleet's 2R
  EXPECT_NO_THROW(check_rays(no_front_long, rays));
  EXPECT_THROW(check_rays(params_, rays), std::invalid_argument);
}

TEST(AgentHullOffsetTest, SquareRobotHullFromTheCentre) {
  EXPECT_NEAR(hull_offset_m(1.0, 0.0), 1.0, 1e-12);
  EXPECT_NEAR(hull_offset_m(1.0, kQuarterPi), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(hull_offset_m(1.0, -kHalfPi), 1.0, 1e-12);
}

}  // namespace
}  // namespace fleet::agent
