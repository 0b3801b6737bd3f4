// What a controller called in the world's own process sees of one robot this
// tick, straight from the closed loop (its pose and this tick's rays, as
// ClosedLoop::sense left them): the values the sensor message carries to an
// agent, without the message. For fleet-sim --bench and the controller tests.
#pragma once

#include "agent/controller/observation.h"
#include "sim/runner/closed_loop.h"

namespace fleet::inproc {

// Fills `obs` for robot `id` of `loop`, whose goal is the scenario's; reuses obs's ray vector.
void observe_directly(const sim::ClosedLoop& loop, const sim::Scenario& scenario, int id,
                      agent::Observation& obs);

}  // namespace fleet::inproc
