// One fleet run made of real processes: fleet-logger, fleet-sim and N
// fleet-agent processes on a private LCM URL, as the launcher starts them.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/integration/process_harness.h"

namespace fleet::testing {

std::string sim_binary();
std::string agent_binary();
std::string logger_binary();
std::string scenario_file(const std::string& name);

struct RunSpec {
  std::string scenario;                   // built-in name, or a path (contains '/')
  int agents{-1};                         // -1: the scenario's count
  std::vector<std::string> sim_args;      // extra fleet-sim flags
  std::vector<std::string> agent_args;    // extra fleet-agent flags (every agent)
  bool agents_first{false};               // start the agents before the world
  std::vector<int> skip_agents;           // robot ids whose agent the test starts itself
  double timeout_s{240.0};
  std::string agent_program;              // empty: fleet-agent
  std::string lcm_url;                    // empty: a private udpm port with ttl=0
  int lanes{0};                           // fleet-sim / fleet-logger --lanes
  std::vector<std::string> world_prefix;  // e.g. {"ip", "netns", "exec", "hostA"} for logger and world
  std::vector<std::string> agent_prefix;  // the same for the agents
};

// Every FLEET_WORLD message of a log re-encoded without its run id, which is
// the only field that differs between two runs of the same scenario and seed.
std::vector<std::vector<uint8_t>> world_frames_without_run_id(const std::string& log_path);

// A scenario file of the tests' own (tests/integration/scenarios/NAME.yaml).
std::string test_scenario(const std::string& name);
std::string scripted_agent_binary();

class FleetRun {
 public:
  FleetRun(const std::string& name, RunSpec spec);
  ~FleetRun();  // tears down whatever is still running

  void start();
  // Waits for the world to end, then the agents, then stops the logger.
  // Returns fleet-sim's exit code (-1 when it had to be killed).
  int finish();

  nlohmann::json summary() const;
  const std::string& dir() const { return dir_; }
  const std::string& url() const { return url_; }
  const std::string& run_id() const { return run_id_; }
  std::string log_path() const { return dir_ + "/run.lcmlog"; }
  std::vector<std::string> agent_command(int id) const;
  Child& agent(int id);
  int robot_count() const { return robots_; }
  const std::vector<int>& agent_exit_codes() const { return agent_exits_; }
  // Processes of this run still alive (should be none after finish()).
  std::vector<pid_t> leftovers() const { return processes_mentioning(port_tag_); }

 private:
  void start_world();
  void start_agents();

  RunSpec spec_;
  std::string dir_;
  std::string url_;
  std::string port_tag_;
  std::string run_id_;
  int robots_{0};
  std::unique_ptr<Child> logger_;
  std::unique_ptr<Child> world_;
  std::vector<std::unique_ptr<Child>> agents_;
  std::vector<int> agent_exits_;
};

}  // namespace fleet::testing
