// fleet-sim's side of process faults (fault_bus.h): SIGSTOP, SIGCONT and
// SIGKILL to agents on this host, and a restart asked of the launcher with
// one stdout line `fault restart robot=I tick=B` (tools/fleet run restarts
// that agent with its command line). A kill is announced the same way
// (`fault kill robot=I tick=A`, before the signal), so the launcher does not
// take the agent's end for a crash.
#pragma once

#include <string>

#include "sim/runner/fault_bus.h"
#include "sim/runner/run_coordinator.h"

namespace fleet::sim {

class LocalAgentSignals : public AgentControl {
 public:
  bool act(AgentAction action, int robot_id, int32_t pid, const std::string& host, int64_t tick,
           std::string* why) override;
};

// The fault bus's options for a run.
FaultBusOptions fault_bus_options(const Scenario& scenario, const ProcessOptions& options);

}  // namespace fleet::sim
