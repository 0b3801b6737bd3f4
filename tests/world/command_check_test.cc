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

TEST(CommandCheck, RealtimeTakesAnyTickNewerThanTheLastApplied) {
  CommandFields c = good();
  c.tick = 3;
  EXPECT_EQ(check_command(c, "run1", 4, 2, 5, 2, false, {}).rejection, Rejection::kNone);
  EXPECT_EQ(check_command(c, "run1", 4, 2, 5, 3, false, {}).rejection, Rejection::kStaleTick);
}

}  // namespace
}  // namespace fleet::sim
