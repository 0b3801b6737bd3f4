// The controller interface the fleet-agent process drives: one Command per
// Observation, no I/O, no clock (time advances by control_dt_s per step).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "agent/controller/controller_params.h"
#include "agent/controller/observation.h"
#include "agent/controller/thresholds.h"

namespace fleet::agent {

class Controller {
 public:
  virtual ~Controller() = default;
  // One control tick; throws std::invalid_argument for a malformed observation
  // (non-finite values, wrong ray count).
  virtual Command step(const Observation& observation) = 0;
  virtual std::string name() const = 0;
};

// The names make_controller knows, for --help.
const std::vector<std::string>& controller_names();

// name: "thesis" or "fleet"; throws std::invalid_argument for an unknown name
// or invalid parameters.
std::unique_ptr<Controller> make_controller(const std::string& name,
                                            const ControllerParams& params);

// Throws std::invalid_argument when the rays cannot serve the thresholds:
// wrong count or angles vs sensor_layout.h, or a ray's max range shorter than
// the threshold it must detect (the doubled one for robots and moving hits,
// and the fleet's long front threshold when dynamic_front_long is set).
void check_rays(const ControllerParams& params, const std::vector<RayReading>& rays);

// The max range each ray needs under these parameters (sensor_layout order).
std::vector<double> required_ray_ranges_m(const ControllerParams& params);

}  // namespace fleet::agent
