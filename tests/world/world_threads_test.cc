// The world's per-robot queries on several threads give the serial answers,
// bit for bit, and so does a whole world-alone run.
#include <algorithm>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "bench/world_alone.h"
#include "common/thread_pool.h"
#include "sim/scenario/moving_overrides.h"
#include "sim/scenario/scenario_parser.h"
#include "sim/world/world.h"

namespace fleet::sim {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

Scenario busy_arena(int robots) {
  Scenario scenario = load_scenario_file(std::string(FLEET_SOURCE_DIR) + "/scenarios/thesis_arena.yaml", std::nullopt);
  resize_fleet(scenario, robots);
  set_moving_count(scenario, static_cast<int>(scenario.moving.size()) + 20, scenario.seed);
  return scenario;
}

TEST(WorldThreads, AllRobotQueriesEqualTheSerialOnes) {
  const Scenario scenario = busy_arena(200);
  World serial(scenario, 1);
  World threaded(scenario, 3);
  std::vector<RayHit> one;
  std::vector<std::vector<RayHit>> all;
  std::vector<double> clearances;
  for (int tick = 0; tick < 40; ++tick) {
    threaded.cast_rays_all(all);
    threaded.clearance_all(clearances);
    ASSERT_EQ(all.size(), 200u);
    ASSERT_EQ(clearances.size(), 200u);
    for (int i = 0; i < serial.robot_count(); ++i) {
      serial.cast_rays(i, one);
      ASSERT_EQ(one.size(), all[static_cast<size_t>(i)].size());
      for (size_t k = 0; k < one.size(); ++k) {
        const RayHit& a = one[k];
        const RayHit& b = all[static_cast<size_t>(i)][k];
        ASSERT_TRUE(same_bits(a.range_m, b.range_m)) << "tick " << tick << " robot " << i << " ray " << k;
        ASSERT_EQ(a.hit, b.hit);
        if (a.hit) {
          ASSERT_EQ(a.what.kind, b.what.kind);
          ASSERT_EQ(a.what.id, b.what.id);
        }
      }
      ASSERT_TRUE(same_bits(serial.clearance_m(i), clearances[static_cast<size_t>(i)])) << "robot " << i;
      // Drive both worlds the same way so that contacts happen.
      const RobotInput input{i % 3 == 0 ? 60.0 : 20.0, (i % 2 == 0 ? 1.0 : -1.0) * (tick % 10), 0.5};
      serial.set_robot_input(i, input);
      threaded.set_robot_input(i, input);
    }
    serial.step();
    threaded.step();
  }
}

TEST(WorldThreads, WorldAloneRunIsTheSameForAnyThreadCount) {
  const Scenario scenario = busy_arena(60);
  const auto one = bench::bench_world_alone(scenario, "thesis", 240, 1);
  const auto two = bench::bench_world_alone(scenario, "thesis", 240, 2);
  ASSERT_EQ(one.final_poses.size(), 60u);
  ASSERT_EQ(two.final_poses.size(), 60u);
  bool any_moved = false;
  for (size_t i = 0; i < one.final_poses.size(); ++i) {
    const RobotPose& a = one.final_poses[i];
    const RobotPose& b = two.final_poses[i];
    EXPECT_TRUE(same_bits(a.position_m.x(), b.position_m.x()) && same_bits(a.position_m.y(), b.position_m.y()) &&
                same_bits(a.yaw_rad, b.yaw_rad) && same_bits(a.velocity_mps.x(), b.velocity_mps.x()) &&
                same_bits(a.velocity_mps.y(), b.velocity_mps.y()) && same_bits(a.yaw_rate_radps, b.yaw_rate_radps))
        << "robot " << i;
    any_moved = any_moved || (a.position_m - scenario.robots[i].start_m).norm() > 1.0;
  }
  EXPECT_TRUE(any_moved);
}

// The social force of every pedestrian is computed on the pool: groups, walls
// and each other give the serial bits (a shared grid scratch once made a
// corridor's pedestrians walk differently on two threads).
TEST(WorldThreads, PedestriansWalkTheSameForAnyThreadCount) {
  const Scenario scenario =
      load_scenario_file(std::string(FLEET_SOURCE_DIR) + "/scenarios/pedestrians_corridor.yaml", std::nullopt);
  World serial(scenario, 1);
  World threaded(scenario, 3);
  ASSERT_TRUE(serial.has_pedestrians());
  std::vector<BodySnapshot> a;
  std::vector<BodySnapshot> b;
  double walked_m = 0.0;
  std::vector<BodySnapshot> start;
  serial.snapshot_moving(start);
  for (int tick = 0; tick < 300; ++tick) {
    serial.step();
    threaded.step();
    serial.snapshot_moving(a);
    threaded.snapshot_moving(b);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      ASSERT_TRUE(same_bits(a[i].center_m.x(), b[i].center_m.x()) && same_bits(a[i].center_m.y(), b[i].center_m.y()))
          << "tick " << tick << " body " << i;
    }
  }
  for (size_t i = 0; i < a.size(); ++i) walked_m = std::max(walked_m, (a[i].center_m - start[i].center_m).norm());
  EXPECT_GT(walked_m, 2.0);  // they walked: the comparison is not of bodies standing still
}

TEST(ThreadPool, CallsEveryIndexOnceOnAValidWorker) {
  common::ThreadPool pool(3);
  EXPECT_EQ(pool.size(), 3);
  for (int n : {0, 1, 2, 7, 1000}) {
    std::vector<int> calls(static_cast<size_t>(n), 0);
    std::vector<int> workers(static_cast<size_t>(n), -1);
    pool.for_each(n, [&](int i, int worker) {
      ++calls[static_cast<size_t>(i)];
      workers[static_cast<size_t>(i)] = worker;
    });
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(calls[static_cast<size_t>(i)], 1);
      EXPECT_GE(workers[static_cast<size_t>(i)], 0);
      EXPECT_LT(workers[static_cast<size_t>(i)], 3);
    }
  }
}

TEST(ThreadPool, OfOneRunsInlineInIndexOrder) {
  common::ThreadPool pool(1);
  std::vector<int> order;
  pool.for_each(5, [&](int i, int worker) {
    EXPECT_EQ(worker, 0);
    order.push_back(i);
  });
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4}));
}

TEST(ThreadPool, RefusesAnEmptyPool) {
  EXPECT_THROW(common::ThreadPool(0), std::invalid_argument);
  EXPECT_THROW(World(busy_arena(1), 0), std::invalid_argument);
}

}  // namespace
}  // namespace fleet::sim
