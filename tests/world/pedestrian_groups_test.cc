// Groups in the world: members stay together over a long walk, a group
// passes a pedestrian walking the other way without contact, and the
// pedestrians' neighbourhoods match a brute-force search.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/scenario/scenario_parser.h"
#include "sim/world/pedestrian_neighbours.h"
#include "sim/world/world.h"

namespace fleet::sim {
namespace {

std::vector<Eigen::Vector2d> pedestrian_positions(const World& world) {
  std::vector<BodySnapshot> bodies;
  world.snapshot(bodies);
  std::vector<Eigen::Vector2d> p;
  for (const BodySnapshot& b : bodies) {
    if (b.tag.kind == BodyKind::kMoving) p.push_back(b.center_m.head<2>());
  }
  return p;
}

TEST(PedestrianGroupWorld, MembersStayNearTheirCentreOverALongWalk) {
  // Three round a 30 m square for 3 minutes, in the open.
  World world(parse_scenario("arena: {size_m: 100, walls: false}\n"
                             "robots: [{start_m: [0, -40], goal_m: [5, -40]}]\n"
                             "moving:\n"
                             "  - {pattern: loop, waypoints_m: [[-15, -15], [15, -15], [15, 15], [-15, 15]],\n"
                             "     motion: social_force, speed_mps: 1.3, half_extents_m: [0.25, 0.25, 0.9],\n"
                             "     group: {size: 3, spacing_m: 0.8}}\n",
                             "group.yaml"));
  double farthest_m = 0.0;
  double closest_gap_m = 1e9;
  double walked_m = 0.0;
  Eigen::Vector2d last = pedestrian_positions(world)[0];
  for (int tick = 0; tick < 60 * 180; ++tick) {
    world.step();
    const std::vector<Eigen::Vector2d> p = pedestrian_positions(world);
    ASSERT_EQ(p.size(), 3u);
    const Eigen::Vector2d centre = (p[0] + p[1] + p[2]) / 3.0;
    for (int i = 0; i < 3; ++i) {
      farthest_m = std::max(farthest_m, (p[static_cast<size_t>(i)] - centre).norm());
      for (int j = i + 1; j < 3; ++j) {
        closest_gap_m = std::min(closest_gap_m, (p[static_cast<size_t>(i)] - p[static_cast<size_t>(j)]).norm() - 0.5);
      }
    }
    walked_m += (p[0] - last).norm();
    last = p[0];
  }
  EXPECT_GT(walked_m, 150.0);  // round the square more than once: the group takes every corner
  EXPECT_LT(farthest_m, 1.6);
  EXPECT_GT(closest_gap_m, 0.0);
}

struct Encounter {
  double closest_gap_m{1e9};
  bool passed{false};  // the lone pedestrian got 2 m beyond the group's last member
};

// Three abreast walk +x from x = -12, a lone pedestrian -x from x = 12,
// `offset_m` to the left of the group's centre line; 16 s.
Encounter group_meets_pedestrian(double offset_m) {
  const std::string y = std::to_string(offset_m);
  World world(parse_scenario("arena: {size_m: 100, walls: false}\n"
                             "robots: [{start_m: [0, -40], goal_m: [5, -40]}]\n"
                             "moving:\n"
                             "  - {pattern: back_and_forth, waypoints_m: [[-12, 0], [30, 0]], motion: social_force,\n"
                             "     speed_mps: 1.2, half_extents_m: [0.25, 0.25, 0.9], group: {size: 3}}\n"
                             "  - {pattern: back_and_forth, waypoints_m: [[12, " + y + "], [-30, " + y + "]],\n"
                             "     motion: social_force, speed_mps: 1.3, half_extents_m: [0.25, 0.25, 0.9]}\n",
                             "head_on.yaml"));
  Encounter e;
  for (int tick = 0; tick < 60 * 16; ++tick) {
    world.step();
    const std::vector<Eigen::Vector2d> p = pedestrian_positions(world);
    if (p.size() != 4u) throw std::logic_error("expected four pedestrians");
    double group_min_x = 1e9;
    for (size_t k = 0; k < 3; ++k) {
      e.closest_gap_m = std::min(e.closest_gap_m, (p[k] - p[3]).norm() - 0.5);
      group_min_x = std::min(group_min_x, p[k].x());
    }
    e.passed = e.passed || p[3].x() < group_min_x - 2.0;
  }
  return e;
}

TEST(PedestrianGroupWorld, AGroupPassesAPedestrianHeadOnWithoutContact) {
  for (double offset_m : {0.3, 0.5, -0.3}) {
    const Encounter e = group_meets_pedestrian(offset_m);
    EXPECT_TRUE(e.passed) << "offset " << offset_m;
    EXPECT_GT(e.closest_gap_m, 0.0) << "offset " << offset_m;
  }
  // Dead on the middle member's line the lone walker is stopped and walked
  // back ahead of the group (the force model's frontal deadlock), but never touched.
  EXPECT_GT(group_meets_pedestrian(0.05).closest_gap_m, 0.0);
}

TEST(PedestrianNeighbours, MatchesABruteForceSearch) {
  // 400 walkers of mixed speeds and radii over 60 m, 30 boxes, a few robots and obstacles.
  std::vector<PedestrianState> walkers;
  uint64_t state = 12345;
  auto uniform = [&](double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector2d position{uniform(-30, 30), uniform(-30, 30)};
    const Eigen::Vector2d velocity{uniform(-1.5, 1.5), uniform(-1.5, 1.5)};
    walkers.push_back({position, velocity, uniform(0.2, 0.3)});
  }
  std::vector<OrientedRect> boxes;
  std::vector<double> bottoms;
  for (int i = 0; i < 30; ++i) {
    boxes.push_back({{uniform(-30, 30), uniform(-30, 30)}, {uniform(0.3, 2.0), uniform(0.3, 2.0)}, uniform(-3, 3)});
    bottoms.push_back(i % 10 == 0 ? 2.5 : 0.0);  // every tenth overhead
  }
  BodyGrid grid(Eigen::Vector2d(-40.0, -40.0), 4.0);
  grid.set_static(boxes);
  std::vector<PedestrianNeighbours::Body> bodies;
  for (int i = 0; i < 12; ++i) {
    bodies.push_back({{{uniform(-30, 30), uniform(-30, 30)}, {1.0, 1.0}, uniform(-3, 3)}, i % 2 == 0});
  }
  const double reach = 1.5;
  const double step_time = 2.0;
  PedestrianNeighbours dut(reach, step_time);
  dut.set_statics(boxes, bottoms);
  for (int tick = 0; tick < 3; ++tick) {
    for (PedestrianState& w : walkers) w.position_m += 0.4 * w.velocity_mps;  // some change cells
    dut.update(walkers, bodies);
    Surroundings around;
    std::vector<int> near;
    for (size_t w = 0; w < walkers.size(); ++w) {
      dut.gather(w, 1.8, grid, true, around, near);
      const PedestrianState& self = walkers[w];
      const double r = reach + self.radius_m;
      std::vector<int> expected;
      for (size_t k = 0; k < walkers.size(); ++k) {
        if (k == w) continue;
        const PedestrianState& o = walkers[k];
        const double n = r + o.radius_m;
        if ((o.position_m - self.position_m).norm() <= n ||
            (o.position_m + step_time * o.velocity_mps - self.position_m).norm() <= n) {
          expected.push_back(static_cast<int>(k));
        }
      }
      ASSERT_EQ(near, expected) << "walker " << w;
      ASSERT_EQ(around.pedestrians.size(), expected.size());
      size_t walls = 0;
      for (size_t b = 0; b < boxes.size(); ++b) {
        if (bottoms[b] < 1.8 && std::max(0.0, signed_distance_m(boxes[b], self.position_m)) <= r) ++walls;
      }
      size_t robots = 0;
      for (const PedestrianNeighbours::Body& b : bodies) {
        if ((b.rect.center_m - self.position_m).norm() > r + b.rect.bounding_radius_m()) continue;
        if (b.robot) {
          ++robots;
        } else {
          ++walls;
        }
      }
      ASSERT_EQ(around.walls.size(), walls) << "walker " << w;
      ASSERT_EQ(around.robots.size(), robots) << "walker " << w;
    }
  }
}

}  // namespace
}  // namespace fleet::sim
