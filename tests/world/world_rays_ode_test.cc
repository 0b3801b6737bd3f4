// The world casts its rays with its own geometry (sim/geometry/upright_ray.h)
// and grid walk: over busy runs, every ray of every robot equals ODE's own
// ray test (dCollide of an ODE ray against ODE geoms of every body where the
// world has it, through an ODE hash space): the same hit or miss, the same
// body, the same range within 1e-9 m.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <ode/ode.h>

#include "sim/scenario/moving_overrides.h"
#include "sim/scenario/scenario_parser.h"
#include "sim/world/world.h"

namespace fleet::sim {
namespace {

// The world's bodies as ODE geoms, moved to the world's poses before each cast.
class OdeMirror {
 public:
  explicit OdeMirror(const World& world) {
    dInitODE2(0);
    space_ = dHashSpaceCreate(nullptr);
    dHashSpaceSetLevels(space_, -1, 9);
    ray_ = dCreateRay(nullptr, 1.0);
    std::vector<BodySnapshot> bodies;
    world.snapshot(bodies);
    const size_t statics = world.statics().size();
    for (size_t i = 0; i < bodies.size(); ++i) {
      const BodySnapshot& b = bodies[i];
      const Eigen::Vector3d& h = b.half_extents_m;
      const bool pedestrian = i >= statics && b.tag.kind == BodyKind::kMoving && world.is_pedestrian(b.tag.id);
      // As the world makes them: a pedestrian is an upright capsule of radius
      // half_extents x, as tall as its box.
      dGeomID geom = pedestrian ? dCreateCapsule(space_, h.x(), std::max(0.0, 2.0 * h.z() - 2.0 * h.x()))
                                : dCreateBox(space_, 2.0 * h.x(), 2.0 * h.y(), 2.0 * h.z());
      geoms_.push_back(geom);
      tags_.push_back(b.tag);
    }
    // Data: the geom's index, the world's order of bodies (its rank on ties).
    for (size_t i = 0; i < geoms_.size(); ++i) dGeomSetData(geoms_[i], reinterpret_cast<void*>(i));
    first_robot_ = bodies.size() - static_cast<size_t>(world.robot_count());  // statics, moving obstacles, robots
  }
  ~OdeMirror() {
    dGeomDestroy(ray_);
    dSpaceDestroy(space_);
    dCloseODE();
  }
  OdeMirror(const OdeMirror&) = delete;
  OdeMirror& operator=(const OdeMirror&) = delete;

  void follow(const World& world) {
    world.snapshot(bodies_);
    for (size_t i = 0; i < geoms_.size(); ++i) {
      const BodySnapshot& b = bodies_[i];
      dGeomSetPosition(geoms_[i], b.center_m.x(), b.center_m.y(), b.center_m.z());
      dMatrix3 rotation;
      dRFromAxisAndAngle(rotation, 0.0, 0.0, 1.0, b.yaw_rad);
      dGeomSetRotation(geoms_[i], rotation);
    }
  }

  // ODE's nearest hit short of max_range_m, of hits at the same distance the
  // body first in the world's order (what World::cast_rays documents).
  RayHit cast(const World& world, int robot_id, const RaySpec& spec) {
    const RobotPose pose = world.robot_pose(robot_id);
    const double a = pose.yaw_rad + spec.angle_rad;
    dGeomRaySetLength(ray_, spec.max_range_m);
    dGeomRaySet(ray_, pose.position_m.x(), pose.position_m.y(), world.scenario().sensors.height_m, std::cos(a),
                std::sin(a), 0.0);
    Query q{this, geoms_[first_robot_ + static_cast<size_t>(robot_id)], spec.max_range_m, false, 0};
    dSpaceCollide2(ray_, reinterpret_cast<dGeomID>(space_), &q, &OdeMirror::near);
    return q.hit ? RayHit{q.range_m, true, tags_[q.rank]} : RayHit{spec.max_range_m, false, {}};
  }

 private:
  struct Query {
    OdeMirror* mirror;
    dGeomID self;
    double range_m;
    bool hit;
    size_t rank;
  };
  static void near(void* data, dGeomID o1, dGeomID o2) {
    auto* q = static_cast<Query*>(data);
    const dGeomID other = o1 == q->mirror->ray_ ? o2 : o1;
    if (other == q->self) return;
    dContactGeom contact;
    if (dCollide(q->mirror->ray_, other, 1, &contact, sizeof(dContactGeom)) == 0) return;
    const size_t rank = reinterpret_cast<size_t>(dGeomGetData(other));
    if (contact.depth < q->range_m || (q->hit && contact.depth == q->range_m && rank < q->rank)) {
      q->range_m = contact.depth;
      q->hit = true;
      q->rank = rank;
    }
  }

  dSpaceID space_{};
  dGeomID ray_{};
  std::vector<dGeomID> geoms_;
  std::vector<BodyTag> tags_;
  std::vector<BodySnapshot> bodies_;
  size_t first_robot_{0};
};

struct Seen {
  int rays{0};
  int statics{0};
  int moving_boxes{0};
  int pedestrians{0};
  int robots{0};
};

// Steps the scenario's world for `ticks`, each robot steering by its own
// rays, and compares every ray of every robot with ODE's at every tick.
void expect_rays_equal_odes(const Scenario& scenario, int ticks, Seen& seen) {
  World world(scenario);
  OdeMirror ode(world);
  std::vector<RayHit> hits;
  for (int tick = 0; tick < ticks; ++tick) {
    ode.follow(world);
    for (int i = 0; i < world.robot_count(); ++i) {
      world.cast_rays(i, hits);
      ASSERT_EQ(hits.size(), scenario.sensors.rays.size());
      for (size_t k = 0; k < hits.size(); ++k) {
        const RayHit expected = ode.cast(world, i, scenario.sensors.rays[k]);
        const RayHit& got = hits[k];
        ++seen.rays;
        const std::string where = scenario.name + " tick " + std::to_string(tick) + " robot " + std::to_string(i) +
                                  " ray " + std::to_string(k);
        ASSERT_EQ(got.hit, expected.hit) << where << ": range " << got.range_m << " against ODE's " << expected.range_m;
        ASSERT_NEAR(got.range_m, expected.range_m, 1e-9) << where;
        if (!got.hit) continue;
        ASSERT_EQ(got.what.kind, expected.what.kind) << where;
        ASSERT_EQ(got.what.id, expected.what.id) << where;
        switch (got.what.kind) {
          case BodyKind::kStatic: ++seen.statics; break;
          case BodyKind::kMoving: ++(world.is_pedestrian(got.what.id) ? seen.pedestrians : seen.moving_boxes); break;
          case BodyKind::kRobot: ++seen.robots; break;
          default: break;
        }
      }
      // Forward, turning away from what the front rays see, or weaving.
      const bool blocked = hits[0].hit || hits[1].hit || hits[3].hit;
      const double turn = blocked ? (i % 2 == 0 ? -20.0 : 20.0) : (tick % 90 < 45 ? 4.0 : -4.0);
      world.set_robot_input(i, {40.0, turn, 0.5});
    }
    world.step();
  }
}

Scenario load(const std::string& name) {
  return load_scenario_file(std::string(FLEET_SOURCE_DIR) + "/scenarios/" + name + ".yaml", std::nullopt);
}

TEST(WorldRaysOde, ThesisArenaWithRobotsAndMovingObstaclesEqualsOde) {
  Scenario scenario = load("thesis_arena");
  resize_fleet(scenario, 300);
  set_moving_count(scenario, static_cast<int>(scenario.moving.size()) + 20, scenario.seed);
  Seen seen;
  expect_rays_equal_odes(scenario, 150, seen);
  EXPECT_GT(seen.statics, 1000);
  EXPECT_GT(seen.robots, 1000);
  EXPECT_GT(seen.moving_boxes, 0);
}

TEST(WorldRaysOde, PedestriansEqualOde) {
  // The plaza with more robots among its 100 walkers; the corridor's groups as they are.
  using Scene = std::pair<const char*, int>;  // name, robots
  for (const auto& [name, robots] : {Scene{"pedestrians_plaza", 12}, Scene{"pedestrians_corridor", 2}}) {
    Scenario scenario = load(name);
    resize_fleet(scenario, robots);
    Seen seen;
    expect_rays_equal_odes(scenario, 300, seen);
    EXPECT_GT(seen.pedestrians, 100) << name;
    EXPECT_GT(seen.statics, 0) << name;
  }
}

TEST(WorldRaysOde, ASensorPlaneThroughThePedestriansCapsEqualsOde) {
  // The rays at 1.75 m cross the pedestrians' heads (their top caps from
  // 1.52-1.58 m up), where the capsule's section shrinks.
  Scenario scenario = load("pedestrians_plaza");
  resize_fleet(scenario, 12);
  scenario.sensors.height_m = 1.75;
  Seen seen;
  expect_rays_equal_odes(scenario, 300, seen);
  EXPECT_GT(seen.pedestrians, 50);
}

}  // namespace
}  // namespace fleet::sim
