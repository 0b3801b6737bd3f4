#include "tests/integration/fleet_run.h"

#include <signal.h>
#include <unistd.h>

#include <fleet/world_state_t.hpp>

#include "tools/log/log_reader.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace fleet::testing {

std::string sim_binary() { return std::string(FLEET_BINARY_DIR) + "/sim/fleet-sim"; }
std::string logger_binary() { return std::string(FLEET_BINARY_DIR) + "/tools/logger/fleet-logger"; }
std::string agent_binary() { return std::string(FLEET_BINARY_DIR) + "/agent/fleet-agent"; }
std::string scenario_file(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  return std::string(FLEET_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}
std::string test_scenario(const std::string& name) {
  return std::string(FLEET_SOURCE_DIR) + "/tests/integration/scenarios/" + name + ".yaml";
}
std::string scripted_agent_binary() { return std::string(FLEET_BINARY_DIR) + "/tests/integration/fleet-scripted-agent"; }

std::vector<std::vector<uint8_t>> world_frames_without_run_id(const std::string& log_path) {
  std::vector<std::vector<uint8_t>> frames;
  for (fleet::world_state_t msg : log::read_channel<fleet::world_state_t>(log_path, "FLEET_WORLD")) {
    msg.run_id.clear();
    std::vector<uint8_t> bytes(static_cast<size_t>(msg.getEncodedSize()));
    msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    frames.push_back(std::move(bytes));
  }
  return frames;
}

FleetRun::FleetRun(const std::string& name, RunSpec spec) : spec_(std::move(spec)) {
  dir_ = fresh_dir(name);
  std::filesystem::create_directories(dir_ + "/logs");
  url_ = spec_.lcm_url.empty() ? unique_lcm_url() : spec_.lcm_url;
  port_tag_ = url_.substr(0, url_.find('?'));
  std::ostringstream id;
  id << "t" << std::hex << getpid() << "x" << (std::hash<std::string>{}(url_) & 0xffff);
  run_id_ = id.str();
  // Ask the world how many robots the run has, as the launcher does.
  std::vector<std::string> check{sim_binary(), "--scenario", scenario_file(spec_.scenario), "--check"};
  if (spec_.agents > 0) {
    check.push_back("--agents");
    check.push_back(std::to_string(spec_.agents));
  }
  Child checker(check, dir_ + "/logs/check.log");
  const auto code = checker.wait_for(30.0);
  const std::string out = read_file(dir_ + "/logs/check.log");
  if (!code || *code != 0 || out.rfind("robots=", 0) != 0) {
    throw std::runtime_error("fleet-sim --check failed: " + out);
  }
  robots_ = std::stoi(out.substr(7));
}

FleetRun::~FleetRun() {
  for (auto& agent : agents_) {
    if (agent) agent->terminate(0.5);
  }
  if (world_) world_->terminate(0.5);
  if (logger_) logger_->terminate(1.0);
}

void FleetRun::start() {
  const std::string ready = dir_ + "/logs/logger.ready";
  std::vector<std::string> logger = spec_.world_prefix;
  for (const std::string& a : {logger_binary(), std::string("--lcm-url"), url_, std::string("--lanes"),
                               std::to_string(spec_.lanes), std::string("--ready-file"), ready,
                               std::string("--until-run-end"), log_path()}) {
    logger.push_back(a);
  }
  logger_ = std::make_unique<Child>(logger, dir_ + "/logs/logger.log");
  if (!wait_for_file(ready, 10.0)) throw std::runtime_error("fleet-logger did not come up for " + log_path());
  if (spec_.agents_first) {
    start_agents();
    start_world();
  } else {
    start_world();
    start_agents();
  }
}

void FleetRun::start_world() {
  std::vector<std::string> argv = spec_.world_prefix;
  for (const std::string& a : {sim_binary(), std::string("--scenario"), scenario_file(spec_.scenario),
                               std::string("--lcm-url"), url_, std::string("--run-id"), run_id_,
                               std::string("--summary"), dir_ + "/summary.json", std::string("--lanes"),
                               std::to_string(spec_.lanes)}) {
    argv.push_back(a);
  }
  if (spec_.agents > 0) {
    argv.push_back("--agents");
    argv.push_back(std::to_string(spec_.agents));
  }
  argv.insert(argv.end(), spec_.sim_args.begin(), spec_.sim_args.end());
  world_ = std::make_unique<Child>(argv, dir_ + "/logs/sim.log");
}

std::vector<std::string> FleetRun::agent_command(int id) const {
  const std::string program = spec_.agent_program.empty() ? agent_binary() : spec_.agent_program;
  std::vector<std::string> argv = spec_.agent_prefix;
  for (const std::string& a : {program, std::string("--id"), std::to_string(id), std::string("--lcm-url"), url_,
                               std::string("--run-id"), run_id_}) {
    argv.push_back(a);
  }
  if (spec_.agent_program.empty()) {  // as the launcher starts fleet-agent: with the run's lanes
    argv.push_back("--lanes");
    argv.push_back(std::to_string(spec_.lanes));
  }
  argv.insert(argv.end(), spec_.agent_args.begin(), spec_.agent_args.end());
  return argv;
}

void FleetRun::start_agents() {
  agents_.resize(static_cast<size_t>(robots_));
  for (int id = 0; id < robots_; ++id) {
    if (std::count(spec_.skip_agents.begin(), spec_.skip_agents.end(), id) != 0) continue;
    agents_[static_cast<size_t>(id)] =
        std::make_unique<Child>(agent_command(id), dir_ + "/logs/agent-" + std::to_string(id) + ".log");
  }
}

Child& FleetRun::agent(int id) { return *agents_.at(static_cast<size_t>(id)); }

int FleetRun::finish() {
  int world_code = -1;
  if (world_) {
    const auto code = world_->wait_for(spec_.timeout_s);
    world_code = code ? *code : -1;
    if (!code) world_->terminate(1.0);
  }
  agent_exits_.assign(agents_.size(), -1);
  for (size_t i = 0; i < agents_.size(); ++i) {
    if (!agents_[i]) continue;
    const auto code = agents_[i]->wait_for(10.0);
    agent_exits_[i] = code ? *code : agents_[i]->terminate(1.0);
  }
  if (logger_) {
    // The logger exits by itself once it has the run's end; a world that died
    // never sent one, so then it is told to stop.
    if (!logger_->wait_for(world_code >= 0 ? 10.0 : 0.0)) {
      logger_->signal_group(SIGINT);
      if (!logger_->wait_for(5.0)) logger_->terminate(1.0);
    }
  }
  return world_code;
}

nlohmann::json FleetRun::summary() const {
  const std::string text = read_file(dir_ + "/summary.json");
  if (text.empty()) throw std::runtime_error("no summary.json in " + dir_);
  return nlohmann::json::parse(text);
}

}  // namespace fleet::testing
