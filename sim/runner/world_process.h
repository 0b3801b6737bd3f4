// The fleet-sim process: the run coordinator (run_coordinator.h) wired to a
// bus, the wall clock, stdout/stderr and summary.json.
//
//   FLEET_HELLO ──> agents table ──> FLEET_CONTROL (ANNOUNCE / WELCOME / REFUSE / START / STOP)
//   World ──> rays + noise ──> FLEET_SENSORS_<id> ──> agents ──> FLEET_COMMAND_<id>
//        <── check_command (clamp / reject) <──┘
//   World.step ──> metrics, contacts ──> FLEET_EVENTS, FLEET_WORLD ──> summary.json
#pragma once

#include <string>

#include "sim/runner/run_bus.h"
#include "sim/runner/run_coordinator.h"
#include "sim/scenario/scenario.h"

namespace fleet::sim {

// A fresh random run id (12 hex digits).
std::string random_run_id();

// Runs the whole life of a run over `bus`, with the wall clock and the stop
// flag, prints to stdout/stderr and writes the summary; returns the exit code.
// `options.run_id` must be set.
int run_with_bus(const Scenario& scenario, const ProcessOptions& options, RunBus& bus);

// The same over LCM (lcm_run_bus.h). Throws std::runtime_error for setup
// failures (LCM cannot open).
int run_world_process(const Scenario& scenario, const ProcessOptions& options);

}  // namespace fleet::sim
