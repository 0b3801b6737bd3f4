// The neighbour sensor: who is in range, in which frame, and its noise and dropout.
#include "sim/world/neighbour_sensor.h"

#include <cmath>

#include <gtest/gtest.h>

namespace fleet::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

BeaconState at(double x, double y, double yaw = 0.0, double vx = 0.0, double vy = 0.0) {
  return BeaconState{Eigen::Vector2d(x, y), yaw, Eigen::Vector2d(vx, vy)};
}

TEST(NeighbourSensor, ListsOnlyOtherRobotsWithinTheRadiusNearestFirst) {
  const std::vector<BeaconState> robots{at(0, 0), at(15.0, 0), at(15.01, 0), at(0, -4), at(3, 0)};
  const auto seen = neighbours_within(robots, 0, 15.0, 1.4);
  ASSERT_EQ(seen.size(), 3u);  // robot 2 is 1 cm too far; robot 0 is itself
  EXPECT_EQ(seen[0].robot_id, 4);
  EXPECT_EQ(seen[1].robot_id, 3);
  EXPECT_EQ(seen[2].robot_id, 1);  // exactly at the radius: in range
  for (const auto& n : seen) EXPECT_DOUBLE_EQ(n.radius_m, 1.4);
  EXPECT_TRUE(neighbours_within({at(0, 0)}, 0, 15.0, 1.4).empty());
}

TEST(NeighbourSensor, ReportsPositionAndVelocityInTheReceiversFrame) {
  // The receiver faces +y (yaw 90 deg): world +y is its forward x, world -x its left y.
  const std::vector<BeaconState> robots{at(1, 1, kPi / 2, 5.0, 5.0), at(1, 6, 0.3, 0.0, 2.0),
                                        at(-2, 1, 0.0, 1.0, 0.0)};
  const auto seen = neighbours_within(robots, 0, 10.0, 1.4);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].robot_id, 2);
  EXPECT_NEAR(seen[0].rel_position_m.x(), 0.0, 1e-12);
  EXPECT_NEAR(seen[0].rel_position_m.y(), 3.0, 1e-12);
  EXPECT_NEAR(seen[0].velocity_mps.x(), 0.0, 1e-12);  // moving world +x: to the receiver's right
  EXPECT_NEAR(seen[0].velocity_mps.y(), -1.0, 1e-12);
  EXPECT_EQ(seen[1].robot_id, 1);
  EXPECT_NEAR(seen[1].rel_position_m.x(), 5.0, 1e-12);
  EXPECT_NEAR(seen[1].rel_position_m.y(), 0.0, 1e-12);
  EXPECT_NEAR(seen[1].velocity_mps.x(), 2.0, 1e-12);  // its own velocity, not relative
  EXPECT_NEAR(seen[1].velocity_mps.y(), 0.0, 1e-12);
}

TEST(NeighbourSensor, TrackedMovingBodiesComeWithTheirKindAndSize) {
  // The receiver at the origin faces +x; a box obstacle ahead, a pedestrian
  // behind, a box out of range, and a robot as far as the box.
  const std::vector<BeaconState> robots{at(0, 0), at(0, 4)};
  const std::vector<TrackedBody> moving{{protocol::BodyKind::kMoving, {4, 0}, {0, -1}, 0.85},
                                        {protocol::BodyKind::kPedestrian, {-2, 0}, {0.5, 0}, 0.3},
                                        {protocol::BodyKind::kMoving, {20, 0}, {0, 0}, 0.85}};
  const auto seen = neighbours_within(robots, 0, 10.0, 1.4, moving);
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[0].kind, protocol::BodyKind::kPedestrian);  // nearest first
  EXPECT_EQ(seen[0].robot_id, 1);                           // its index among the moving obstacles
  EXPECT_DOUBLE_EQ(seen[0].radius_m, 0.3);
  EXPECT_EQ(seen[0].velocity_mps, Eigen::Vector2d(0.5, 0.0));
  // The robot and the box are both 4 m away: the robot first.
  EXPECT_EQ(seen[1].kind, protocol::BodyKind::kRobot);
  EXPECT_EQ(seen[1].robot_id, 1);
  EXPECT_EQ(seen[2].kind, protocol::BodyKind::kMoving);
  EXPECT_EQ(seen[2].robot_id, 0);
  EXPECT_EQ(seen[2].rel_position_m, Eigen::Vector2d(4.0, 0.0));
  EXPECT_DOUBLE_EQ(seen[2].radius_m, 0.85);
  // Without tracked bodies the robots alone, as before.
  EXPECT_EQ(neighbours_within(robots, 0, 10.0, 1.4).size(), 1u);
}

std::vector<NeighbourReading> one_reading() {
  return {NeighbourReading{3, Eigen::Vector2d(4.0, -2.0), Eigen::Vector2d(1.0, 0.5), 1.4}};
}

TEST(NeighbourNoise, ZeroSigmaAndDropoutLeaveTheReadingsExact) {
  NeighbourNoise noise(NeighbourSensorSpec{true, 15.0, 0.0, 0.0, 0.0}, 7);
  auto readings = one_reading();
  noise.apply(readings);
  ASSERT_EQ(readings.size(), 1u);
  EXPECT_EQ(readings[0].rel_position_m, Eigen::Vector2d(4.0, -2.0));
  EXPECT_EQ(readings[0].velocity_mps, Eigen::Vector2d(1.0, 0.5));
  EXPECT_EQ(readings[0].robot_id, 3);
}

TEST(NeighbourNoise, HasTheConfiguredSigmasAndNoBias) {
  NeighbourNoise noise(NeighbourSensorSpec{true, 15.0, 0.2, 0.05, 0.0}, 11);
  const int n = 20000;
  double sum_p = 0.0, sq_p = 0.0, sum_v = 0.0, sq_v = 0.0;
  for (int i = 0; i < n; ++i) {
    auto readings = one_reading();
    noise.apply(readings);
    ASSERT_EQ(readings.size(), 1u);
    const double ep = readings[0].rel_position_m.y() + 2.0;
    const double ev = readings[0].velocity_mps.x() - 1.0;
    sum_p += ep;
    sq_p += ep * ep;
    sum_v += ev;
    sq_v += ev * ev;
  }
  EXPECT_NEAR(sum_p / n, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(sq_p / n), 0.2, 0.006);
  EXPECT_NEAR(sum_v / n, 0.0, 0.002);
  EXPECT_NEAR(std::sqrt(sq_v / n), 0.05, 0.0015);
}

TEST(NeighbourNoise, SameSeedSameReadingsOtherSeedOthers) {
  const NeighbourSensorSpec spec{true, 15.0, 0.1, 0.1, 0.3};
  NeighbourNoise a(spec, neighbour_noise_seed(1, 0));
  NeighbourNoise b(spec, neighbour_noise_seed(1, 0));
  NeighbourNoise c(spec, neighbour_noise_seed(1, 1));  // another robot's stream
  int differ = 0;
  for (int i = 0; i < 100; ++i) {
    auto ra = one_reading();
    auto rb = one_reading();
    auto rc = one_reading();
    a.apply(ra);
    b.apply(rb);
    c.apply(rc);
    ASSERT_EQ(ra.size(), rb.size());
    if (!ra.empty()) {
      EXPECT_EQ(ra[0].rel_position_m, rb[0].rel_position_m);
    }
    if (ra.size() != rc.size() || (!ra.empty() && ra[0].rel_position_m != rc[0].rel_position_m)) {
      ++differ;
    }
  }
  EXPECT_GT(differ, 50);
  EXPECT_NE(neighbour_noise_seed(1, 0), neighbour_noise_seed(2, 0));
}

TEST(NeighbourNoise, DropoutOneReportsNoneZeroReportsAll) {
  std::vector<NeighbourReading> many(50, one_reading()[0]);
  NeighbourNoise all(NeighbourSensorSpec{true, 15.0, 0.1, 0.0, 0.0}, 3);
  auto kept = many;
  all.apply(kept);
  EXPECT_EQ(kept.size(), 50u);
  NeighbourNoise none(NeighbourSensorSpec{true, 15.0, 0.0, 0.0, 1.0}, 3);
  kept = many;
  none.apply(kept);
  EXPECT_TRUE(kept.empty());
  NeighbourNoise some(NeighbourSensorSpec{true, 15.0, 0.0, 0.0, 0.25}, 5);
  size_t total = 0;
  for (int i = 0; i < 200; ++i) {
    kept = many;
    some.apply(kept);
    total += kept.size();
  }
  EXPECT_NEAR(static_cast<double>(total) / (200.0 * 50.0), 0.75, 0.02);
}

}  // namespace
}  // namespace fleet::sim
