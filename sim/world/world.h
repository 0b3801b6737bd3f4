// The ODE world of one run: floor, walls, static boxes, kinematic moving
// obstacles and upright robot boxes driven by planar forces. No globals, no
// I/O, no clock: the caller steps it.
//
// One step (fixed order, what makes runs reproducible):
//   move kinematic obstacles -> apply robot forces in id order -> collide
//   -> quick step -> clear contacts -> hold robots upright on the floor
//   -> file the moved bodies in the grid.
// Sensing (cast_rays) and clearance are queries between steps.
//
// Threads: a World made with threads > 1 owns a pool (common/thread_pool.h)
// and answers the per-robot queries for every robot at once on it
// (cast_rays_all, clearance_all): each worker has its own grid scratch, each
// robot's answer is written at its index, so the results are the same bits as
// the serial loop's. Inside the step the pedestrians' forces and the contact
// search use the pool the same way; joints and ODE's quick step stay serial.
//
// Rays do not use ODE: every body is upright (boxes turned about the
// vertical, pedestrians' upright capsules) and every ray horizontal, so they
// are cast with our own geometry (sim/geometry/upright_ray.h, ODE's
// semantics and distances) against the poses ODE left after the last step,
// read once per step. The queries share no state and scale over the pool.
//
// Broad phase: no geom is in an ODE space; every body is in a BodyGrid,
// which finds the bodies along every ray (its cells nearest first) and the
// candidates of every contact of a robot (static boxes, moving obstacles,
// pedestrians, other robots), so neither grows with the number of bodies.
// It is sparse: nothing in the world is sized by the arena's area. Moving
// obstacles are kinematic ODE bodies kept disabled (a contact wakes one into
// its robot's island); the world moves the others itself.
#pragma once

#include <array>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "sim/scenario/scenario.h"
#include "common/thread_pool.h"
#include "sim/world/body_tag.h"
#include "sim/world/body_grid.h"
#include "sim/world/contact_tracker.h"
#include "sim/world/moving_path.h"
#include "sim/world/neighbour_sensor.h"
#include "sim/scenario/static_clearance.h"
#include "sim/geometry/planar_geometry.h"
#include "sim/geometry/upright_ray.h"

struct dxGeom;  // ODE's geom, kept out of this header

namespace fleet::sim {

// What the world does with a robot until the next command: forces in the
// robot frame (forward at the centre, lateral at the front lever), or, with
// `velocity` set, a velocity its motor tracks (sim/world/velocity_motor.h; the
// forces and the damping are then unused).
struct RobotInput {
  double forward_force_n{};
  double turn_force_n{};
  double linear_damping{};  // [1/s]: damping force = -linear_damping * mass * velocity
  bool velocity{false};
  double v_mps{};           // forward speed the motor tracks [m/s]
  double w_radps{};         // yaw rate the motor tracks [rad/s], CCW positive
};

// The input that holds a robot still (reached, lost, missed deadline).
RobotInput brake_input();

struct RobotPose {
  Eigen::Vector2d position_m{Eigen::Vector2d::Zero()};
  double z_m{};
  double yaw_rad{};
  Eigen::Vector2d velocity_mps{Eigen::Vector2d::Zero()};  // world frame
  double yaw_rate_radps{};
};

struct RayHit {
  double range_m{};   // from the robot centre; max range when nothing hit
  bool hit{};
  BodyTag what;       // valid when hit
};

struct BodySnapshot {
  BodyTag tag;
  Eigen::Vector3d center_m{Eigen::Vector3d::Zero()};
  double yaw_rad{};
  Eigen::Vector3d half_extents_m{Eigen::Vector3d::Zero()};
};

// Angular damping the world always applies to robots, the thesis'
// angularDamping 1.5 [1/s]: torque = -1.5 * Izz * yaw_rate.
inline constexpr double kRobotAngularDamping = 1.5;

class World {
 public:
  // `threads` >= 1 workers for the *_all queries (1: no thread is started).
  explicit World(const Scenario& scenario, int threads = 1);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  int robot_count() const;
  double dt_s() const { return dt_s_; }
  double sim_time_s() const { return sim_time_s_; }
  const Scenario& scenario() const { return scenario_; }

  // Held until changed; applied at every step.
  void set_robot_input(int robot_id, const RobotInput& input);
  void step();

  RobotPose robot_pose(int robot_id) const;
  // True ranges of every ray of the robot's sensor layout (no noise), in
  // layout order: the nearest body closer than the ray's range (never the
  // robot itself); of bodies at the same distance, a static one before a
  // moving obstacle or a robot, then the lower index.
  void cast_rays(int robot_id, std::vector<RayHit>& hits);
  // Smallest distance from the robot's hull to any other body, seen from above.
  double clearance_m(int robot_id) const;
  // cast_rays and clearance_m of every robot, on the world's threads:
  // hits[i] and clearances[i] are robot i's (resized to robot_count()).
  void cast_rays_all(std::vector<std::vector<RayHit>>& hits);
  void clearance_all(std::vector<double>& clearances) const;
  // The world's pool, for a caller's own per-robot work between steps (a
  // job must write only its own index's results).
  common::ThreadPool& pool() const { return pool_; }
  int threads() const { return pool_.size(); }
  // Collisions that began in the last step.
  const std::vector<Collision>& collisions() const { return collisions_; }

  // Every body: the statics, then moving obstacles, then robots.
  void snapshot(std::vector<BodySnapshot>& bodies) const;
  // What never moves (walls, static boxes), and what moves (the rest of snapshot()).
  const std::vector<BodySnapshot>& statics() const { return statics_; }
  void snapshot_moving(std::vector<BodySnapshot>& bodies) const;

  // Pedestrians are moving obstacles (BodyKind::kMoving, so rays and
  // contacts see them as such) driven by the social force model.
  bool has_pedestrians() const { return has_pedestrians_; }
  bool is_pedestrian(int moving_index) const;
  Eigen::Vector2d moving_velocity_mps(int moving_index) const;
  // Every moving obstacle and pedestrian as the neighbour sensor's tracker
  // reports it (world frame), in index order.
  void tracked_moving(std::vector<TrackedBody>& out) const;
  // (moving index, gap) of the pedestrians whose body lies within `within_m`
  // of the robot's hull (gap 0 when touching), in index order.
  void pedestrians_near(int robot_id, double within_m, std::vector<std::pair<int, double>>& out) const;

 private:
  struct Ode;
  struct Robot;
  struct Moving;
  struct Crowd;
  // What one query thread works with (a cache line of its own: the threads
  // write theirs at every query).
  struct alignas(64) Probe {
    BodyGrid::Scratch scratch;
    std::vector<int> statics;   // candidates of a contact query
    std::vector<int> dynamics;
  };
  struct PairContacts;  // one robot's contacts with one other body in a step
  // What a ray sees of a moving obstacle or a robot.
  struct DynamicSight {
    bool is_capsule{false};  // pedestrians
    UprightBox box;
    UprightCapsule capsule;
    BodyTag tag;
  };

  // Every robot's contacts of this step into found_contacts_, on the pool:
  // with the static boxes, then the moving obstacles and the robots of higher
  // id, each in the order the grid lists them (the same for any thread count).
  void find_contacts();
  void apply_velocity_motor(Robot& r);
  void add_static_box(const BoxSpec& box);
  void append_moving(std::vector<BodySnapshot>& bodies) const;
  void refresh_body_grid();
  // Whether moving obstacle `index`'s next step would run into another moving obstacle.
  bool moving_blocked(size_t index);
  void pedestrian_accelerations();
  std::pair<size_t, size_t> group_of(size_t moving_index) const;
  void cast_rays_with(int robot_id, std::vector<RayHit>& hits, Probe& probe) const;

  Scenario scenario_;
  double dt_s_;
  double sim_time_s_{0.0};
  unsigned long ode_rand_seed_{0};  // ODE's generator as this world left it (0: as ODE starts)
  std::unique_ptr<Ode> ode_;
  std::vector<BodyTag> tags_;  // geom data points into this: reserved up front, never reallocated
  std::vector<Robot> robots_;
  std::unique_ptr<StaticClearance> static_clearance_;  // boxes and walls, for static-aware walks
  std::vector<Moving> moving_;
  bool has_pedestrians_{false};
  double max_pedestrian_radius_m_{0.0};
  std::unique_ptr<Crowd> crowd_;  // the pedestrians' neighbourhoods, made on the first step with pedestrians
  std::vector<BodySnapshot> statics_;
  std::vector<dxGeom*> static_geoms_;   // grid static index -> geom
  std::vector<dxGeom*> dynamic_geoms_;  // grid dynamic index -> geom: moving obstacles, then robots
  std::unique_ptr<BodyGrid> grid_;
  std::vector<OrientedRect> dynamic_rects_;  // reused every step
  std::vector<Eigen::Vector3d> static_circles_;   // per grid index: footprint centre x, y and bounding radius
  std::vector<Eigen::Vector3d> dynamic_circles_;
  std::vector<UprightBox> static_sights_;     // per grid static index: what rays see
  std::vector<DynamicSight> dynamic_sights_;  // per grid dynamic index, refreshed every step
  std::vector<int> dynamic_owners_;
  std::vector<int> near_statics_;            // query scratch, reused
  std::vector<int> near_dynamics_;
  std::vector<std::vector<PairContacts>> found_contacts_;  // per robot, refilled every step
  std::vector<std::array<double, 6>> static_aabbs_;   // ODE's boxes (min x, max x, min y, ...) per grid index
  std::vector<std::array<double, 6>> dynamic_aabbs_;  // refreshed every step
  mutable common::ThreadPool pool_;
  mutable std::vector<Probe> probes_;  // one per worker of pool_
  ContactTracker contacts_;  // episodes end after 0.5 s apart at 60 Hz
  std::vector<Collision> collisions_;
};

}  // namespace fleet::sim
