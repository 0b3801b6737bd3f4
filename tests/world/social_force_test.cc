// The social force model against hand-computed values, two pedestrians
// passing head-on in the world, and the personal-space metrics.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/world/personal_space.h"
#include "sim/world/social_force.h"
#include "sim/world/world.h"
#include "world_fixtures.h"

namespace fleet::sim {
namespace {

TEST(SocialForce, GoalTermRelaxesTowardsTheDesiredVelocity) {
  // (v0 e - v) / tau = ((1.3, 0) - (0, 0.5)) / 0.5
  const PedestrianState self{{0.0, 0.0}, {0.0, 0.5}, 0.25};
  const SocialForce f = social_force(self, {10.0, 0.0}, 1.3, {});
  EXPECT_NEAR(f.goal.x(), 2.6, 1e-12);
  EXPECT_NEAR(f.goal.y(), -1.0, 1e-12);
  EXPECT_EQ(f.pedestrians, Eigen::Vector2d::Zero());
}

TEST(SocialForce, AnotherPedestrianAheadAndBehind) {
  // A standing pedestrian (its ellipse is a circle), gap 1 - 0.25 - 0.25 = 0.5 m:
  // V0 / sigma exp(-gap / sigma) = 7 exp(-5/3) = 1.322129.
  const PedestrianState self{{0.0, 0.0}, {0.0, 0.0}, 0.25};
  Surroundings ahead;
  ahead.pedestrians.push_back({{1.0, 0.0}, {0.0, 0.0}, 0.25});
  const SocialForce f = social_force(self, {10.0, 0.0}, 1.3, ahead);
  EXPECT_NEAR(f.pedestrians.x(), -7.0 * std::exp(-5.0 / 3.0), 1e-12);
  EXPECT_NEAR(f.pedestrians.x(), -1.322129, 1e-6);
  EXPECT_NEAR(f.pedestrians.y(), 0.0, 1e-12);
  // Behind (outside the 200 degree field of view): weighted by c = 0.5.
  Surroundings behind;
  behind.pedestrians.push_back({{-1.0, 0.0}, {0.0, 0.0}, 0.25});
  EXPECT_NEAR(social_force(self, {10.0, 0.0}, 1.3, behind).pedestrians.x(), 0.5 * 1.322129, 1e-6);
  // Walking towards self at 1 m/s, 2 s step: r = (-1, 0), r' = (1, 0), 2b = sqrt(4 - 4) = 0:
  // b = 0, no direction (self stands where the other will be); at r = (0, 1) with the other
  // walking along +x: |r| = 1, |r'| = sqrt(5), 2b = sqrt((1 + sqrt 5)^2 - 4) = 2.544,
  // db/dr = (1 + sqrt 5) ((0, 1) + (-2, 1)/sqrt 5) / (4 b); it is behind self (walking +y): c = 0.5.
  Surroundings walking;
  walking.pedestrians.push_back({{0.0, -1.0}, {1.0, 0.0}, 0.25});
  const SocialForce g = social_force(self, {0.0, 10.0}, 1.3, walking);
  const double s5 = std::sqrt(5.0);
  const double b = 0.5 * std::sqrt((1.0 + s5) * (1.0 + s5) - 4.0);
  const double k = 0.5 * 7.0 * std::exp(-(b - 0.5) / 0.3) * (1.0 + s5) / (4.0 * b);
  EXPECT_NEAR(g.pedestrians.x(), k * (-2.0 / s5), 1e-9);
  EXPECT_NEAR(g.pedestrians.y(), k * (1.0 + 1.0 / s5), 1e-9);
}

TEST(SocialForce, AWall) {
  // Wall face at y = 0.75: gap 0.75 - 0.25 = 0.5 m; U0 / R exp(-gap / R) = 50 exp(-2.5) = 4.104250.
  const PedestrianState self{{0.0, 0.0}, {0.0, 0.0}, 0.25};
  Surroundings around;
  around.walls.push_back({{0.0, 1.25}, {5.0, 0.5}, 0.0});
  const SocialForce f = social_force(self, {10.0, 0.0}, 1.3, around);
  EXPECT_NEAR(f.walls.x(), 0.0, 1e-12);
  EXPECT_NEAR(f.walls.y(), -4.104250, 1e-6);
  // A rotated wall: the force points away from its nearest point.
  Surroundings corner;
  corner.walls.push_back({{1.0, 1.0}, {0.5, 0.5}, 0.0});  // nearest point (0.5, 0.5)
  const SocialForce g = social_force(self, {10.0, 0.0}, 1.3, corner);
  const double gap = std::sqrt(0.5) - 0.25;
  EXPECT_NEAR(g.walls.x(), -50.0 * std::exp(-gap / 0.2) / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(g.walls.y(), g.walls.x(), 1e-12);
}

TEST(SocialForce, ARobotAheadPushesBackAndToTheRight) {
  // A robot 2 m ahead (half-extent 1): gap 1 - 0.25 = 0.75 m, push V0 / sigma exp(-gap / sigma) =
  // 7 exp(-2.5) back along -x; the walker heads +x, so robot_sidestep = 5 adds 5 x that to its
  // right, -y.
  const PedestrianState self{{0.0, 0.0}, {0.0, 0.0}, 0.25};
  Surroundings around;
  around.robots.push_back({{2.0, 0.0}, {1.0, 1.0}, 0.0});
  const double push = 7.0 * std::exp(-2.5);
  const SocialForce f = social_force(self, {10.0, 0.0}, 1.3, around);
  EXPECT_NEAR(f.robots.x(), -push, 1e-12);
  EXPECT_NEAR(f.robots.y(), -5.0 * push, 1e-12);
  SocialForceParams plain;
  plain.robot_sidestep = 0.0;
  const SocialForce g = social_force(self, {10.0, 0.0}, 1.3, around, plain);
  EXPECT_NEAR(g.robots.x(), -push, 1e-12);
  EXPECT_NEAR(g.robots.y(), 0.0, 1e-12);
  // A robot behind pushes forward, not against the walk: no side step (and weighs c = 0.5).
  Surroundings behind;
  behind.robots.push_back({{-2.0, 0.0}, {1.0, 1.0}, 0.0});
  const SocialForce h = social_force(self, {10.0, 0.0}, 1.3, behind);
  EXPECT_NEAR(h.robots.x(), 0.5 * push, 1e-12);
  EXPECT_NEAR(h.robots.y(), 0.0, 1e-12);
}

TEST(SocialForce, SpeedIsCapped) {
  PedestrianState self{{0.0, 0.0}, {1.0, 0.0}, 0.25};
  integrate_pedestrian(self, {100.0, 0.0}, 1.0, 0.1);
  EXPECT_NEAR(self.velocity_mps.norm(), 1.3, 1e-12);
  EXPECT_NEAR(self.position_m.x(), 0.13, 1e-12);
}

TEST(GroupForce, AttractionGazeAndRepulsionOfMoussaid2010) {
  const double pi = std::acos(-1.0);
  // A pair, the partner 2 m ahead: the centre of mass (1, 0) lies 1 m away, beyond (N - 1) / 2 = 0.5 m:
  // attraction beta2 = 3 towards it; it is in view (angle 0): no gaze; 2 m apart: no repulsion.
  const PedestrianState self{{0.0, 0.0}, {1.0, 0.0}, 0.25};
  const Eigen::Vector2d ahead = group_force(self, {1.0, 0.0}, {{2.0, 0.0}});
  EXPECT_NEAR(ahead.x(), 3.0, 1e-12);
  EXPECT_NEAR(ahead.y(), 0.0, 1e-12);
  // The partner 2 m behind: the head turns alpha = 180 - 90 deg = pi / 2 to see the centre:
  // gaze -beta1 alpha v = -4 (pi / 2) (1, 0), plus the attraction -3 (1, 0).
  const Eigen::Vector2d behind = group_force(self, {1.0, 0.0}, {{-2.0, 0.0}});
  EXPECT_NEAR(behind.x(), -2.0 * pi - 3.0, 1e-12);
  EXPECT_NEAR(behind.y(), 0.0, 1e-12);
  // A partner 0.6 m to the left, standing: the centre is 0.3 m away (no attraction) at 90 deg
  // (no head turn); the bodies are 0.1 m apart, closer than d = 0.5 m: beta3 = 1 away from it.
  const PedestrianState still{{0.0, 0.0}, {0.0, 0.0}, 0.25};
  const Eigen::Vector2d close = group_force(still, {1.0, 0.0}, {{0.0, 0.6}});
  EXPECT_NEAR(close.x(), 0.0, 1e-12);
  EXPECT_NEAR(close.y(), -1.0, 1e-12);
  // Three members: the centre of (0, 0), (2, 0), (2, 2) is (4/3, 2/3), 1.49 m away, beyond 1 m.
  const Eigen::Vector2d three = group_force(self, {1.0, 0.0}, {{2.0, 0.0}, {2.0, 2.0}});
  const Eigen::Vector2d c(4.0 / 3.0, 2.0 / 3.0);
  EXPECT_NEAR(three.x(), 3.0 * c.normalized().x(), 1e-12);
  EXPECT_NEAR(three.y(), 3.0 * c.normalized().y(), 1e-12);
  // Alone: nothing. In social_force: its own term, counted in the total.
  EXPECT_EQ(group_force(self, {1.0, 0.0}, {}), Eigen::Vector2d::Zero());
  Surroundings around;
  around.group = {{-2.0, 0.0}};
  const SocialForce f = social_force(self, {10.0, 0.0}, 1.0, around);
  EXPECT_NEAR(f.group.x(), -2.0 * pi - 3.0, 1e-12);
  EXPECT_NEAR(f.total().x(), f.goal.x() + f.group.x(), 1e-12);
}

Scenario two_pedestrians_head_on() {
  Scenario s = testing::open_floor();
  s.robots[0].start_m = {0.0, -30.0};
  s.robots[0].goal_m = {5.0, -30.0};
  for (int side = -1; side <= 1; side += 2) {
    MovingObstacleSpec m;
    m.pattern = MovingPattern::kBackAndForth;
    // 2 cm apart sideways: exactly on one line the two forces are collinear and nobody steps aside.
    m.waypoints_m = {{side * 8.0, side * 0.01}, {-side * 8.0, side * 0.01}};
    m.half_extents_m = {0.25, 0.25, 0.9};
    m.speed_mps = 1.3;
    m.social_force = true;
    s.moving.push_back(m);
  }
  return s;
}

TEST(SocialForceWorld, TwoPedestriansHeadOnPassWithoutContact) {
  World world(two_pedestrians_head_on());
  std::vector<BodySnapshot> bodies;
  double min_gap = 1e9;
  bool passed = false;
  for (int tick = 0; tick < 60 * 12; ++tick) {
    world.step();
    world.snapshot(bodies);
    std::vector<Eigen::Vector2d> p;
    for (const BodySnapshot& b : bodies) {
      if (b.tag.kind == BodyKind::kMoving) p.push_back(b.center_m.head<2>());
    }
    ASSERT_EQ(p.size(), 2u);
    min_gap = std::min(min_gap, (p[0] - p[1]).norm() - 0.5);
    passed = passed || p[0].x() > p[1].x() + 2.0;
  }
  EXPECT_TRUE(passed);
  EXPECT_GT(min_gap, 0.0);
  EXPECT_TRUE(world.is_pedestrian(0));
  EXPECT_GT(world.moving_velocity_mps(0).norm(), 0.0);
}

TEST(PersonalSpace, CountsEpisodesNotTicksAndRatesPerMinute) {
  PersonalSpaceMeter meter(0.5);
  const double dt = 1.0;
  meter.on_tick({{3, 1.2}}, dt, true);
  meter.on_tick({{3, 0.4}}, dt, true);              // pedestrian 3 enters: 1
  meter.on_tick({{3, 0.3}, {7, 0.45}}, dt, true);   // 3 stays, 7 enters: 2
  meter.on_tick({{7, 0.6}}, dt, true);              // both leave
  meter.on_tick({{3, 0.1}}, dt, true);              // 3 again: 3
  meter.on_tick({}, 55.0, true);
  meter.on_tick({{7, 0.2}}, 60.0, false);           // after the goal: counted, no time
  EXPECT_EQ(meter.intrusions(), 4);
  EXPECT_NEAR(meter.min_gap_m(), 0.1, 1e-12);
  EXPECT_NEAR(meter.minutes_under_way(), 1.0, 1e-12);
  EXPECT_NEAR(meter.intrusions_per_minute(), 4.0, 1e-12);
}

TEST(PersonalSpace, WorldReportsGapsFromTheHull) {
  Scenario s = testing::open_floor();  // robot half-extent 1 at the origin
  MovingObstacleSpec m;
  m.pattern = MovingPattern::kBackAndForth;
  m.waypoints_m = {{1.8, 0.0}, {1.8, 5.0}};
  m.half_extents_m = {0.25, 0.25, 0.9};
  m.social_force = true;
  s.moving.push_back(m);
  World world(s);
  std::vector<std::pair<int, double>> gaps;
  world.pedestrians_near(0, 0.6, gaps);
  ASSERT_EQ(gaps.size(), 1u);
  EXPECT_EQ(gaps[0].first, 0);
  EXPECT_NEAR(gaps[0].second, 1.8 - 1.0 - 0.25, 1e-9);
  world.pedestrians_near(0, 0.5, gaps);
  EXPECT_TRUE(gaps.empty());
}

}  // namespace
}  // namespace fleet::sim
