#include "sim/world/moving_path.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fleet::sim {

MovingPath::MovingPath(const MovingObstacleSpec& spec, uint64_t seed, const StaticClearance* statics)
    : pattern_(spec.pattern),
      statics_(statics),
      half_extents_m_(spec.half_extents_m),
      waypoints_m_(spec.waypoints_m),
      region_min_m_(spec.region_min_m),
      region_max_m_(spec.region_max_m),
      speed_mps_(spec.speed_mps),
      random_(seed) {
  if (pattern_ == MovingPattern::kRandomWalk) {
    position_m_ = waypoints_m_.empty() ? 0.5 * (region_min_m_ + region_max_m_) : waypoints_m_.front();
    target_m_ = next_target();
  } else {
    if (waypoints_m_.size() < 2) throw std::invalid_argument("a moving path needs at least two waypoints");
    position_m_ = waypoints_m_[0];
    target_m_ = waypoints_m_[1];
  }
  const Eigen::Vector2d to_target = target_m_ - position_m_;
  heading_rad_ = std::atan2(to_target.y(), to_target.x());
}

Eigen::Vector2d MovingPath::next_target() {
  if (pattern_ == MovingPattern::kRandomWalk) {
    for (int draw = 0; draw < kMaxTargetDraws; ++draw) {
      const double x = random_.uniform(region_min_m_.x(), region_max_m_.x());
      const Eigen::Vector2d target{x, random_.uniform(region_min_m_.y(), region_max_m_.y())};
      if (statics_ == nullptr || statics_->clear(position_m_, target, half_extents_m_)) return target;
    }
    return position_m_;  // boxed in: wait, draw again at the next step
  }
  const size_t n = waypoints_m_.size();
  if (pattern_ == MovingPattern::kLoop) {
    target_index_ = (target_index_ + 1) % n;
  } else {
    if (target_index_ + direction_ >= n || (direction_ < 0 && target_index_ == 0)) direction_ = -direction_;
    target_index_ = static_cast<size_t>(static_cast<long>(target_index_) + direction_);
  }
  return waypoints_m_[target_index_];
}

void MovingPath::advance(double dt_s) {
  const Eigen::Vector2d start = position_m_;
  double budget_m = speed_mps_ * dt_s;
  // A step can pass several waypoints when they are close together.
  for (int guard = 0; budget_m > 0.0 && guard < 64; ++guard) {
    const Eigen::Vector2d to_target = target_m_ - position_m_;
    const double distance_m = to_target.norm();
    if (distance_m == 0.0 && guard > 0 && pattern_ == MovingPattern::kRandomWalk) break;  // waiting
    if (distance_m > budget_m) {
      position_m_ += to_target * (budget_m / distance_m);
      heading_rad_ = std::atan2(to_target.y(), to_target.x());
      break;
    }
    position_m_ = target_m_;
    budget_m -= distance_m;
    target_m_ = next_target();
  }
  velocity_mps_ = dt_s > 0.0 ? Eigen::Vector2d((position_m_ - start) / dt_s) : Eigen::Vector2d::Zero();
}

Eigen::Vector2d MovingPath::peek(double dt_s) const {
  const Eigen::Vector2d to_target = target_m_ - position_m_;
  const double distance_m = to_target.norm();
  const double budget_m = speed_mps_ * dt_s;
  if (distance_m <= budget_m) return target_m_;
  return position_m_ + to_target * (budget_m / distance_m);
}

void MovingPath::retarget_within(double radius_m) {
  if ((target_m_ - position_m_).norm() <= radius_m) target_m_ = next_target();
}

void MovingPath::retarget() { target_m_ = next_target(); }

void MovingPath::hold() { velocity_mps_ = Eigen::Vector2d::Zero(); }

void MovingPath::turn_back() {
  if (pattern_ == MovingPattern::kRandomWalk) {
    target_m_ = next_target();
    return;
  }
  const size_t n = waypoints_m_.size();
  if (pattern_ == MovingPattern::kLoop) {
    // Reverse the loop: aim at the waypoint before the current target.
    target_index_ = (target_index_ + n - 1) % n;
    std::reverse(waypoints_m_.begin(), waypoints_m_.end());
    target_index_ = n - 1 - target_index_;
  } else {
    direction_ = -direction_;
    const long back = static_cast<long>(target_index_) + direction_;
    if (back >= 0 && back < static_cast<long>(n)) target_index_ = static_cast<size_t>(back);
  }
  target_m_ = waypoints_m_[target_index_];
}

}  // namespace fleet::sim
