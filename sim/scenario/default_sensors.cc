#include "sim/scenario/default_sensors.h"

#include "agent/controller/sensor_layout.h"

namespace fleet::sim {

std::vector<RaySpec> default_rays() {
  using agent::SensorIndex;
  std::vector<RaySpec> rays;
  rays.reserve(agent::kSensorCount);
  for (int i = 0; i < agent::kSensorCount; ++i) {
    const agent::SensorSlot& slot = agent::kSensorLayout[static_cast<size_t>(i)];
    double range_m = 8.0;  // front and sides
    if (i == SensorIndex::kFrontRightLong || i == SensorIndex::kFrontLeftLong) range_m = 12.0;
    if (i == SensorIndex::kFrontRightShort || i == SensorIndex::kFrontLeftShort) range_m = 6.0;
    rays.push_back({slot.name, slot.angle_rad, range_m});
  }
  return rays;
}

}  // namespace fleet::sim
