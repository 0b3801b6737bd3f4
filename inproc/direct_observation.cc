#include "inproc/direct_observation.h"

#include <cmath>

#include "sim/world/protocol_kinds.h"

namespace fleet::inproc {

void observe_directly(const sim::ClosedLoop& loop, const sim::Scenario& scenario, int id,
                      agent::Observation& obs) {
  const sim::RobotPose pose = loop.world().robot_pose(id);
  const double c = std::cos(pose.yaw_rad);
  const double s = std::sin(pose.yaw_rad);
  obs.x_m = pose.position_m.x();
  obs.y_m = pose.position_m.y();
  obs.yaw_rad = pose.yaw_rad;
  obs.forward_speed_mps = c * pose.velocity_mps.x() + s * pose.velocity_mps.y();
  obs.lateral_speed_mps = -s * pose.velocity_mps.x() + c * pose.velocity_mps.y();
  obs.yaw_rate_radps = pose.yaw_rate_radps;
  const auto& goal = scenario.robots[static_cast<size_t>(id)].goal_m;
  obs.goal_x_m = goal.x();
  obs.goal_y_m = goal.y();
  const auto& hits = loop.rays(id);
  const auto& layout = scenario.sensors.rays;
  obs.rays.resize(hits.size());
  for (size_t k = 0; k < hits.size(); ++k) {
    obs.rays[k] = {layout[k].angle_rad, layout[k].max_range_m, hits[k].range_m,
                   hits[k].hit ? sim::protocol_hit_kind(hits[k].what.kind) : agent::HitKind::kNone};
  }
}

}  // namespace fleet::inproc
