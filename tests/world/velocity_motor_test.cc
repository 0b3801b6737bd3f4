// The motor model of velocity commands: a first-order lag of the documented
// time constant, capped at the robot's force limit, on a body integrated as
// the world integrates it (semi-implicit Euler, the world's angular damping).
#include "sim/world/velocity_motor.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "sim/world/world.h"
#include "tests/world/world_fixtures.h"

namespace fleet::sim {
namespace {

constexpr double kDt = 1.0 / 60.0;

// One body in the plane, in its own frame (yaw does not matter to the motor).
struct PlanarBody {
  MotorParams params;
  BodyMotion motion;
  double peak_force_n{};

  void step(double v_mps, double w_radps) {
    const MotorForces f = velocity_motor(params, motion, v_mps, w_radps, kDt);
    peak_force_n = std::max({peak_force_n, std::abs(f.forward_force_n), std::abs(f.turn_force_n),
                             std::abs(f.lateral_force_n + f.turn_force_n)});
    const double torque = f.turn_force_n * params.lever_arm_m - params.angular_damping * params.yaw_inertia_kgm2 *
                                                                    motion.yaw_rate_radps;
    // In the body's own, turning frame: the velocity turns back by w dt.
    const double forward = motion.forward_mps;
    motion.forward_mps += (f.forward_force_n / params.mass_kg + motion.yaw_rate_radps * motion.lateral_mps) * kDt;
    motion.lateral_mps += ((f.lateral_force_n + f.turn_force_n) / params.mass_kg - motion.yaw_rate_radps * forward) * kDt;
    motion.yaw_rate_radps += torque / params.yaw_inertia_kgm2 * kDt;
  }
};

// Steps until the motion reaches `fraction` of the target (or 10 s); the time it took.
template <typename Value>
double time_to(PlanarBody& body, double v, double w, double fraction, Value value, double target) {
  for (int i = 1; i <= 600; ++i) {
    body.step(v, w);
    if (value(body.motion) >= fraction * target) return i * kDt;
  }
  return 1e9;
}

const double k95 = kVelocityTimeConstant_s * std::log(20.0);  // 0.599 s

TEST(VelocityMotor, AStepInSpeedReaches95PercentInTauLn20) {
  PlanarBody dut;
  const double t = time_to(dut, 2.0, 0.0, 0.95, [](const BodyMotion& m) { return m.forward_mps; }, 2.0);
  EXPECT_LE(t, k95 + kDt);
  EXPECT_GE(t, k95 - kDt) << "a lag, not a jump";
  for (int i = 0; i < 120; ++i) dut.step(2.0, 0.0);
  EXPECT_NEAR(dut.motion.forward_mps, 2.0, 1e-3);
  EXPECT_LE(dut.peak_force_n, kRobotMaxForce_n);
}

TEST(VelocityMotor, AStepInYawRateReaches95PercentInTauLn20AndHoldsAgainstDamping) {
  PlanarBody dut;
  const double t = time_to(dut, 0.0, 1.0, 0.95, [](const BodyMotion& m) { return m.yaw_rate_radps; }, 1.0);
  EXPECT_LE(t, k95 + kDt);
  for (int i = 0; i < 300; ++i) dut.step(0.0, 1.0);
  EXPECT_NEAR(dut.motion.yaw_rate_radps, 1.0, 1e-3) << "the world's angular damping is compensated";
  EXPECT_NEAR(dut.motion.lateral_mps, 0.0, 1e-9) << "turning on the spot pushes nothing sideways";
}

TEST(VelocityMotor, NeverExceedsTheForceLimit) {
  PlanarBody dut;
  dut.params.max_force_n = 20.0;  // 2 m/s^2 on 10 kg
  for (int i = 0; i < 60; ++i) dut.step(3.0, 0.0);
  EXPECT_NEAR(dut.motion.forward_mps, 2.0, 1e-9) << "1 s at the acceleration limit of 2 m/s^2";
  for (int i = 0; i < 600; ++i) dut.step(i < 300 ? 3.0 : -3.0, i < 300 ? 3.0 : -3.0);
  EXPECT_LE(dut.peak_force_n, 20.0 + 1e-12);
}

TEST(VelocityMotor, AnImpossibleYawRateIsLimitedByTheForce) {
  PlanarBody dut;  // holding w against damping takes 1.5 * Izz * w / L = 10 N per rad/s
  dut.params.max_force_n = 30.0;
  for (int i = 0; i < 60 * 10; ++i) dut.step(0.0, 100.0);
  EXPECT_NEAR(dut.motion.yaw_rate_radps, 3.0, 1e-3) << "what 30 N can hold against the damping";
  EXPECT_LE(dut.peak_force_n, 30.0 + 1e-12);
}

TEST(VelocityMotor, DrivingACircleHoldsNoSideSlip) {
  PlanarBody dut;
  for (int i = 0; i < 60 * 5; ++i) dut.step(1.5, 0.5);
  EXPECT_NEAR(dut.motion.forward_mps, 1.5, 1e-3);
  EXPECT_NEAR(dut.motion.yaw_rate_radps, 0.5, 1e-3);
  EXPECT_LT(std::abs(dut.motion.lateral_mps), 0.01);
}

TEST(VelocityMotor, SideSlipIsRemovedByTheGrip) {
  PlanarBody dut;
  dut.motion.lateral_mps = 1.0;
  for (int i = 0; i < 60; ++i) dut.step(0.0, 0.0);
  EXPECT_LT(std::abs(dut.motion.lateral_mps), 0.05);
}

TEST(VelocityMotor, AWorldRobotInVelocityModeTracksItsCommand) {
  World world(testing::open_floor());
  RobotInput input;
  input.velocity = true;
  input.v_mps = 1.5;
  input.w_radps = 0.5;
  world.set_robot_input(0, input);
  for (int i = 0; i < 60 * 3; ++i) world.step();
  const RobotPose pose = world.robot_pose(0);
  EXPECT_NEAR(pose.velocity_mps.norm(), 1.5, 0.01);
  EXPECT_NEAR(pose.yaw_rate_radps, 0.5, 0.01);
  const Eigen::Vector2d heading{std::cos(pose.yaw_rad), std::sin(pose.yaw_rad)};
  EXPECT_GT(pose.velocity_mps.dot(heading), 0.999 * pose.velocity_mps.norm()) << "no side slip";
}

}  // namespace
}  // namespace fleet::sim
