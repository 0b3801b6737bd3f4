// The speed profile against tracked moving bodies (speed_profile.h), from
// constructed robot-frame tracks.
#include "agent/controller/speed_profile.h"

#include <cmath>

#include <gtest/gtest.h>

namespace fleet::agent {
namespace {

SpeedProfileQuery cruising(double speed_mps) {
  SpeedProfileQuery q;
  q.speed_mps = speed_mps;
  return q;
}

TrackedDisc body(double x, double y, double vx, double vy, double radius = 0.85) {
  return {Eigen::Vector2d(x, y), Eigen::Vector2d(vx, vy), radius};
}

TEST(SpeedProfile, NothingTrackedGoesFullSpeed) {
  const SpeedProfile p = plan_speed_profile(cruising(1.0), {});
  EXPECT_TRUE(std::isinf(p.contact_s));
  EXPECT_NEAR(p.speed_mps, 1.25, 1e-9);  // one speed step up a time step, towards 2 m/s
  EXPECT_GT(p.distance_m, 6.0);
}

TEST(SpeedProfile, ABodyCrossingAheadTooSoonToOutrunIsWaitedFor) {
  // It reaches the line at x = 6 in 2-6 s: full speed would meet it there.
  const SpeedProfile p = plan_speed_profile(cruising(1.5), {body(6.0, 4.0, 0.0, -1.0)});
  EXPECT_TRUE(std::isinf(p.contact_s));
  EXPECT_LT(p.speed_mps, 1.5);
  EXPECT_LT(p.distance_m, 3.9);  // stops short of its lane
}

TEST(SpeedProfile, ABodyThatWillCrossLaterIsOutrun) {
  // It reaches the line at x = 6 only after about 6 s: there is time to pass in front.
  const SpeedProfile p = plan_speed_profile(cruising(1.5), {body(6.0, 8.0, 0.0, -1.0)});
  EXPECT_TRUE(std::isinf(p.contact_s));
  EXPECT_GE(p.speed_mps, 1.5);
  EXPECT_GT(p.distance_m, 7.0);
}

TEST(SpeedProfile, ABodyThatHasPassedIsNoReasonToWait) {
  // Just across the line and moving away from it, still near the hull.
  const SpeedProfile p = plan_speed_profile(cruising(0.0), {body(2.0, -2.3, 0.0, -1.0)});
  EXPECT_TRUE(std::isinf(p.contact_s));
  EXPECT_GT(p.speed_mps, 0.0);
}

TEST(SpeedProfile, ABodyComingFromBehindIsOutrunForward) {
  const SpeedProfile p = plan_speed_profile(cruising(0.0), {body(-4.0, 0.0, 1.5, 0.0)});
  EXPECT_GT(p.speed_mps, 0.0);
}

TEST(SpeedProfile, WhenNothingKeepsClearTheLatestTouchAndTheSlowestStart) {
  // Two bodies closing in from ahead and behind faster than the robot can move.
  const SpeedProfile p =
      plan_speed_profile(cruising(0.0), {body(5.0, 0.0, -3.0, 0.0), body(-5.0, 0.0, 3.0, 0.0)});
  EXPECT_FALSE(std::isinf(p.contact_s));
  EXPECT_GT(p.contact_s, 0.0);
  EXPECT_NEAR(p.speed_mps, 0.0, 1e-9);
}

}  // namespace
}  // namespace fleet::agent
