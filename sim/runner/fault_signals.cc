#include "sim/runner/fault_signals.h"

#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>

namespace fleet::sim {

bool LocalAgentSignals::act(AgentAction action, int robot_id, int32_t pid, const std::string& host, int64_t tick,
                            std::string* why) {
  if (action == AgentAction::kRestart) {
    std::printf("fault restart robot=%d tick=%lld\n", robot_id, static_cast<long long>(tick));
    std::fflush(stdout);
    return true;
  }
  if (pid <= 0) {
    *why = "no agent process known for robot " + std::to_string(robot_id);
    return false;
  }
  char name[256] = {};
  gethostname(name, sizeof(name) - 1);
  if (host != name) {
    *why = "the agent runs on " + host + ", not on this host (" + name + ")";
    return false;
  }
  const int sig = action == AgentAction::kStop ? SIGSTOP : action == AgentAction::kContinue ? SIGCONT : SIGKILL;
  if (sig == SIGKILL) {  // first, so the launcher knows this end is no crash
    std::printf("fault kill robot=%d tick=%lld\n", robot_id, static_cast<long long>(tick));
    std::fflush(stdout);
  }
  if (::kill(pid, sig) != 0) {
    *why = std::string("kill(") + std::to_string(pid) + "): " + std::strerror(errno);
    return false;
  }
  return true;
}

FaultBusOptions fault_bus_options(const Scenario& scenario, const ProcessOptions& options) {
  FaultBusOptions out;
  out.seed = scenario.seed;
  out.run_id = options.run_id;
  out.robot_count = static_cast<int>(scenario.robots.size());
  return out;
}

}  // namespace fleet::sim
