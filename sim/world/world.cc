#include "sim/world/world.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <ode/ode.h>

#include "sim/scenario/seeded_random.h"
#include "sim/world/contact_fault.h"
#include "sim/world/pedestrian_neighbours.h"
#include "sim/world/social_force.h"
#include "sim/world/velocity_motor.h"

namespace fleet::sim {
namespace {

constexpr int kMaxContacts = 4;
constexpr double kContactFriction = 0.3;
constexpr double kBrakeDamping = 10.0;
constexpr uint64_t kMovingSaltBase = 0x6d6f766500000000ULL;  // "move" << 32: walks without a seed
// How far past a robot's box to look for moving obstacles in contact (they
// are filed in the grid once a step; none moves this far in one).
constexpr double kMovingSlack_m = 0.5;
// A pedestrian draws its next target once this close to the current one.
constexpr double kPedestrianArrival_m = 0.5;
// How far a pedestrian feels its surroundings (from another pedestrian's
// position or where it will be a step time ahead): the potentials are below
// 1 % of their contact value beyond it (docs/scenarios.md "Pedestrians").
constexpr double kPedestrianReach_m = 1.5;
// A static-aware obstacle that has waited this long for another to clear its way turns back.
constexpr double kGiveWayAfter_s = 1.0;

double yaw_of(dBodyID body) {
  const dReal* q = dBodyGetQuaternion(body);  // w, x, y, z
  return std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
}

void set_yaw(dBodyID body, double yaw_rad) {
  const dQuaternion q{std::cos(0.5 * yaw_rad), 0.0, 0.0, std::sin(0.5 * yaw_rad)};
  dBodySetQuaternion(body, q);
}

// The x axis of an upright body's rotation as ODE holds it (its first
// column), so that our rays see the box ODE collides, to the bit.
Eigen::Vector2d ode_axis_x(const dReal* rotation) { return {rotation[0], rotation[4]}; }

// Whether the robot of `geom` drove into the other body at these contacts
// (contact_fault.h); `sign` turns ODE's normal into the robot's outward one.
bool drove_in(dGeomID geom, const dContact* contact, int n, double sign) {
  const dBodyID body = dGeomGetBody(geom);
  const dReal* p = dBodyGetPosition(body);
  const dReal* v = dBodyGetLinearVel(body);
  const dReal* w = dBodyGetAngularVel(body);
  const PlanarMotion motion{{p[0], p[1]}, {v[0], v[1]}, w[2]};
  double closing_mps = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const dContactGeom& g = contact[i].geom;
    const ContactPoint point{{g.pos[0], g.pos[1]}, {sign * g.normal[0], sign * g.normal[1]}};
    closing_mps = std::max(closing_mps, closing_speed_mps(motion, point));
  }
  return at_fault(closing_mps);
}

}  // namespace

RobotInput brake_input() { return {0.0, 0.0, kBrakeDamping}; }

struct World::Ode {
  Ode() {
    dInitODE2(0);
    world = dWorldCreate();
    contacts = dJointGroupCreate(0);
  }
  ~Ode() {
    for (dGeomID geom : loose_geoms) dGeomDestroy(geom);
    dJointGroupDestroy(contacts);
    dWorldDestroy(world);
    dCloseODE();
  }
  Ode(const Ode&) = delete;
  Ode& operator=(const Ode&) = delete;

  dWorldID world{};
  dJointGroupID contacts{};
  // Every geom, in no ODE space: the world's own grid finds the pairs (find_contacts).
  std::vector<dGeomID> loose_geoms;
};

struct World::Robot {
  dBodyID body{};
  dGeomID geom{};
  const BodyTag* tag{};
  Eigen::Vector3d half_extents_m{};
  double mass_kg{};
  double izz{};
  RobotInput input{brake_input()};
};

struct World::Moving {
  dBodyID body{};
  dGeomID geom{};
  const BodyTag* tag{};
  Eigen::Vector3d half_extents_m{};
  MovingPath path;
  bool pass_through{false};
  double waited_s{0.0};
  bool pedestrian{false};
  PedestrianState walker;   // pedestrians: position, velocity, radius
  Eigen::Vector2d acceleration_mps2{Eigen::Vector2d::Zero()};
};

World::World(const Scenario& scenario, int threads)
    : scenario_(scenario),
      dt_s_(scenario.stepping.dt_s),
      ode_(std::make_unique<Ode>()),
      pool_(threads),
      probes_(static_cast<size_t>(pool_.size())) {
  dWorldSetGravity(ode_->world, 0.0, 0.0, -9.81);
  dWorldSetERP(ode_->world, 0.2);
  dWorldSetCFM(ode_->world, 1e-5);
  dWorldSetContactSurfaceLayer(ode_->world, 0.001);
  dWorldSetQuickStepNumIterations(ode_->world, 20);

  const ArenaSpec& arena = scenario.arena;
  const size_t wall_count = arena.walls ? 4 : 0;
  tags_.reserve(1 + scenario.boxes.size() + wall_count + scenario.moving.size() + scenario.robots.size());

  tags_.push_back({BodyKind::kGround, 0});
  // The floor: robots are held on it (see step()), so it takes part in no collision test.
  dGeomID ground = dCreatePlane(nullptr, 0.0, 0.0, 1.0, 0.0);
  dGeomSetData(ground, &tags_.back());
  ode_->loose_geoms.push_back(ground);

  for (const BoxSpec& box : scenario.boxes) add_static_box(box);
  if (arena.walls) {
    const double hx = 0.5 * arena.size_x_m;
    const double hy = 0.5 * arena.size_y_m;
    const double t = 0.5 * arena.wall_thickness_m;
    const double hz = 0.5 * arena.wall_height_m;
    add_static_box({{0.0, hy - t, hz}, {hx, t, hz}, 0.0});
    add_static_box({{0.0, -hy + t, hz}, {hx, t, hz}, 0.0});
    add_static_box({{hx - t, 0.0, hz}, {t, hy - 2.0 * t, hz}, 0.0});
    add_static_box({{-hx + t, 0.0, hz}, {t, hy - 2.0 * t, hz}, 0.0});
  }

  // What static-aware walks keep clear of: the boxes and the walls.
  {
    std::vector<BoxSpec> all_statics;
    for (const BodySnapshot& b : statics_) all_statics.push_back({b.center_m, b.half_extents_m, b.yaw_rad});
    static_clearance_ = std::make_unique<StaticClearance>(all_statics);
  }
  moving_.reserve(scenario.moving.size());
  for (size_t i = 0; i < scenario.moving.size(); ++i) {
    const MovingObstacleSpec& spec = scenario.moving[i];
    // The parser always sets a walk's seed; a hand-built Scenario may not.
    const uint64_t seed = spec.seed != 0 ? spec.seed : derive_seed(scenario.seed, kMovingSaltBase + i);
    Moving m{nullptr, nullptr, nullptr, spec.half_extents_m,
             MovingPath(spec, seed, spec.pass_through ? nullptr : static_clearance_.get()), spec.pass_through};
    tags_.push_back({BodyKind::kMoving, static_cast<int>(i)});
    m.tag = &tags_.back();
    m.body = dBodyCreate(ode_->world);
    dBodySetKinematic(m.body);
    dBodyDisable(m.body);  // asleep between contacts: see step()
    const Eigen::Vector2d p = m.path.position_m();
    dBodySetPosition(m.body, p.x(), p.y(), spec.half_extents_m.z());
    if (spec.social_force) {
      // An upright capsule: radius half_extents x, as tall as the box would be.
      const double radius = spec.half_extents_m.x();
      m.pedestrian = true;
      m.half_extents_m = {radius, radius, spec.half_extents_m.z()};
      m.walker = {p, Eigen::Vector2d::Zero(), radius};
      m.geom = dCreateCapsule(nullptr, radius, std::max(0.0, 2.0 * spec.half_extents_m.z() - 2.0 * radius));
    } else {
      m.geom = dCreateBox(nullptr, 2 * spec.half_extents_m.x(), 2 * spec.half_extents_m.y(),
                          2 * spec.half_extents_m.z());
    }
    ode_->loose_geoms.push_back(m.geom);
    dGeomSetBody(m.geom, m.body);
    dGeomSetData(m.geom, &tags_.back());
    dynamic_geoms_.push_back(m.geom);
    if (m.pedestrian) {
      has_pedestrians_ = true;
      max_pedestrian_radius_m_ = std::max(max_pedestrian_radius_m_, m.walker.radius_m);
    }
    moving_.push_back(std::move(m));
  }

  const RobotBodySpec& body = scenario.robot_body;
  robots_.reserve(scenario.robots.size());
  for (size_t i = 0; i < scenario.robots.size(); ++i) {
    const RobotSpec& spec = scenario.robots[i];
    Robot r;
    tags_.push_back({BodyKind::kRobot, static_cast<int>(i)});
    r.tag = &tags_.back();
    r.half_extents_m = body.half_extents_m;
    r.mass_kg = body.mass_kg;
    r.body = dBodyCreate(ode_->world);
    dMass mass;
    dMassSetBoxTotal(&mass, body.mass_kg, 2 * body.half_extents_m.x(), 2 * body.half_extents_m.y(),
                     2 * body.half_extents_m.z());
    dBodySetMass(r.body, &mass);
    r.izz = mass.I[10];  // row 2, column 2 of ODE's 3x4 inertia
    dBodySetGravityMode(r.body, 0);  // held on the floor plane, see step()
    dBodySetAutoDisableFlag(r.body, 0);
    dBodySetPosition(r.body, spec.start_m.x(), spec.start_m.y(), body.half_extents_m.z());
    set_yaw(r.body, spec.start_yaw_rad);
    r.geom = dCreateBox(nullptr, 2 * body.half_extents_m.x(), 2 * body.half_extents_m.y(),
                        2 * body.half_extents_m.z());
    ode_->loose_geoms.push_back(r.geom);
    dGeomSetBody(r.geom, r.body);
    dGeomSetData(r.geom, &tags_.back());
    dynamic_geoms_.push_back(r.geom);
    robots_.push_back(r);
  }

  // Sparse 4 m cells (the arena's size costs nothing), aligned as the dense
  // grid of earlier versions was: 20 m outside the arena's corner.
  constexpr double kAlignment_m = 20.0;
  grid_ = std::make_unique<BodyGrid>(
      Eigen::Vector2d(-0.5 * arena.size_x_m - kAlignment_m, -0.5 * arena.size_y_m - kAlignment_m), 4.0);
  std::vector<OrientedRect> static_rects;
  for (const BodySnapshot& b : statics_) {
    static_rects.push_back({b.center_m.head<2>(), b.half_extents_m.head<2>(), b.yaw_rad});
    static_circles_.push_back({b.center_m.x(), b.center_m.y(), static_rects.back().bounding_radius_m()});
  }
  grid_->set_static(static_rects);
  refresh_body_grid();
}

void World::refresh_body_grid() {
  dynamic_rects_.clear();
  dynamic_owners_.clear();
  dynamic_sights_.clear();
  for (const Moving& m : moving_) {
    const dReal* p = dBodyGetPosition(m.body);
    dynamic_rects_.push_back({{p[0], p[1]}, m.half_extents_m.head<2>(), 0.0});
    dynamic_owners_.push_back(-1);
    const Eigen::Vector3d center(p[0], p[1], p[2]);
    if (m.pedestrian) {
      // As the capsule geom was made: the cylinder's length halved.
      const double length_m = std::max(0.0, 2.0 * m.half_extents_m.z() - 2.0 * m.walker.radius_m);
      dynamic_sights_.push_back({true, {}, {center, m.walker.radius_m, 0.5 * length_m}, *m.tag});
    } else {
      dynamic_sights_.push_back({false, {center, ode_axis_x(dBodyGetRotation(m.body)), m.half_extents_m}, {}, *m.tag});
    }
  }
  for (const Robot& r : robots_) {
    const dReal* p = dBodyGetPosition(r.body);
    dynamic_rects_.push_back({{p[0], p[1]}, r.half_extents_m.head<2>(), yaw_of(r.body)});
    dynamic_owners_.push_back(r.tag->id);
    dynamic_sights_.push_back(
        {false, {{p[0], p[1], p[2]}, ode_axis_x(dBodyGetRotation(r.body)), r.half_extents_m}, {}, *r.tag});
  }
  grid_->set_dynamic(dynamic_rects_, dynamic_owners_);
  dynamic_circles_.clear();
  for (const OrientedRect& rect : dynamic_rects_) {
    dynamic_circles_.push_back({rect.center_m.x(), rect.center_m.y(), rect.bounding_radius_m()});
  }
}

World::~World() = default;

int World::robot_count() const { return static_cast<int>(robots_.size()); }

void World::add_static_box(const BoxSpec& box) {
  tags_.push_back({BodyKind::kStatic, static_cast<int>(statics_.size())});
  dGeomID geom = dCreateBox(nullptr, 2 * box.half_extents_m.x(), 2 * box.half_extents_m.y(),
                            2 * box.half_extents_m.z());
  ode_->loose_geoms.push_back(geom);
  static_geoms_.push_back(geom);
  dGeomSetPosition(geom, box.center_m.x(), box.center_m.y(), box.center_m.z());
  dMatrix3 rotation;
  dRFromAxisAndAngle(rotation, 0.0, 0.0, 1.0, box.yaw_rad);
  dGeomSetRotation(geom, rotation);
  dGeomSetData(geom, &tags_.back());
  statics_.push_back({tags_.back(), box.center_m, box.yaw_rad, box.half_extents_m});
  static_aabbs_.emplace_back();
  dGeomGetAABB(geom, static_aabbs_.back().data());
  static_sights_.push_back({box.center_m, ode_axis_x(dGeomGetRotation(geom)), box.half_extents_m});
}

void World::set_robot_input(int robot_id, const RobotInput& input) {
  robots_.at(static_cast<size_t>(robot_id)).input = input;
}

void World::apply_velocity_motor(Robot& r) {
  const dReal* v = dBodyGetLinearVel(r.body);
  const dReal* w = dBodyGetAngularVel(r.body);
  const double yaw = yaw_of(r.body);
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const BodyMotion now{c * v[0] + s * v[1], -s * v[0] + c * v[1], w[2]};
  const MotorParams params{r.mass_kg, r.izz, r.half_extents_m.x(), kRobotMaxForce_n, kVelocityTimeConstant_s,
                           kRobotAngularDamping};
  const MotorForces f = velocity_motor(params, now, r.input.v_mps, r.input.w_radps, dt_s_);
  dBodyAddRelForce(r.body, f.forward_force_n, f.lateral_force_n, 0.0);
  dBodyAddRelForceAtRelPos(r.body, 0.0, f.turn_force_n, 0.0, r.half_extents_m.x(), 0.0, 0.0);
}

struct World::PairContacts {
  dGeomID other{nullptr};
  const BodyTag* other_tag{nullptr};
  int count{0};
  bool robot_drove_in{false};
  bool other_drove_in{false};  // when the other is a robot
  std::array<dContact, kMaxContacts> contact{};
};

void World::find_contacts() {
  // ODE computes a geom's pose and box lazily on first use: done here, so the
  // robots' jobs below only read the geoms they share.
  dynamic_aabbs_.resize(dynamic_geoms_.size());
  for (size_t k = 0; k < dynamic_geoms_.size(); ++k) dGeomGetAABB(dynamic_geoms_[k], dynamic_aabbs_[k].data());
  found_contacts_.resize(robots_.size());
  pool_.for_each(robot_count(), [&](int robot, int worker) {
    const size_t i = static_cast<size_t>(robot);
    const Robot& r = robots_[i];
    Probe& probe = probes_[static_cast<size_t>(worker)];
    std::vector<PairContacts>& found = found_contacts_[i];
    found.clear();
    const std::array<double, 6>& mine = dynamic_aabbs_[moving_.size() + i];
    // Moving obstacles are filed where they stood after the last step: widen
    // the box by more than any of them moves in one.
    const Eigen::Vector2d slack = Eigen::Vector2d::Constant(kMovingSlack_m);
    grid_->candidates(Eigen::Vector2d(mine[0], mine[2]) - slack, Eigen::Vector2d(mine[1], mine[3]) + slack,
                      probe.statics, probe.dynamics, probe.scratch);
    const auto collide = [&](dGeomID other, const std::array<double, 6>& box) {
      // Boxes apart have no contact: ODE's spaces test the same before dCollide.
      if (mine[0] > box[1] || box[0] > mine[1] || mine[2] > box[3] || box[2] > mine[3] || mine[4] > box[5] ||
          box[4] > mine[5]) {
        return;
      }
      PairContacts pair;
      pair.count = dCollide(r.geom, other, kMaxContacts, &pair.contact[0].geom, sizeof(dContact));
      if (pair.count == 0) return;
      pair.other = other;
      pair.other_tag = static_cast<const BodyTag*>(dGeomGetData(other));
      // ODE's normal points into the first geom: out of the robot it is -normal,
      // out of the other +normal.
      pair.robot_drove_in = drove_in(r.geom, pair.contact.data(), pair.count, -1.0);
      if (pair.other_tag->kind == BodyKind::kRobot) {
        pair.other_drove_in = drove_in(other, pair.contact.data(), pair.count, 1.0);
      }
      found.push_back(pair);
    };
    for (int k : probe.statics) collide(static_geoms_[static_cast<size_t>(k)], static_aabbs_[static_cast<size_t>(k)]);
    for (int k : probe.dynamics) {
      // A pair of robots is found once, by the lower id.
      const size_t index = static_cast<size_t>(k);
      if (index >= moving_.size() && index - moving_.size() <= i) continue;
      collide(dynamic_geoms_[index], dynamic_aabbs_[index]);
    }
  });
}

bool World::moving_blocked(size_t index) {
  const Moving& self = moving_[index];
  const OrientedRect now{self.path.position_m(), self.half_extents_m.head<2>(), 0.0};
  const OrientedRect next{self.path.peek(dt_s_), now.half_extents_m, 0.0};
  // The grid holds positions from the start of the step; nobody moves 1 m in one.
  const Eigen::Vector2d reach = now.half_extents_m + Eigen::Vector2d::Constant(1.0);
  grid_->candidates(next.center_m - reach, next.center_m + reach, near_statics_, near_dynamics_);
  for (int k : near_dynamics_) {
    const size_t j = static_cast<size_t>(k);
    if (j >= moving_.size() || j == index) continue;  // robots and itself
    const Moving& other = moving_[j];
    const OrientedRect there{other.path.position_m(), other.half_extents_m.head<2>(), 0.0};
    if (!rects_overlap(next, there)) continue;
    // Already overlapping (placed so, or a blind one ran in): moving apart is allowed.
    if (rects_overlap(now, there) && (next.center_m - there.center_m).norm() >= (now.center_m - there.center_m).norm()) {
      continue;
    }
    return true;
  }
  return false;
}

// The pedestrians' scratch, made on the first step with pedestrians.
struct World::Crowd {
  PedestrianNeighbours neighbours{kPedestrianReach_m, SocialForceParams{}.step_time_s};
  std::vector<size_t> moving_index;  // walker -> moving index
  std::vector<int> walker_of;        // moving index -> walker, -1 for no pedestrian
  std::vector<PedestrianState> walkers;
  std::vector<PedestrianNeighbours::Body> bodies;  // robots and the other moving obstacles
  // Per worker of the world's pool: each walker's force is its own job.
  struct Worker {
    Surroundings around;
    std::vector<int> near;
    PedestrianNeighbours::Scratch scratch;
  };
  std::vector<Worker> workers;
};

// A grouped pedestrian's group: [first, end) of the moving obstacles, clamped
// (--moving may cut a group short); alone: [index, index + 1).
std::pair<size_t, size_t> World::group_of(size_t index) const {
  const MovingObstacleSpec& spec = scenario_.moving[index];
  if (spec.group_leader < 0 || static_cast<size_t>(spec.group_leader) > index) return {index, index + 1};
  const size_t first = static_cast<size_t>(spec.group_leader);
  return {first, std::min(moving_.size(), first + static_cast<size_t>(std::max(1, spec.group_size)))};
}

void World::pedestrian_accelerations() {
  SocialForceParams params;
  params.robot_sidestep = scenario_.pedestrians.robot_sidestep;
  if (!crowd_) {
    crowd_ = std::make_unique<Crowd>();
    std::vector<OrientedRect> rects;
    std::vector<double> bottoms;
    for (const BodySnapshot& b : statics_) {
      rects.push_back({b.center_m.head<2>(), b.half_extents_m.head<2>(), b.yaw_rad});
      bottoms.push_back(b.center_m.z() - b.half_extents_m.z());
    }
    crowd_->neighbours.set_statics(rects, bottoms);
    crowd_->walker_of.assign(moving_.size(), -1);
    for (size_t i = 0; i < moving_.size(); ++i) {
      if (!moving_[i].pedestrian) continue;
      crowd_->walker_of[i] = static_cast<int>(crowd_->moving_index.size());
      crowd_->moving_index.push_back(i);
    }
  }
  Crowd& c = *crowd_;
  c.walkers.clear();
  for (size_t i : c.moving_index) c.walkers.push_back(moving_[i].walker);
  c.bodies.clear();
  for (size_t j = 0; j < dynamic_rects_.size(); ++j) {
    if (j < moving_.size() && moving_[j].pedestrian) continue;
    c.bodies.push_back({dynamic_rects_[j], j >= moving_.size()});
  }
  c.neighbours.update(c.walkers, c.bodies);
  c.workers.resize(static_cast<size_t>(pool_.size()));
  // Every force is read from the state at the start of the step and written to
  // its own walker: any split over the threads gives the serial loop's bits.
  pool_.for_each(static_cast<int>(c.walkers.size()), [&](int walker, int worker) {
    const size_t w = static_cast<size_t>(walker);
    Crowd::Worker& mine = c.workers[static_cast<size_t>(worker)];
    Surroundings& around = mine.around;
    const size_t i = c.moving_index[w];
    Moving& m = moving_[i];
    c.neighbours.gather(w, 2.0 * m.half_extents_m.z(), *grid_, scenario_.pedestrians.sees_robots, around, mine.near,
                        mine.scratch);
    around.group.clear();
    const auto [first, end] = group_of(i);
    for (size_t k = first; k < end; ++k) {
      if (k != i && moving_[k].pedestrian) around.group.push_back(moving_[k].walker.position_m);
    }
    // A group walks to its first member's targets.
    const Eigen::Vector2d target = moving_[first].path.target_m();
    m.acceleration_mps2 = social_force(m.walker, target, scenario_.moving[i].speed_mps, around, params).total();
  });
}

void World::step() {
  // Pedestrians: every force from the state at the start of the step (the
  // order cannot matter), then integrated in index order below.
  if (has_pedestrians_) pedestrian_accelerations();
  for (size_t i = 0; i < moving_.size(); ++i) {
    Moving& m = moving_[i];
    const Eigen::Vector2d now = m.path.position_m();
    dBodySetPosition(m.body, now.x(), now.y(), m.half_extents_m.z());
    if (m.pedestrian) {
      integrate_pedestrian(m.walker, m.acceleration_mps2, scenario_.moving[i].speed_mps, dt_s_);
      m.path.set_position(m.walker.position_m);
      const size_t first = group_of(i).first;
      if (first == i) {
        m.path.retarget_within(kPedestrianArrival_m);
      } else if ((moving_[first].path.target_m() - m.walker.position_m).norm() <= kPedestrianArrival_m) {
        moving_[first].path.retarget();  // a member arrived: the group takes the next target
      }
      dBodySetLinearVel(m.body, m.walker.velocity_mps.x(), m.walker.velocity_mps.y(), 0.0);
      continue;
    }
    if (!m.pass_through && moving_blocked(i)) {
      m.path.hold();
      m.waited_s += dt_s_;
      if (m.waited_s >= kGiveWayAfter_s) {
        m.path.turn_back();
        m.waited_s = 0.0;
      }
    } else {
      m.path.advance(dt_s_);
      m.waited_s = 0.0;
    }
    const Eigen::Vector2d v = m.path.velocity_mps();
    dBodySetLinearVel(m.body, v.x(), v.y(), 0.0);
  }
  for (Robot& r : robots_) {
    const RobotInput& in = r.input;
    const dReal* v = dBodyGetLinearVel(r.body);
    const dReal* w = dBodyGetAngularVel(r.body);
    if (in.velocity) {
      apply_velocity_motor(r);
    } else {
      dBodyAddRelForce(r.body, in.forward_force_n, 0.0, 0.0);
      dBodyAddRelForceAtRelPos(r.body, 0.0, in.turn_force_n, 0.0, r.half_extents_m.x(), 0.0, 0.0);
      const double c = in.linear_damping * r.mass_kg;
      dBodyAddForce(r.body, -c * v[0], -c * v[1], 0.0);
    }
    dBodyAddTorque(r.body, 0.0, 0.0, -kRobotAngularDamping * r.izz * w[2]);
  }
  find_contacts();
  // Joints in robot order, each robot's pairs in the order found: whatever
  // thread found them, ODE gets the same constraints in the same order.
  contacts_.begin_tick();
  for (size_t i = 0; i < robots_.size(); ++i) {
    const Robot& r = robots_[i];
    for (const PairContacts& pair : found_contacts_[i]) {
      contacts_.touch(r.tag->id, *pair.other_tag, pair.robot_drove_in);
      if (pair.other_tag->kind == BodyKind::kRobot) contacts_.touch(pair.other_tag->id, *r.tag, pair.other_drove_in);
      for (int k = 0; k < pair.count; ++k) {
        dContact contact = pair.contact[static_cast<size_t>(k)];
        contact.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
        contact.surface.mu = kContactFriction;
        contact.surface.soft_erp = 0.5;
        contact.surface.soft_cfm = 1e-5;
        dJointID joint = dJointCreateContact(ode_->world, ode_->contacts, &contact);
        dJointAttach(joint, r.body, dGeomGetBody(pair.other));
      }
    }
  }
  collisions_ = contacts_.end_tick();
  // Quick step reorders constraints with ODE's one process-wide random
  // generator: each world keeps its own state of it, so worlds stepped side
  // by side in one process (tests, benchmarks) are each as if alone.
  dRandSetSeed(ode_rand_seed_);
  dWorldQuickStep(ode_->world, dt_s_);
  ode_rand_seed_ = dRandGetSeed();
  // Moving obstacles sleep in ODE (every lone enabled body would be an island
  // of its own, a thousand islands a step): a contact joint with a robot wakes
  // one into the robot's island, where ODE steps it; the others move here,
  // as ODE would have moved them.
  for (Moving& m : moving_) {
    if (!dBodyIsEnabled(m.body)) {
      const dReal* p = dBodyGetPosition(m.body);
      const dReal* v = dBodyGetLinearVel(m.body);
      dBodySetPosition(m.body, p[0] + dt_s_ * v[0], p[1] + dt_s_ * v[1], p[2] + dt_s_ * v[2]);
    }
    dBodyDisable(m.body);
  }
  dJointGroupEmpty(ode_->contacts);
  // Hold robots upright on the floor: keep yaw and planar motion only (as ODE's
  // plane-2D demo does after its joint), whatever hit them.
  for (Robot& r : robots_) {
    const dReal* p = dBodyGetPosition(r.body);
    dBodySetPosition(r.body, p[0], p[1], r.half_extents_m.z());
    set_yaw(r.body, yaw_of(r.body));
    const dReal* v = dBodyGetLinearVel(r.body);
    dBodySetLinearVel(r.body, v[0], v[1], 0.0);
    const dReal* w = dBodyGetAngularVel(r.body);
    dBodySetAngularVel(r.body, 0.0, 0.0, w[2]);
  }
  refresh_body_grid();
  sim_time_s_ += dt_s_;
}

RobotPose World::robot_pose(int robot_id) const {
  const Robot& r = robots_.at(static_cast<size_t>(robot_id));
  const dReal* p = dBodyGetPosition(r.body);
  const dReal* v = dBodyGetLinearVel(r.body);
  const dReal* w = dBodyGetAngularVel(r.body);
  return {{p[0], p[1]}, p[2], yaw_of(r.body), {v[0], v[1]}, w[2]};
}

void World::cast_rays(int robot_id, std::vector<RayHit>& hits) {
  cast_rays_with(robot_id, hits, probes_[0]);
}

void World::cast_rays_all(std::vector<std::vector<RayHit>>& hits) {
  hits.resize(robots_.size());
  pool_.for_each(robot_count(), [&](int i, int worker) {
    cast_rays_with(i, hits[static_cast<size_t>(i)], probes_[static_cast<size_t>(worker)]);
  });
}

void World::clearance_all(std::vector<double>& clearances) const {
  clearances.resize(robots_.size());
  pool_.for_each(robot_count(), [&](int i, int worker) {
    const Robot& self = robots_[static_cast<size_t>(i)];
    const RobotPose pose = robot_pose(i);
    clearances[static_cast<size_t>(i)] = grid_->clearance_m(
        {pose.position_m, self.half_extents_m.head<2>(), pose.yaw_rad}, i, probes_[static_cast<size_t>(worker)].scratch);
  });
}

void World::cast_rays_with(int robot_id, std::vector<RayHit>& hits, Probe& probe) const {
  const size_t self = moving_.size() + static_cast<size_t>(robot_id);  // the robot's dynamic index
  const OrientedRect& hull = dynamic_rects_.at(self);
  const auto& rays = scenario_.sensors.rays;
  hits.resize(rays.size());
  const Eigen::Vector2d from = hull.center_m;
  HorizontalRay ray{{from.x(), from.y(), scenario_.sensors.height_m}, {}, 0.0};
  for (size_t i = 0; i < rays.size(); ++i) {
    const double reach = rays[i].max_range_m;
    ray.direction = ray_direction(hull.yaw_rad + rays[i].angle_rad);
    ray.length_m = reach;
    // Only a body whose footprint's bounding circle the ray's floor trace
    // meets can be hit: the others skip the exact test.
    const Eigen::Vector2d along = reach * ray.direction;
    const double length2 = std::max(along.squaredNorm(), 1e-300);
    const auto may_hit = [&](const Eigen::Vector3d& circle) {
      const Eigen::Vector2d c = circle.head<2>() - from;
      const double t = std::clamp(c.dot(along) / length2, 0.0, 1.0);
      const double reach_m = circle.z() * (1.0 + 1e-9) + 1e-6;
      return (c - t * along).squaredNorm() <= reach_m * reach_m;
    };
    // The nearest hit short of the range; of hits at the same distance, a
    // static body before a moving one or a robot, then the lower index (not
    // the order the grid offers them in).
    RayHit& best = hits[i];
    best = {reach, false, {}};
    size_t best_rank = 0;
    const auto take = [&](const std::optional<double>& d, size_t rank, const BodyTag& tag) {
      if (d && (*d < best.range_m || (best.hit && *d == best.range_m && rank < best_rank))) {
        best = {*d, true, tag};
        best_rank = rank;
      }
    };
    const auto offer = [&](bool is_static, int k) {
      const size_t j = static_cast<size_t>(k);
      if (is_static) {
        if (may_hit(static_circles_[j])) take(ray_box_distance_m(ray, static_sights_[j]), j, statics_[j].tag);
        return;
      }
      if (j == self || !may_hit(dynamic_circles_[j])) return;  // a robot's rays never hit itself
      const DynamicSight& body = dynamic_sights_[j];
      take(body.is_capsule ? ray_capsule_distance_m(ray, body.capsule) : ray_box_distance_m(ray, body.box),
           statics_.size() + j, body.tag);
    };
    // The cells nearest the robot first: once a hit is nearer than the cells ahead, they cannot matter.
    grid_->along_segment(from, ray.direction, reach, probe.scratch, offer,
                         [&](double ahead_m) { return best.hit && best.range_m < ahead_m; });
  }
}

double World::clearance_m(int robot_id) const {
  const Robot& self = robots_.at(static_cast<size_t>(robot_id));
  const RobotPose pose = robot_pose(robot_id);
  return grid_->clearance_m({pose.position_m, self.half_extents_m.head<2>(), pose.yaw_rad}, robot_id);
}

bool World::is_pedestrian(int moving_index) const {
  return moving_.at(static_cast<size_t>(moving_index)).pedestrian;
}

Eigen::Vector2d World::moving_velocity_mps(int moving_index) const {
  const Moving& m = moving_.at(static_cast<size_t>(moving_index));
  return m.pedestrian ? m.walker.velocity_mps : m.path.velocity_mps();
}

void World::tracked_moving(std::vector<TrackedBody>& out) const {
  out.clear();
  for (size_t i = 0; i < moving_.size(); ++i) {
    const Moving& m = moving_[i];
    const dReal* p = dBodyGetPosition(m.body);
    out.push_back({m.pedestrian ? protocol::BodyKind::kPedestrian : protocol::BodyKind::kMoving,
                   {p[0], p[1]},
                   moving_velocity_mps(static_cast<int>(i)),
                   m.pedestrian ? m.walker.radius_m : m.half_extents_m.head<2>().norm()});
  }
}

void World::pedestrians_near(int robot_id, double within_m, std::vector<std::pair<int, double>>& out) const {
  out.clear();
  if (!has_pedestrians_) return;
  const Robot& r = robots_.at(static_cast<size_t>(robot_id));
  const dReal* p = dBodyGetPosition(r.body);
  const OrientedRect hull{{p[0], p[1]}, r.half_extents_m.head<2>(), yaw_of(r.body)};
  const Eigen::Vector2d reach = aabb_half_extents_m(hull) + Eigen::Vector2d::Constant(within_m + 1.0);
  std::vector<int> statics;
  std::vector<int> dynamics;
  grid_->candidates(hull.center_m - reach, hull.center_m + reach, statics, dynamics);
  std::sort(dynamics.begin(), dynamics.end());
  for (int k : dynamics) {
    const size_t j = static_cast<size_t>(k);
    if (j >= moving_.size() || !moving_[j].pedestrian) continue;
    const Moving& m = moving_[j];
    const double gap = std::max(0.0, signed_distance_m(hull, m.walker.position_m) - m.walker.radius_m);
    if (gap <= within_m) out.emplace_back(static_cast<int>(j), gap);
  }
}

void World::snapshot(std::vector<BodySnapshot>& bodies) const {
  bodies.assign(statics_.begin(), statics_.end());
  append_moving(bodies);
}

void World::snapshot_moving(std::vector<BodySnapshot>& bodies) const {
  bodies.clear();
  append_moving(bodies);
}

void World::append_moving(std::vector<BodySnapshot>& bodies) const {
  for (const Moving& m : moving_) {
    const dReal* p = dBodyGetPosition(m.body);
    bodies.push_back({*m.tag, {p[0], p[1], p[2]}, 0.0, m.half_extents_m});
  }
  for (const Robot& r : robots_) {
    const dReal* p = dBodyGetPosition(r.body);
    bodies.push_back({*r.tag, {p[0], p[1], p[2]}, yaw_of(r.body), r.half_extents_m});
  }
}

}  // namespace fleet::sim
