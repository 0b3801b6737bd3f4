// Agents on another host: the world and the agents in two network namespaces
// joined by a veth pair, LCM multicast with ttl=1 between them.
#include <unistd.h>

#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "tests/integration/fleet_run.h"

namespace fleet::testing {
namespace {

int run_quietly(const std::string& command) { return std::system((command + " >/dev/null 2>&1").c_str()); }

// Two namespaces ("hosts") and the veth cable between them, removed at the end.
class TwoHosts {
 public:
  TwoHosts() : world_("fleetw" + std::to_string(getpid())), agents_("fleeta" + std::to_string(getpid())) {
    const std::string vw = "vw" + std::to_string(getpid());
    const std::string va = "va" + std::to_string(getpid());
    const std::string steps[] = {
        "ip netns add " + world_,
        "ip netns add " + agents_,
        "ip link add " + vw + " type veth peer name " + va,
        "ip link set " + vw + " netns " + world_,
        "ip link set " + va + " netns " + agents_,
        "ip -n " + world_ + " addr add 10.231.0.1/24 dev " + vw,
        "ip -n " + agents_ + " addr add 10.231.0.2/24 dev " + va,
        "ip -n " + world_ + " link set lo up",
        "ip -n " + agents_ + " link set lo up",
        "ip -n " + world_ + " link set " + vw + " up",
        "ip -n " + agents_ + " link set " + va + " up",
        "ip -n " + world_ + " route add 224.0.0.0/4 dev " + vw,
        "ip -n " + agents_ + " route add 224.0.0.0/4 dev " + va,
    };
    for (const std::string& step : steps) {
      if (run_quietly(step) != 0) {
        problem_ = "'" + step + "' failed (network namespaces need root and iproute2)";
        return;
      }
    }
  }
  ~TwoHosts() {
    run_quietly("ip netns del " + world_);
    run_quietly("ip netns del " + agents_);
  }
  const std::string& problem() const { return problem_; }
  std::vector<std::string> exec_in_world() const { return {"ip", "netns", "exec", world_}; }
  std::vector<std::string> exec_in_agents() const { return {"ip", "netns", "exec", agents_}; }

 private:
  std::string world_;
  std::string agents_;
  std::string problem_;
};

TEST(Hosts, AgentsOnAnotherHostOverMulticastTtl1) {
  TwoHosts hosts;
  if (!hosts.problem().empty()) GTEST_SKIP() << hosts.problem();
  RunSpec spec{"swap_2", 2, {"--max-time", "60"}};
  spec.lcm_url = "udpm://239.255.76.67:7667?ttl=1";  // a namespace pair of our own: no other traffic there
  spec.world_prefix = hosts.exec_in_world();
  spec.agent_prefix = hosts.exec_in_agents();
  FleetRun run("netns", spec);
  run.start();
  EXPECT_EQ(run.finish(), 0) << read_file(run.dir() + "/logs/sim.log");
  const auto summary = run.summary();
  EXPECT_EQ(summary["outcome"], "all_reached") << summary.dump(2);
  EXPECT_NE(read_file(run.dir() + "/logs/agent-0.log").find("joined"), std::string::npos);
  EXPECT_TRUE(run.leftovers().empty());
}

}  // namespace
}  // namespace fleet::testing
