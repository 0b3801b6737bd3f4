#include "bench/world_alone.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <vector>

#include <ode/ode.h>

#include "agent/controller/controller.h"
#include "inproc/direct_observation.h"
#include "sim/runner/closed_loop.h"
#include "sim/world/world.h"

namespace fleet::bench {

using namespace fleet::sim;  // the world is what this benchmarks

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// CPU seconds of the process so far, every thread.
double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace


BenchResult bench_world_alone(const Scenario& scenario, const std::string& controller, int64_t ticks,
                              int threads) {
  ClosedLoop loop(scenario, threads);  // the loop fleet-sim steps: sensing, noise, physics, metrics
  World& world = loop.world();
  const int n = loop.robot_count();
  agent::ControllerParams params;
  params.control_dt_s = 1.0 / scenario.stepping.control_rate_hz;
  std::vector<std::unique_ptr<agent::Controller>> controllers;
  for (int i = 0; i < n; ++i) controllers.push_back(agent::make_controller(controller, params));
  std::vector<int> everyone(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) everyone[static_cast<size_t>(i)] = i;
  std::vector<agent::Observation> observations(static_cast<size_t>(n));
  std::vector<agent::Command> commands(static_cast<size_t>(n));
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_s();
  for (int64_t t = 0; t < ticks; ++t) {
    loop.sense_all(everyone, t);
    world.pool().for_each(n, [&](int i, int) {
      agent::Observation& obs = observations[static_cast<size_t>(i)];
      inproc::observe_directly(loop, scenario, i, obs);
      commands[static_cast<size_t>(i)] = controllers[static_cast<size_t>(i)]->step(obs);
    });
    for (int i = 0; i < n; ++i) {
      const agent::Command& cmd = commands[static_cast<size_t>(i)];
      loop.set_input(i, {cmd.forward_force_n, cmd.turn_force_n, cmd.linear_damping});
    }
    loop.advance();
  }
  BenchResult result{n, ticks * loop.substeps(), seconds_since(start), process_cpu_s() - cpu_start, {}};
  for (int i = 0; i < n; ++i) result.final_poses.push_back(world.robot_pose(i));
  return result;
}

namespace {

struct BareRay {
  dGeomID ray;
  dGeomID self;
  double best;
};

void bare_ray_callback(void* data, dGeomID o1, dGeomID o2) {
  auto* q = static_cast<BareRay*>(data);
  const dGeomID other = o1 == q->ray ? o2 : o1;
  if (other == q->self) return;
  dContactGeom contact;
  if (dCollide(q->ray, other, 1, &contact, sizeof(dContactGeom)) > 0 && contact.depth < q->best) q->best = contact.depth;
}

struct BareWorld {
  dWorldID world;
  dJointGroupID contacts;
};

void bare_near_callback(void* data, dGeomID o1, dGeomID o2) {
  auto* w = static_cast<BareWorld*>(data);
  dBodyID b1 = dGeomGetBody(o1);
  dBodyID b2 = dGeomGetBody(o2);
  if (b1 == nullptr && b2 == nullptr) return;
  dContact contact[4];
  const int n = dCollide(o1, o2, 4, &contact[0].geom, sizeof(dContact));
  for (int i = 0; i < n; ++i) {
    contact[i].surface.mode = dContactApprox1;
    contact[i].surface.mu = 0.3;
    dJointAttach(dJointCreateContact(w->world, w->contacts, &contact[i]), b1, b2);
  }
}

}  // namespace

BenchResult bench_bare_ode(const Scenario& scenario, int64_t ticks) {
  dInitODE2(0);
  BareWorld w{dWorldCreate(), dJointGroupCreate(0)};
  dSpaceID space = dHashSpaceCreate(nullptr);
  dHashSpaceSetLevels(space, -1, 9);
  for (const BoxSpec& b : scenario.boxes) {
    dGeomID g = dCreateBox(space, 2 * b.half_extents_m.x(), 2 * b.half_extents_m.y(), 2 * b.half_extents_m.z());
    dGeomSetPosition(g, b.center_m.x(), b.center_m.y(), b.center_m.z());
  }
  std::vector<dBodyID> moving;
  for (const MovingObstacleSpec& m : scenario.moving) {
    dBodyID body = dBodyCreate(w.world);
    dBodySetKinematic(body);
    const Eigen::Vector2d p = m.waypoints_m.empty() ? Eigen::Vector2d::Zero() : m.waypoints_m.front();
    dBodySetPosition(body, p.x(), p.y(), m.half_extents_m.z());
    dBodySetLinearVel(body, m.speed_mps, 0.0, 0.0);
    dGeomID g = dCreateBox(space, 2 * m.half_extents_m.x(), 2 * m.half_extents_m.y(), 2 * m.half_extents_m.z());
    dGeomSetBody(g, body);
    moving.push_back(body);
  }
  std::vector<dBodyID> robots;
  std::vector<dGeomID> robot_geoms;
  const Eigen::Vector3d h = scenario.robot_body.half_extents_m;
  for (const RobotSpec& r : scenario.robots) {
    dBodyID body = dBodyCreate(w.world);
    dMass mass;
    dMassSetBoxTotal(&mass, scenario.robot_body.mass_kg, 2 * h.x(), 2 * h.y(), 2 * h.z());
    dBodySetMass(body, &mass);
    dBodySetGravityMode(body, 0);
    dBodySetPosition(body, r.start_m.x(), r.start_m.y(), h.z());
    dGeomID g = dCreateBox(space, 2 * h.x(), 2 * h.y(), 2 * h.z());
    dGeomSetBody(g, body);
    robots.push_back(body);
    robot_geoms.push_back(g);
  }
  dGeomID ray = dCreateRay(nullptr, 1.0);
  const auto start = std::chrono::steady_clock::now();
  for (int64_t t = 0; t < ticks; ++t) {
    for (size_t i = 0; i < robots.size(); ++i) {
      const dReal* p = dBodyGetPosition(robots[i]);
      for (const RaySpec& spec : scenario.sensors.rays) {
        BareRay q{ray, robot_geoms[i], spec.max_range_m};
        dGeomRaySetLength(ray, spec.max_range_m);
        dGeomRaySet(ray, p[0], p[1], scenario.sensors.height_m, std::cos(spec.angle_rad), std::sin(spec.angle_rad), 0.0);
        dSpaceCollide2(ray, reinterpret_cast<dGeomID>(space), &q, &bare_ray_callback);
      }
      dBodyAddRelForce(robots[i], 5.0, 0.0, 0.0);
    }
    dSpaceCollide(space, &w, &bare_near_callback);
    dWorldQuickStep(w.world, scenario.stepping.dt_s);
    dJointGroupEmpty(w.contacts);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  dGeomDestroy(ray);
  dSpaceDestroy(space);
  dJointGroupDestroy(w.contacts);
  dWorldDestroy(w.world);
  dCloseODE();
  return {static_cast<int>(robots.size()), ticks, wall, 0.0, {}};
}

}  // namespace fleet::bench
