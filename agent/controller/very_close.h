// Very-Close, the thesis' internal behavior: it invalidates the parts of a
// command that would drive the hull into a hit closer than very_close_m.
#pragma once

#include <vector>

#include "agent/controller/controller_params.h"
#include "agent/controller/observation.h"

namespace fleet::agent {

// A hit ahead (|angle| < ~70 deg) vetoes a forward push (replaced by -k, a
// gentle back-off); a hit on one side vetoes a turn force towards that side.
// Returns true and sets behavior to kVeryClose when it changed the command.
bool apply_very_close(const ControllerParams& params, const std::vector<RayReading>& rays,
                      Command& command);

}  // namespace fleet::agent
