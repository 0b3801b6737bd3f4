// fleet-agent --ids A-B: one process drives several robots. It says hello for
// each with the same batch (hello_t.batch_first / batch_count), hears one
// FLEET_SENSORS_BATCH_<A> per tick on robot A's lane and answers one
// FLEET_COMMAND_BATCH_<A>, each robot's command computed by its own RobotAgent
// (the code a one-robot agent runs), so the run's frames are the same.
#pragma once

#include <vector>

#include "agent/agent_process.h"

namespace fleet::agent {

// `ids`: consecutive robot ids, ascending. Exit codes as run_agent_process.
int run_batch_agent_process(const AgentOptions& options, const std::vector<int>& ids);

}  // namespace fleet::agent
