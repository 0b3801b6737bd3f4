#include "sim/runner/command_check.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace fleet::sim {
namespace {

CommandFields good() { return {"run1", 5, 2, 10.0, -3.0, 1.0}; }

CommandVerdict check(const CommandFields& c, bool lockstep = true) {
  return check_command(c, "run1", 4, c.robot_id, 5, 4, lockstep, CommandLimits{});
}

TEST(CommandCheck, AcceptsAGoodCommand) {
  const CommandVerdict v = check(good());
  EXPECT_EQ(v.rejection, Rejection::kNone);
  EXPECT_FALSE(v.clamped);
  EXPECT_EQ(v.input.forward_force_n, 10.0);
}

TEST(CommandCheck, RejectsWithReasons) {
  CommandFields c = good();
  c.run_id = "other";
  EXPECT_EQ(check(c).rejection, Rejection::kForeignRun);
  c = good();
  c.robot_id = 9;
  EXPECT_EQ(check(c).rejection, Rejection::kUnknownRobot);
  c = good();
  c.tick = 4;
  EXPECT_EQ(check(c).rejection, Rejection::kStaleTick);
  c.tick = 6;
  EXPECT_EQ(check(c).rejection, Rejection::kFutureTick);
  c = good();
  c.forward_force_n = std::nan("");
  EXPECT_EQ(check(c).rejection, Rejection::kNonFinite);
  c = good();
  c.linear_damping = std::numeric_limits<double>::infinity();
  EXPECT_EQ(check(c).rejection, Rejection::kNonFinite);
}

TEST(CommandCheck, ChannelAndIdMustAgree) {
  const CommandFields c = good();
  EXPECT_EQ(check_command(c, "run1", 4, 1, 5, 4, true, {}).rejection, Rejection::kUnknownRobot);
}

TEST(CommandCheck, ClampsAbsurdForces) {
  CommandFields c = good();
  c.forward_force_n = 1e9;
  c.linear_damping = -5.0;
  const CommandVerdict v = check(c);
  EXPECT_EQ(v.rejection, Rejection::kNone);
  EXPECT_TRUE(v.clamped);
  EXPECT_EQ(v.input.forward_force_n, CommandLimits{}.max_force_n);
  EXPECT_EQ(v.input.linear_damping, 0.0);
}

CommandFields velocity(double v_mps, double w_radps) {
  CommandFields c = good();
  c.mode = static_cast<int>(CommandMode::kVelocity);
  c.v_mps = v_mps;
  c.w_radps = w_radps;
  return c;
}

TEST(CommandCheck, AcceptsAVelocityCommand) {
  const CommandVerdict v = check(velocity(1.5, -0.5));
  EXPECT_EQ(v.rejection, Rejection::kNone);
  EXPECT_FALSE(v.clamped);
  EXPECT_TRUE(v.input.velocity);
  EXPECT_EQ(v.input.v_mps, 1.5);
  EXPECT_EQ(v.input.w_radps, -0.5);
}

TEST(CommandCheck, ForceModeIsTheDefaultAndCarriesNoVelocity) {
  const CommandVerdict v = check(good());
  EXPECT_FALSE(v.input.velocity);
}

TEST(CommandCheck, RejectsAnUnknownMode) {
  CommandFields c = good();
  c.mode = 2;
  EXPECT_EQ(check(c).rejection, Rejection::kUnknownMode);
  c.mode = -1;
  EXPECT_EQ(check(c).rejection, Rejection::kUnknownMode);
  EXPECT_STREQ(rejection_name(Rejection::kUnknownMode), "unknown_mode");
}

TEST(CommandCheck, RejectsNonFiniteVelocityButIgnoresTheUnusedForces) {
  EXPECT_EQ(check(velocity(std::nan(""), 0.0)).rejection, Rejection::kNonFinite);
  EXPECT_EQ(check(velocity(0.0, std::numeric_limits<double>::infinity())).rejection, Rejection::kNonFinite);
  CommandFields c = velocity(1.0, 0.0);
  c.forward_force_n = std::nan("");  // unused in velocity mode
  EXPECT_EQ(check(c).rejection, Rejection::kNone);
}

TEST(CommandCheck, ClampsVelocityToTheRobotsLimits) {
  const CommandLimits limits;
  CommandVerdict v = check(velocity(50.0, -50.0));
  EXPECT_EQ(v.rejection, Rejection::kNone);
  EXPECT_TRUE(v.clamped);
  EXPECT_EQ(v.input.v_mps, limits.max_speed_mps);
  EXPECT_EQ(v.input.w_radps, -limits.max_yaw_rate_radps);
  v = check(velocity(-50.0, 0.0));
  EXPECT_EQ(v.input.v_mps, -limits.max_speed_mps);
}

TEST(CommandCheck, RealtimeTakesAnyTickNewerThanTheLastApplied) {
  CommandFields c = good();
  c.tick = 3;
  EXPECT_EQ(check_command(c, "run1", 4, 2, 5, 2, false, {}).rejection, Rejection::kNone);
  EXPECT_EQ(check_command(c, "run1", 4, 2, 5, 3, false, {}).rejection, Rejection::kStaleTick);
}

}  // namespace
}  // namespace fleet::sim
