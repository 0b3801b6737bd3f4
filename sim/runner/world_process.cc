#include "sim/runner/world_process.h"

#include <unistd.h>

#include <cstdio>
#include <random>

#include "common/process_stats.h"
#include "common/stop_flag.h"
#include "common/wall_clock.h"
#include "sim/runner/fault_signals.h"
#include "sim/runner/lcm_run_bus.h"
#include "sim/runner/run_summary.h"
#include "sim/runner/summary_file.h"

namespace fleet::sim {
namespace {

class WallClock : public RunClock {
 public:
  int64_t now_us() override { return common::monotonic_us(); }
  bool stop_requested() override { return common::stop_requested(); }
};

class StdConsole : public RunConsole {
 public:
  void say(const std::string& line) override {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  }
  void warn(const std::string& line) override { std::fprintf(stderr, "%s\n", line.c_str()); }
};

}  // namespace

std::string random_run_id() {
  std::random_device device;
  std::mt19937_64 random((static_cast<uint64_t>(device()) << 32) ^ device() ^ getpid());
  static const char* kHex = "0123456789abcdef";
  std::string id(12, '0');
  for (char& c : id) c = kHex[random() % 16];
  return id;
}

int run_with_bus(const Scenario& scenario, const ProcessOptions& options, RunBus& bus) {
  WallClock clock;
  StdConsole console;
  LocalAgentSignals signals;  // --fault: the messages' and agents' faults (fault_bus.h)
  FaultBus faulty(bus, scenario.faults, fault_bus_options(scenario, options), signals, clock);
  RunCoordinator coordinator(scenario, options, scenario.faults.empty() ? bus : faulty, clock, console);
  const int code = coordinator.run();
  RunFacts facts = coordinator.facts();
  facts.faults = faulty.counts();
  facts.peak_rss_mb = common::peak_rss_mb();
  if (!options.summary_path.empty()) {  // on stdout when not on disk (summary_file.h)
    save_summary(options.summary_path, summary_json(facts, coordinator.metrics()), stdout, stderr);
  }
  console.say(coordinator.ended_line());
  return code;
}

int run_world_process(const Scenario& scenario, const ProcessOptions& options) {
  ProcessOptions named = options;
  if (named.run_id.empty()) named.run_id = random_run_id();
  LcmRunBus bus(named.lcm_url, protocol::LaneLayout{named.lanes}, static_cast<int>(scenario.robots.size()),
                protocol::MessageAuth(named.auth_secret, named.run_id));
  return run_with_bus(scenario, named, bus);
}

}  // namespace fleet::sim
