// fleet-sim --inproc: the run over LCM with every robot's controller called
// inside the world process (inproc_bus.h).
#pragma once

#include <string>

#include "inproc/inproc_bus.h"
#include "inproc/replay_bus.h"
#include "sim/runner/run_coordinator.h"
#include "sim/scenario/scenario.h"

namespace fleet::inproc {

// As sim::run_world_process; throws std::invalid_argument for a bad
// controller, parameter or ray layout.
int run_inproc(const sim::Scenario& scenario, const sim::ProcessOptions& options, InprocAgents agents);

// fleet-sim --replay LOG: the agents are the log's recorded commands (replay_bus.h),
// the takeover's robots live agents from its tick. Throws std::runtime_error when
// the log cannot be read, std::invalid_argument for a bad takeover.
int run_replay(const sim::Scenario& scenario, const sim::ProcessOptions& options, const std::string& log_path,
               Takeover takeover);

}  // namespace fleet::inproc
