// The dynamic window approach (D. Fox, W. Burgard and S. Thrun, "The dynamic
// window approach to collision avoidance", IEEE Robotics & Automation
// Magazine 4(1), 1997): search (v, w) in the window of velocities reachable
// within dwa_window_s at the force limits, keep the admissible ones (those
// that can stop before the nearest hit along their circular arc), and take
// the one maximizing G = alpha heading + beta dist + gamma velocity. The
// forces then realize (v, w) with the speed and yaw-rate regulators. A short
// world-frame memory of static hit points covers the rays' blind sectors.
// When G's maximum leaves the robot without progress (a local minimum, e.g.
// inside a U) for dwa_stuck_time_s, a bug2 boundary following takes over
// until it leaves the boundary; this escape is ours, not the paper's.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "agent/controller/bug2_controller.h"
#include "agent/controller/controller.h"
#include "agent/controller/hull_guard.h"

namespace fleet::agent {

struct DwaWindow {
  double v_min_mps{};
  double v_max_mps{};
  double w_min_radps{};
  double w_max_radps{};
};

// The window around the present (v, w): v +- (max_force_n / mass_kg) * dwa_window_s
// within [0, v_max_mps], w +- (max_turn_force_n * lever_arm_m / yaw_inertia_kgm2) *
// dwa_window_s within +-dwa_max_yaw_rate_radps.
DwaWindow dwa_window(const ControllerParams& params, double v_mps, double w_radps);

struct DwaArc {
  double v_mps{};
  double w_radps{};
  double free_time_s{};   // time along the arc before the grown hull meets a point (horizon if none)
  double dist_m{};        // arc length travelled in that time
  double turn_rad{};      // heading change in that time
  bool collides{false};   // a point is met within the horizon
  bool admissible{false};
  double heading{};       // heading(), dist() and velocity(), each in [0, 1]
  double clearance{};
  double velocity{};
  double score{};
};

// Evaluates one (v, w) against robot-frame points, the goal given in the robot frame.
DwaArc evaluate_arc(const ControllerParams& params, double v_mps, double w_radps,
                    const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& goal_local);

// The best admissible arc of the window; none admissible gives v = w = 0 and admissible false.
DwaArc choose_arc(const ControllerParams& params, const DwaWindow& window,
                  const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& goal_local,
                  double goal_distance_m);

class DwaController : public Controller {
 public:
  explicit DwaController(const ControllerParams& params);
  Command step(const Observation& observation) override;
  std::string name() const override { return "dwa"; }

  const DwaArc& last_arc() const { return last_arc_; }
  bool escaping() const { return escape_ != nullptr; }
  int escapes() const { return escapes_; }

 private:
  Command realize(const Observation& o, double v_mps, double w_radps) const;

  ControllerParams params_;
  HitMemory memory_;
  DwaArc last_arc_;
  double best_distance_m_{-1.0};
  int64_t ticks_without_progress_{0};
  std::unique_ptr<Bug2Controller> escape_;
  int escapes_{0};
};

}  // namespace fleet::agent
