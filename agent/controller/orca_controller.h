// ORCA (`--controller orca`): optimal reciprocal collision avoidance (van den
// Berg, Guy, Lin and Manocha 2011) for the box robot.
//  - robots come from the neighbour sensor (sensors.neighbours in the
//    scenario): each nearby robot, a disc of its reported radius plus
//    orca_safety_margin_m around ours, gives an ORCA half-plane (half the
//    avoidance when it moves, all of it when it stands still);
//  - everything else comes from the rays: a static or moving hit, or a robot
//    hit no reported neighbour explains, caps the velocity towards it at what
//    can still brake at brake_decel_mps2 before orca_ray_margin_m of its disc;
//  - the preferred velocity points at the goal at orca_v_pref_mps, slower
//    where it must brake for the goal; a 2D linear program picks the
//    admissible velocity closest to it within v_max_mps (the least violating
//    one when none is admissible, the ray caps kept);
//  - the box cannot move sideways: it turns towards the chosen velocity and
//    drives at its forward component (reversing at most orca_reverse_mps);
//  - not ORCA, a guard against its local minima: stalled by the ray caps
//    (chosen speed under a quarter of orca_v_pref_mps, the goal not near),
//    the preferred velocity turns 90 deg towards the more open side and stays
//    turned while a ray cap binds and orca_slide_hold_s after, so the robot
//    slides along the obstacle instead of waiting in front of it.
// Without a neighbour sensor it sees no neighbours: goal seeking with the
// ray caps, robots included.
#pragma once

#include <cstdint>
#include <vector>

#include "agent/controller/controller.h"
#include "agent/controller/orca_math.h"

namespace fleet::agent {

class OrcaController : public Controller {
 public:
  explicit OrcaController(const ControllerParams& params);
  Command step(const Observation& observation) override;
  std::string name() const override { return "orca"; }

  // For tests and logs: the last tick's half-planes (ray caps first, then
  // neighbours) and chosen velocity, robot frame.
  const std::vector<OrcaLine>& lines() const { return lines_; }
  const Eigen::Vector2d& chosen_velocity() const { return chosen_; }
  int slide_side() const { return slide_side_; }  // +1 left, -1 right, 0 none

 private:
  ControllerParams params_;
  std::vector<OrcaLine> lines_;
  Eigen::Vector2d chosen_{Eigen::Vector2d::Zero()};
  int slide_side_{0};
  int64_t slide_ticks_left_{0};
};

// The preferred velocity in the robot frame: towards the goal at
// orca_v_pref_mps, limited to what brakes at brake_decel_mps2 before
// goal_tolerance_m.
Eigen::Vector2d orca_preferred_velocity(const ControllerParams& params, const Observation& o);

// The command that realizes a holonomic velocity (robot frame) with the box,
// which cannot move sideways: it turns towards the velocity (towards the goal
// when it is about zero) and drives at its forward part, reversing at most
// orca_reverse_mps. Behavior kGoalSeeking; the caller names its own.
Command orca_drive(const ControllerParams& params, const Observation& o, const Eigen::Vector2d& velocity);

// The half-planes of one observation, robot frame: ray caps first (their
// count in *hard_lines), then one per neighbour (nearest orca_max_neighbours
// within orca_neighbour_range_m).
std::vector<OrcaLine> orca_lines(const ControllerParams& params, const Observation& o,
                                 size_t* hard_lines);

}  // namespace fleet::agent
