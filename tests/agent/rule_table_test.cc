#include "agent/controller/rule_table.h"

#include <gtest/gtest.h>

namespace fleet::agent {
namespace {

struct Row {
  int sensor;
  double turn_k;
  double forward_k;
  Behavior behavior;
  int level;
};

class AgentRuleTableTest : public ::testing::TestWithParam<Row> {
 protected:
  TableResult dut_;
};

// Table 3.1 with turn positive = left, F(turn, forward).
INSTANTIATE_TEST_SUITE_P(AgentTable31, AgentRuleTableTest,
                         ::testing::Values(Row{kFront, 1, -2, Behavior::kBackwardMove, 1},
                                           Row{kFrontLeftShort, -2, -3, Behavior::kBackwardMove, 1},
                                           Row{kFrontRightShort, 2, -3, Behavior::kBackwardMove, 1},
                                           Row{kFrontLeftLong, -1, 1, Behavior::kForwardMove, 2},
                                           Row{kFrontRightLong, 1, 1, Behavior::kForwardMove, 2},
                                           Row{kLeft, 0, 3, Behavior::kFollowWall, 3},
                                           Row{kRight, 0, 3, Behavior::kFollowWall, 3}));

TEST_P(AgentRuleTableTest, EachSensorAloneGivesItsRow) {
  const Row row = GetParam();
  for (bool sum : {false, true}) {
    dut_ = apply_rule_table(bit(row.sensor), sum);
    EXPECT_DOUBLE_EQ(dut_.force.turn_k, row.turn_k);
    EXPECT_DOUBLE_EQ(dut_.force.forward_k, row.forward_k);
    EXPECT_EQ(dut_.behavior, row.behavior);
    EXPECT_EQ(dut_.level, row.level);
  }
}

class AgentHierarchyTest : public ::testing::Test {
 protected:
  TableResult dut_;
};

TEST_F(AgentHierarchyTest, NoSensorMeansGoalSeeking) {
  dut_ = apply_rule_table(0, false);
  EXPECT_EQ(dut_.level, 0);
  EXPECT_EQ(dut_.behavior, Behavior::kGoalSeeking);
}

TEST_F(AgentHierarchyTest, ALevel1SensorSilencesLevels2And3) {
  const uint32_t lower = kLevel2Mask | kLevel3Mask;
  for (int s : {kFront, kFrontLeftShort, kFrontRightShort}) {
    for (bool sum : {false, true}) {
      dut_ = apply_rule_table(bit(s) | lower, sum);
      const TableForce alone = table_row(s);
      EXPECT_DOUBLE_EQ(dut_.force.turn_k, alone.turn_k);
      EXPECT_DOUBLE_EQ(dut_.force.forward_k, alone.forward_k);
      EXPECT_EQ(dut_.behavior, Behavior::kBackwardMove);
    }
  }
}

TEST_F(AgentHierarchyTest, BothLongDiagonalsSumToStraightAhead) {
  // Equation (4): F(45) + F(-45) = F(1, 1) + F(-1, 1) = F(0, 2).
  dut_ = apply_rule_table(kLevel2Mask, false);
  EXPECT_DOUBLE_EQ(dut_.force.turn_k, 0.0);
  EXPECT_DOUBLE_EQ(dut_.force.forward_k, 2.0);
  EXPECT_EQ(dut_.behavior, Behavior::kForwardMove);
}

TEST_F(AgentHierarchyTest, Level1SensorsAddUp) {
  dut_ = apply_rule_table(bit(kFrontLeftShort) | bit(kFrontRightShort), false);
  EXPECT_DOUBLE_EQ(dut_.force.turn_k, 0.0);
  EXPECT_DOUBLE_EQ(dut_.force.forward_k, -6.0);
  dut_ = apply_rule_table(kLevel1Mask, false);
  EXPECT_DOUBLE_EQ(dut_.force.turn_k, 1.0);
  EXPECT_DOUBLE_EQ(dut_.force.forward_k, -8.0);
}

TEST_F(AgentHierarchyTest, RankedByDefaultLevel2SilencesLevel3) {
  dut_ = apply_rule_table(bit(kFrontRightLong) | bit(kRight), false);
  EXPECT_DOUBLE_EQ(dut_.force.turn_k, 1.0);
  EXPECT_DOUBLE_EQ(dut_.force.forward_k, 1.0);
}

TEST_F(AgentHierarchyTest, SumParameterAddsLevel3ToLevel2LikeTheAppendix) {
  dut_ = apply_rule_table(bit(kFrontRightLong) | bit(kRight), true);
  EXPECT_DOUBLE_EQ(dut_.force.turn_k, 1.0);
  EXPECT_DOUBLE_EQ(dut_.force.forward_k, 4.0);
  EXPECT_EQ(dut_.behavior, Behavior::kForwardMove);
  dut_ = apply_rule_table(kLevel2Mask | kLevel3Mask, true);
  EXPECT_DOUBLE_EQ(dut_.force.forward_k, 5.0);  // 2k + one 3k: both sides count once
}

TEST_F(AgentHierarchyTest, BothSidesGiveOneWallFollowingForce) {
  dut_ = apply_rule_table(kLevel3Mask, false);
  EXPECT_DOUBLE_EQ(dut_.force.turn_k, 0.0);
  EXPECT_DOUBLE_EQ(dut_.force.forward_k, 3.0);
  EXPECT_EQ(dut_.behavior, Behavior::kFollowWall);
}

}  // namespace
}  // namespace fleet::agent
