// fleet-sim --inproc: the run over LCM with every robot's controller called
// inside the world process (inproc_bus.h).
#pragma once

#include "inproc/inproc_bus.h"
#include "sim/runner/run_coordinator.h"
#include "sim/scenario/scenario.h"

namespace fleet::inproc {

// As sim::run_world_process; throws std::invalid_argument for a bad
// controller, parameter or ray layout.
int run_inproc(const sim::Scenario& scenario, const sim::ProcessOptions& options, InprocAgents agents);

}  // namespace fleet::inproc
