#include "inproc/inproc_run.h"

#include <unistd.h>

#include <cstdio>
#include <utility>

#include "common/process_stats.h"
#include "inproc/replay_log.h"
#include "sim/runner/lcm_run_bus.h"
#include "sim/runner/world_process.h"

namespace fleet::inproc {

namespace {

void name_this_process(InprocAgents& agents) {
  agents.pid = static_cast<int32_t>(getpid());
  if (agents.host.empty()) agents.host = common::host_name();
}

}  // namespace

int run_inproc(const sim::Scenario& scenario, const sim::ProcessOptions& options, InprocAgents agents) {
  sim::ProcessOptions named = options;
  if (named.run_id.empty()) named.run_id = sim::random_run_id();
  const int robots = static_cast<int>(scenario.robots.size());
  sim::LcmRunBus outside(named.lcm_url, protocol::LaneLayout{named.lanes}, robots);
  name_this_process(agents);
  InprocBus bus(outside, robots, agents);
  return sim::run_with_bus(scenario, named, bus);
}

int run_replay(const sim::Scenario& scenario, const sim::ProcessOptions& options, const std::string& log_path,
               Takeover takeover) {
  sim::ProcessOptions named = options;
  if (named.run_id.empty()) named.run_id = sim::random_run_id();
  const int robots = static_cast<int>(scenario.robots.size());
  RecordedCommands recorded = read_recorded_commands(log_path);
  sim::LcmRunBus outside(named.lcm_url, protocol::LaneLayout{named.lanes}, robots);
  name_this_process(takeover.agents);
  ReplayBus bus(outside, robots, std::move(recorded), takeover);
  const int code = sim::run_with_bus(scenario, named, bus);
  if (bus.unrecorded() > 0) {
    std::fprintf(stderr, "fleet-sim: %lld sensor messages had no recorded command (the robot braked)\n",
                 static_cast<long long>(bus.unrecorded()));
  }
  return code;
}

}  // namespace fleet::inproc
