// The controller of chapter 3, as faithful as the physics allows: goal
// seeking (turn on the spot to +-align_tolerance, then V(max)), Table 3.1
// with its hierarchy, V(safe) while avoiding, Very-Close.
#pragma once

#include "agent/controller/controller.h"

namespace fleet::agent {

class ThesisController : public Controller {
 public:
  explicit ThesisController(const ControllerParams& params);
  Command step(const Observation& observation) override;
  std::string name() const override { return "thesis"; }

 private:
  ControllerParams params_;
  Thresholds thresholds_;
};

// The pieces, shared with the fleet controller.
// Goal seeking with no sensor active: turn on the spot or drive at V(max).
Command thesis_goal_seeking(const ControllerParams& params, const Observation& observation);
// Table 3.1 forces for an active mask, with damping_avoid and V(safe) governor.
Command thesis_avoidance(const ControllerParams& params, const Observation& observation,
                         uint32_t active_mask);
// Braking at the goal.
Command stop_at_goal(const ControllerParams& params, const Observation& observation);
// Caps both forces at max_force_n.
void clamp_command(const ControllerParams& params, Command& command);

}  // namespace fleet::agent
