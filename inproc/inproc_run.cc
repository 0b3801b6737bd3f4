#include "inproc/inproc_run.h"

#include <unistd.h>

#include "sim/runner/lcm_run_bus.h"
#include "sim/runner/world_process.h"

namespace fleet::inproc {

int run_inproc(const sim::Scenario& scenario, const sim::ProcessOptions& options, InprocAgents agents) {
  sim::ProcessOptions named = options;
  if (named.run_id.empty()) named.run_id = sim::random_run_id();
  const int robots = static_cast<int>(scenario.robots.size());
  sim::LcmRunBus outside(named.lcm_url, protocol::LaneLayout{named.lanes}, robots);
  agents.pid = static_cast<int32_t>(getpid());
  if (agents.host.empty()) {
    char name[256] = {};
    agents.host = gethostname(name, sizeof(name) - 1) == 0 ? name : "unknown";
  }
  InprocBus bus(outside, robots, agents);
  return sim::run_with_bus(scenario, named, bus);
}

}  // namespace fleet::inproc
