#include "agent/controller/rule_table.h"

#include <stdexcept>
#include <string>

namespace fleet::agent {
namespace {

TableForce sum_of(uint32_t mask, uint32_t level_mask) {
  TableForce sum;
  for (int s : {kFront, kFrontRightLong, kFrontRightShort, kFrontLeftLong, kFrontLeftShort}) {
    if ((mask & level_mask & bit(s)) == 0) continue;
    const TableForce row = table_row(s);
    sum.turn_k += row.turn_k;
    sum.forward_k += row.forward_k;
  }
  return sum;
}

}  // namespace

TableForce table_row(int sensor) {
  switch (sensor) {
    case kFront:
      return {1.0, -2.0};
    case kFrontLeftShort:
      return {-2.0, -3.0};
    case kFrontRightShort:
      return {2.0, -3.0};
    case kFrontLeftLong:
      return {-1.0, 1.0};
    case kFrontRightLong:
      return {1.0, 1.0};
    case kRight:
    case kLeft:
      return {0.0, 3.0};
    default:
      throw std::out_of_range("sensor " + std::to_string(sensor) + " has no table row");
  }
}

TableResult apply_rule_table(uint32_t active_mask, bool sum_levels_2_3) {
  TableResult result;
  const bool wall = (active_mask & kLevel3Mask) != 0;
  if (active_mask & kLevel1Mask) {
    result.force = sum_of(active_mask, kLevel1Mask);
    result.behavior = Behavior::kBackwardMove;
    result.level = 1;
  } else if (active_mask & kLevel2Mask) {
    result.force = sum_of(active_mask, kLevel2Mask);
    if (sum_levels_2_3 && wall) result.force.forward_k += table_row(kLeft).forward_k;
    result.behavior = Behavior::kForwardMove;
    result.level = 2;
  } else if (wall) {
    result.force = table_row(kLeft);
    result.behavior = Behavior::kFollowWall;
    result.level = 3;
  }
  return result;
}

}  // namespace fleet::agent
