// ORCA: the half-planes (head-on pairs, a standing neighbour), the linear
// program and its fallback, and the controller on synthetic observations.
#include <gtest/gtest.h>

#include <cmath>

#include "agent/controller/controller.h"
#include "agent/controller/orca_controller.h"
#include "agent/controller/orca_math.h"
#include "tests/agent/synthetic.h"

namespace fleet::agent {
namespace {

using Eigen::Vector2d;
using testing::clear_observation;
using testing::hit;

constexpr double kDt = 1.0 / 60.0;

// Smallest distance over t in [0, tau] of two discs starting `p` apart
// (B minus A) and moving with relative velocity v_a - v_b.
double closest_approach_m(const Vector2d& p, const Vector2d& rel_velocity, double tau) {
  const double t = std::clamp(p.dot(rel_velocity) / std::max(rel_velocity.squaredNorm(), 1e-12),
                              0.0, tau);
  return (p - t * rel_velocity).norm();
}

TEST(OrcaHalfPlane, StandingNeighbourAheadCapsTheSpeedTowardsIt) {
  // B stands 5 m ahead, discs 2 m together, tau 5 s: reaching it within tau
  // takes more than (5 - 2) / 5 = 0.6 m/s straight at it; the half-plane is
  // the cut-off circle's tangent v_x <= 0.6 with all of the avoidance ours.
  const OrcaLine line = orca_half_plane(Vector2d(5, 0), Vector2d(0.5, 0), Vector2d::Zero(), 2.0,
                                        5.0, kDt, 1.0);
  EXPECT_NEAR(line.point.x(), 0.6, 1e-12);
  EXPECT_NEAR(line.point.y(), 0.0, 1e-12);
  EXPECT_NEAR(line.direction.x(), 0.0, 1e-12);
  EXPECT_NEAR(line.direction.y(), 1.0, 1e-12);
  EXPECT_TRUE(admits(line, Vector2d(0.59, 1.0)));
  EXPECT_TRUE(admits(line, Vector2d::Zero()));
  EXPECT_FALSE(admits(line, Vector2d(0.61, 0.0)));
}

TEST(OrcaHalfPlane, StandingNeighbourOnCollisionCourseIsAvoidedAlone) {
  const Vector2d p(5, 0.5);
  const Vector2d v_a(1.5, 0);
  const OrcaLine line = orca_half_plane(p, v_a, Vector2d::Zero(), 2.0, 5.0, kDt, 1.0);
  EXPECT_FALSE(admits(line, v_a));
  EXPECT_LT(closest_approach_m(p, v_a, 5.0), 2.0);  // the premise: a collision
  // The admissible velocity nearest the present one misses B within tau.
  const Vector2d chosen = solve_orca({line}, 0, 2.0, v_a);
  EXPECT_TRUE(admits(line, chosen));
  EXPECT_GE(closest_approach_m(p, chosen, 5.0), 2.0 - 1e-6);
  EXPECT_LT(chosen.y(), 0.0);  // B is a little to the left: pass it on the right
}

TEST(OrcaHalfPlane, HeadOnPairTakesHalfEachAndPassesSymmetrically) {
  // A at the origin heading +x, B 10 m ahead heading -x, exactly head-on.
  const Vector2d p(10, 0);
  const Vector2d v_a(1, 0);
  const Vector2d v_b(-1, 0);
  const double r = 3.0;
  const double tau = 10.0;
  const OrcaLine line_a = orca_half_plane(p, v_a, v_b, r, tau, kDt, 0.5);
  const OrcaLine line_b = orca_half_plane(-p, v_b, v_a, r, tau, kDt, 0.5);
  // Point symmetry: B's half-plane is A's turned by 180 degrees.
  EXPECT_NEAR((line_a.point + line_b.point).norm(), 0.0, 1e-12);
  EXPECT_NEAR((line_a.direction + line_b.direction).norm(), 0.0, 1e-12);
  EXPECT_FALSE(admits(line_a, v_a));
  EXPECT_FALSE(admits(line_b, v_b));

  const Vector2d new_a = solve_orca({line_a}, 0, 2.0, v_a);
  const Vector2d new_b = solve_orca({line_b}, 0, 2.0, v_b);
  EXPECT_NEAR((new_a + new_b).norm(), 0.0, 1e-12);
  // Each changes its velocity by half of u: together exactly enough.
  const Vector2d u_half_a = new_a - v_a;
  const Vector2d u_half_b = new_b - v_b;
  EXPECT_NEAR(u_half_a.norm(), u_half_b.norm(), 1e-12);
  EXPECT_NEAR(closest_approach_m(p, new_a - new_b, tau), r, 1e-6);
  // The tie rule (right leg): each veers to its own right, so they pass
  // left side to left side, like right-hand traffic.
  EXPECT_LT(new_a.y(), 0.0);
  EXPECT_GT(new_b.y(), 0.0);
}

TEST(OrcaHalfPlane, OverlappingDiscsArePushedApartWithinOneStep) {
  const Vector2d p(1.0, 0);  // 1 m apart, 2 m together
  const OrcaLine line = orca_half_plane(p, Vector2d::Zero(), Vector2d::Zero(), 2.0, 5.0, kDt, 0.5);
  EXPECT_FALSE(admits(line, Vector2d::Zero()));
  EXPECT_TRUE(admits(line, Vector2d(-31.0, 0.0)));  // (2 - 1) / dt / 2 = 30 m/s away
  EXPECT_FALSE(admits(line, Vector2d(-29.0, 0.0)));
}

TEST(OrcaLinearProgram, ReturnsThePreferredVelocityWhenAdmissible) {
  const std::vector<OrcaLine> lines{OrcaLine{Vector2d(0.6, 0), Vector2d(0, 1)},
                                    OrcaLine{Vector2d(0, -1), Vector2d(1, 0)}};  // x <= 0.6, y >= -1
  const Vector2d preferred(0.3, 0.2);
  Vector2d result;
  EXPECT_EQ(linear_program_2(lines, 2.0, preferred, false, result), lines.size());
  EXPECT_EQ(result, preferred);
  EXPECT_EQ(solve_orca(lines, 0, 2.0, preferred), preferred);
}

TEST(OrcaLinearProgram, ProjectsOntoTheNearestAdmissibleVelocity) {
  const std::vector<OrcaLine> lines{OrcaLine{Vector2d(0.6, 0), Vector2d(0, 1)}};  // x <= 0.6
  const Vector2d v = solve_orca(lines, 0, 2.0, Vector2d(1.5, 0.5));
  EXPECT_NEAR(v.x(), 0.6, 1e-12);
  EXPECT_NEAR(v.y(), 0.5, 1e-12);
  // Beyond the speed disc: the disc's edge.
  const Vector2d far = solve_orca({}, 0, 2.0, Vector2d(3.0, 4.0));
  EXPECT_NEAR(far.x(), 1.2, 1e-12);
  EXPECT_NEAR(far.y(), 1.6, 1e-12);
}

TEST(OrcaLinearProgram, InfeasibleLinesFallBackToTheLeastViolation) {
  // x <= -1 and x >= 1 cannot both hold: the fallback violates each by 1.
  const std::vector<OrcaLine> lines{OrcaLine{Vector2d(-1, 0), Vector2d(0, 1)},
                                    OrcaLine{Vector2d(1, 0), Vector2d(0, -1)}};
  Vector2d result;
  EXPECT_EQ(linear_program_2(lines, 2.0, Vector2d(0.5, 0.5), false, result), 1u);
  const Vector2d v = solve_orca(lines, 0, 2.0, Vector2d(0.5, 0.5));
  EXPECT_NEAR(v.x(), 0.0, 1e-9);
  EXPECT_LE(v.norm(), 2.0 + 1e-9);
}

TEST(OrcaLinearProgram, TheFallbackKeepsTheHardLines) {
  // Hard: x <= 0.2 (a ray cap). Soft and contradictory: y >= 1 and y <= -1.
  const std::vector<OrcaLine> lines{OrcaLine{Vector2d(0.2, 0), Vector2d(0, 1)},
                                    OrcaLine{Vector2d(0, 1), Vector2d(-1, 0)},
                                    OrcaLine{Vector2d(0, -1), Vector2d(1, 0)}};
  const Vector2d v = solve_orca(lines, 1, 2.0, Vector2d(1.5, 0.0));
  EXPECT_LE(v.x(), 0.2 + 1e-9);
  EXPECT_NEAR(v.y(), 0.0, 1e-9);
}

// ---- the controller ------------------------------------------------------------------------------

Observation moving_ahead(double speed_mps) {
  Observation o = clear_observation();  // at the origin, goal 20 m ahead
  o.forward_speed_mps = speed_mps;
  return o;
}

TEST(OrcaController, IsRegisteredAndDrivesToAFreeGoal) {
  const ControllerParams params;
  auto controller = make_controller("orca", params);
  EXPECT_EQ(controller->name(), "orca");
  const Command c = controller->step(moving_ahead(0.0));
  EXPECT_GT(c.forward_force_n, 0.0);
  EXPECT_NEAR(c.turn_force_n, 0.0, 1e-9);
  EXPECT_EQ(c.behavior, Behavior::kGoalSeeking);
}

TEST(OrcaController, PrefersThePreferredSpeedAndBrakesForTheGoal) {
  const ControllerParams params;
  EXPECT_NEAR(orca_preferred_velocity(params, moving_ahead(0.0)).x(), params.orca_v_pref_mps, 1e-12);
  Observation near = moving_ahead(0.0);
  near.goal_x_m = 1.0;  // 0.5 m of braking room at 2 m/s^2: sqrt(2)
  EXPECT_NEAR(orca_preferred_velocity(params, near).x(), std::sqrt(2.0), 1e-12);
}

TEST(OrcaController, HeadOnNeighbourMakesItVeerRight) {
  const ControllerParams params;
  OrcaController controller(params);
  Observation o = moving_ahead(1.5);
  o.neighbours.push_back({1, 8.0, 0.0, -1.5, 0.0, params.robot_radius_m});
  const Command c = controller.step(o);
  EXPECT_LT(controller.chosen_velocity().y(), 0.0);
  EXPECT_LT(c.turn_force_n, 0.0);  // turns right
  ASSERT_EQ(controller.lines().size(), 1u);
  EXPECT_TRUE(admits(controller.lines()[0], controller.chosen_velocity(), 1e-9));
}

TEST(OrcaController, AMovingObstacleIsAvoidedAloneARobotHalfway) {
  // The same head-on geometry: a robot shares the avoidance, a tracked moving
  // obstacle or pedestrian does not avoid, so this robot takes all of it.
  const ControllerParams params;
  const auto line_for = [&](protocol::BodyKind kind) {
    OrcaController controller(params);
    Observation o = moving_ahead(1.5);
    o.neighbours.push_back({1, 5.0, 0.5, -1.5, 0.0, params.robot_radius_m, kind});
    controller.step(o);
    EXPECT_EQ(controller.lines().size(), 1u);
    return controller.lines().at(0);
  };
  const Vector2d own(1.5, 0.0);
  const Vector2d half = line_for(protocol::BodyKind::kRobot).point - own;
  EXPECT_GT(half.norm(), 0.0);
  EXPECT_LT((line_for(protocol::BodyKind::kMoving).point - own - 2.0 * half).norm(), 1e-9);
  EXPECT_LT((line_for(protocol::BodyKind::kPedestrian).point - own - 2.0 * half).norm(), 1e-9);
}

TEST(OrcaController, AMovingHitTheTrackerExplainsIsNoRayCap) {
  const ControllerParams params;
  OrcaController controller(params);
  Observation o = moving_ahead(1.0);
  hit(o, kFront, 4.0, HitKind::kMoving);
  controller.step(o);
  EXPECT_EQ(controller.lines().size(), 1u) << "without the tracker the hit caps the speed";
  o.neighbours.push_back({0, 4.5, 0.0, 0.0, 1.0, 0.85, protocol::BodyKind::kMoving});
  OrcaController tracked(params);
  tracked.step(o);
  ASSERT_EQ(tracked.lines().size(), 1u) << "the tracker's half-plane instead of the cap";
  EXPECT_GT((tracked.lines()[0].point - controller.lines()[0].point).norm(), 1e-3);
}

TEST(OrcaController, NeighboursBeyondItsRadiusOrCountAreIgnored) {
  ControllerParams params;
  params.orca_neighbour_range_m = 10.0;
  params.orca_max_neighbours = 2.0;
  Observation o = moving_ahead(1.0);
  o.neighbours.push_back({1, 12.0, 0.0, 0.0, 0.0, 1.4});  // too far
  o.neighbours.push_back({2, 6.0, 3.0, 0.0, 0.0, 1.4});
  o.neighbours.push_back({3, 5.0, -3.0, 0.0, 0.0, 1.4});
  o.neighbours.push_back({4, 4.0, 0.0, 0.0, 0.0, 1.4});
  size_t hard = 99;
  EXPECT_EQ(orca_lines(params, o, &hard).size(), 2u);
  EXPECT_EQ(hard, 0u);
}

TEST(OrcaController, AStaticHitAheadCapsTheSpeedTowardsIt) {
  const ControllerParams params;
  OrcaController controller(params);
  Observation o = moving_ahead(1.5);
  hit(o, kFront, 1.6);  // 0.6 m from the hull, 0.3 m beyond the ray margin
  const Command c = controller.step(o);
  const double cap = std::sqrt(2.0 * params.brake_decel_mps2 * (0.6 - params.orca_ray_margin_m));
  ASSERT_LT(cap, 1.5);
  EXPECT_LE(controller.chosen_velocity().x(), cap + 1e-9);
  // Less than holding 1.5 m/s against the damping: slowing down.
  EXPECT_LT(c.forward_force_n, params.mass_kg * params.damping_goal * 1.5 - 1.0);
}

TEST(OrcaController, ARobotHitWithoutANeighbourIsAnObstacle) {
  const ControllerParams params;
  Observation o = moving_ahead(1.0);
  hit(o, kFront, 3.0, HitKind::kRobot);
  size_t hard = 0;
  EXPECT_EQ(orca_lines(params, o, &hard).size(), 1u);
  EXPECT_EQ(hard, 1u);
  // The neighbour sensor explains it: ORCA's, not a ray cap.
  o.neighbours.push_back({1, 3.0 + 1.0, 0.0, 0.0, 0.0, 1.41});
  EXPECT_EQ(orca_lines(params, o, &hard).size(), 1u);
  EXPECT_EQ(hard, 0u);
}

TEST(OrcaController, StalledByAWallAcrossTheGoalItSlidesToTheOpenSide) {
  const ControllerParams params;
  OrcaController controller(params);
  Observation o = moving_ahead(0.0);
  // A wall 1.6 m ahead, seen by the front and both diagonals; more room on the right.
  hit(o, kFront, 1.6);
  hit(o, kFrontLeftLong, 2.3);
  hit(o, kFrontLeftShort, 2.3);
  hit(o, kLeft, 3.0);
  hit(o, kFrontRightLong, 2.3);
  hit(o, kFrontRightShort, 2.3);
  controller.step(o);
  EXPECT_EQ(controller.slide_side(), -1);
  EXPECT_LT(controller.chosen_velocity().y(), -0.25 * params.orca_v_pref_mps);
  // The caps still hold while sliding.
  for (size_t i = 0; i < controller.lines().size(); ++i) {
    EXPECT_TRUE(admits(controller.lines()[i], controller.chosen_velocity(), 1e-9)) << i;
  }
  // The wall gone, it keeps sliding orca_slide_hold_s, then seeks the goal again.
  const Observation clear = moving_ahead(0.0);
  const int hold_ticks = static_cast<int>(std::ceil(params.orca_slide_hold_s / params.control_dt_s));
  for (int i = 0; i < hold_ticks - 1; ++i) controller.step(clear);
  EXPECT_EQ(controller.slide_side(), -1);
  controller.step(clear);
  EXPECT_EQ(controller.slide_side(), 0);
  EXPECT_NEAR(controller.chosen_velocity().y(), 0.0, 1e-12);
}

TEST(OrcaController, RejectsANonFiniteNeighbour) {
  OrcaController controller{ControllerParams{}};
  Observation o = moving_ahead(0.0);
  o.neighbours.push_back({1, std::nan(""), 0.0, 0.0, 0.0, 1.4});
  EXPECT_EQ(testing::error_of([&] { controller.step(o); }), "observation has a non-finite neighbour");
}

TEST(OrcaController, ParametersAreListedAndChecked) {
  ControllerParams params;
  set_param(params, "orca_time_horizon_s", 4.0);
  EXPECT_DOUBLE_EQ(get_param(params, "orca_time_horizon_s"), 4.0);
  EXPECT_NE(testing::error_of([&] { set_param(params, "orca_max_neighbours", 0.5); }),
            "no exception");
  EXPECT_NE(testing::error_of([&] { set_param(params, "orca_v_pref_mps", 0.0); }), "no exception");
}

}  // namespace
}  // namespace fleet::agent
