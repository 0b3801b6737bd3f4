// Small scenarios built in code, for world tests that must not depend on the parser.
#pragma once

#include <cmath>

#include "sim/scenario/scenario.h"

namespace fleet::sim::testing {

inline std::vector<RaySpec> thesis_rays() {
  const double q = M_PI / 4.0;
  return {{"front", 0.0, 8.0},          {"front_right_long", -q, 12.0}, {"front_right_short", -q, 6.0},
          {"front_left_long", q, 12.0}, {"front_left_short", q, 6.0},   {"right", -M_PI / 2.0, 8.0},
          {"left", M_PI / 2.0, 8.0}};
}

// An open floor without walls and one robot at the origin facing +x.
inline Scenario open_floor(int robots = 1) {
  Scenario s;
  s.name = "test";
  s.arena.walls = false;
  s.arena.size_x_m = 100.0;
  s.arena.size_y_m = 100.0;
  s.sensors.rays = thesis_rays();
  for (int i = 0; i < robots; ++i) {
    RobotSpec r;
    r.start_m = {0.0, 10.0 * i};
    r.goal_m = {30.0, 10.0 * i};
    s.robots.push_back(r);
  }
  return s;
}

}  // namespace fleet::sim::testing
