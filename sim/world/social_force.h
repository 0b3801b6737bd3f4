// The social force model of pedestrian motion (Helbing and Molnar 1995,
// "Social force model for pedestrian dynamics", Phys. Rev. E 51, 4282): a
// pedestrian accelerates towards its goal at its desired speed with a
// relaxation time, and is repelled by other pedestrians and by obstacles
// through exponential potentials of the distance. Parameters are Helbing and
// Molnar's (V0 = 2.1 m^2/s^2, sigma = 0.3 m, U0 = 10 m^2/s^2, R = 0.2 m,
// tau = 0.5 s, step time 2 s, field of view 2 phi = 200 deg with weight
// c = 0.5 behind). Another pedestrian's potential is their elliptical one
// (stretched along its step, so people anticipate where others walk), of the
// ellipse's semi-minor axis less both bodies' radii (the model's pedestrians
// are points; ours have a body). Robots repel with the pedestrian potential
// of the gap to their hull (circular: a robot's step is not anticipated) and
// make a walker facing one step to its right (robot_sidestep, ours), boxes and walls with the wall potential of the gap to their nearest point.
// Members of a group also feel the group force of Moussaid, Perozo, Garnier,
// Helbing and Theraulaz (2010, "The walking behaviour of pedestrian social
// groups and its impact on crowd dynamics", PLoS ONE 5(4): e10047): a gaze
// term that slows a member whose group's centre of mass lies outside its
// field of view, an attraction to the centre of mass beyond a threshold, and
// a repulsion from members that come too close (their beta1 = 4, beta2 = 3,
// beta3 = 1, vision half-angle 90 deg). Pure: no state, no I/O; the world
// integrates the result.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "sim/geometry/planar_geometry.h"

namespace fleet::sim {

struct SocialForceParams {
  double relaxation_time_s{0.5};     // tau
  double step_time_s{2.0};           // delta t of the elliptical potential
  double pedestrian_v0_m2ps2{2.1};   // V0: strength of the pedestrian (and robot) potential
  double pedestrian_sigma_m{0.3};    // sigma: its range
  double wall_u0_m2ps2{10.0};        // U0: strength of the wall potential
  double wall_r_m{0.2};              // R: its range
  double view_half_angle_rad{1.7453292519943295};  // phi = 100 deg
  double behind_weight{0.5};         // c: weight of what lies outside the field of view
  double max_speed_factor{1.3};      // speed cap: factor x desired speed
  // Ours, not Helbing and Molnar's: a robot's push against the walking
  // direction also pushes this many times as hard to the walker's right (it
  // steps aside to pass on the right); 0: their plain potential.
  double robot_sidestep{5.0};
  // Moussaid et al. 2010's group force.
  double group_gaze_beta1_per_s{4.0};            // beta1 [1/(s rad)]: gaze, times the head rotation and speed
  double group_attraction_beta2_mps2{3.0};       // beta2: pull to the centre of mass
  double group_repulsion_beta3_mps2{1.0};        // beta3: push from a member too close
  double group_vision_half_angle_rad{1.5707963267948966};  // 90 deg: how far the head turns freely
  double group_repulsion_gap_m{0.5};             // d: members closer than this (body to body) repel
};

struct PedestrianState {
  Eigen::Vector2d position_m{Eigen::Vector2d::Zero()};
  Eigen::Vector2d velocity_mps{Eigen::Vector2d::Zero()};
  double radius_m{0.25};
};

// What one pedestrian feels this step.
struct Surroundings {
  std::vector<PedestrianState> pedestrians;  // the others (not itself)
  std::vector<OrientedRect> robots;          // empty when the crowd does not see robots
  std::vector<OrientedRect> walls;           // static boxes, walls, other (non-pedestrian) obstacles
  std::vector<Eigen::Vector2d> group;        // positions of the other members of its group (empty: alone)
};

struct SocialForce {
  Eigen::Vector2d goal{Eigen::Vector2d::Zero()};
  Eigen::Vector2d pedestrians{Eigen::Vector2d::Zero()};
  Eigen::Vector2d robots{Eigen::Vector2d::Zero()};
  Eigen::Vector2d walls{Eigen::Vector2d::Zero()};
  Eigen::Vector2d group{Eigen::Vector2d::Zero()};
  Eigen::Vector2d total() const { return goal + pedestrians + robots + walls + group; }
};

// Acceleration terms [m/s^2] on `self`, walking to `goal_m` at `desired_speed_mps`.
SocialForce social_force(const PedestrianState& self, const Eigen::Vector2d& goal_m, double desired_speed_mps,
                         const Surroundings& around, const SocialForceParams& params = {});

// Moussaid et al. 2010's group force on `self` walking along `heading` (any
// length; zero: no gaze term), its group's other members at `others`:
//   gaze       -beta1 alpha v, alpha = max(0, angle(heading, centre - x) - 90 deg);
//   attraction  beta2 (centre - x) / |centre - x| when |centre - x| > (N - 1) / 2 m;
//   repulsion   beta3 (x - x_k) / |x - x_k| for each member whose body is closer than d;
// centre the centre of mass of the N members (self included). Bodies of radius self.radius_m.
Eigen::Vector2d group_force(const PedestrianState& self, const Eigen::Vector2d& heading,
                            const std::vector<Eigen::Vector2d>& others, const SocialForceParams& params = {});

// Explicit Euler step: v += a dt, capped at max_speed_factor x desired speed, then x += v dt.
void integrate_pedestrian(PedestrianState& self, const Eigen::Vector2d& acceleration_mps2,
                          double desired_speed_mps, double dt_s, const SocialForceParams& params = {});

// The point of `rect` nearest to `point_m` (on its boundary when the point is inside).
Eigen::Vector2d nearest_point_on_rect(const OrientedRect& rect, const Eigen::Vector2d& point_m);

}  // namespace fleet::sim
