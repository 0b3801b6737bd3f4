// fleet-agent: one robot's behavior controller as a process. Parses flags and
// hands them to run_agent_process (agent/agent_process.h).
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "agent/agent_process.h"
#include "agent/batch_agent_process.h"
#include "agent/controller/controller.h"
#include "agent/controller/controller_params.h"
#include "common/cli.h"
#include "common/stop_flag.h"
#include "protocol/key_file.h"
#include "protocol/lcm_connection.h"

namespace {

constexpr const char* kDescription = R"(The Fleet agent process: drives robot N of a fleet-sim run. It says hello on
FLEET_HELLO, answers every FLEET_SENSORS_<N> with a FLEET_COMMAND_<N>, and exits
when the run ends or the world falls silent.)";

// After the flags: the exit codes and every controller parameter.
std::string footer() {
  std::ostringstream out;
  out << R"(Exit codes: 0 run ended, 1 world silent or absent, 2 bad input, 3 refused,
4 any other failure (e.g. LCM could not be opened).

Controller parameters (NAME  default  unit  meaning):
)";
  for (const fleet::agent::ParamInfo& p : fleet::agent::param_table()) {
    out << "  " << std::left << std::setw(22) << p.name << " " << std::setw(10) << p.default_value << " "
        << std::setw(7) << p.unit << " " << p.help << "\n";
  }
  return out.str();
}

std::string controller_list() {
  std::string names;
  for (const std::string& name : fleet::agent::controller_names()) names += (names.empty() ? "" : ", ") + name;
  return names;
}

int do_main(int argc, char** argv) {
  fleet::agent::AgentOptions options;
  options.lcm_url = fleet::protocol::kDefaultLcmUrl;
  std::vector<std::string> params;

  CLI::App app(kDescription, "fleet-agent");
  fleet::common::use_fleet_conventions(app);
  app.footer(footer());
  std::string ids;
  auto* id_flag = app.add_option("--id", options.robot_id, "robot id to drive")->type_name("N")->default_str("")
      ->check(fleet::common::at_least(0));
  auto* ids_flag = app.add_option("--ids", ids,
                                  "drive robots A..B in this one process, one batched sensor message and one "
                                  "batched command per tick (instead of --id)")
      ->type_name("A-B");
  id_flag->excludes(ids_flag);
  app.add_option("--lcm-url", options.lcm_url, "LCM provider")->type_name("URL");
  app.add_option("--run-id", options.run_id, "join only this run (empty: the first run announced)")->type_name("ID");
  int lanes = -1;
  app.add_option("--lanes", lanes,
                 "the run's robot lanes (fleet-sim --lanes; default: learnt from the world's first control message)")
      ->type_name("K")->check(fleet::common::at_least(0));
  std::string auth_key;
  app.add_option("--auth-key", auth_key,
                 "sign every message and accept only the world's signed ones, with the secret in FILE (the "
                 "world's --auth-key file)")
      ->type_name("FILE");
  app.add_option("--controller", options.controller,
                 controller_list() + " (default: what the world says, else fleet)")
      ->type_name("NAME");
  app.add_option("--param", params,
                 "set a controller parameter (repeatable; applied after the scenario's per-robot parameters)")
      ->type_name("NAME=VALUE")->default_str("")->allow_extra_args(false)->check(fleet::common::name_value());
  app.add_option("--silence-timeout", options.silence_timeout_s, "exit when the world is silent this long [s]")
      ->type_name("SEC");
  app.add_option("--wait-timeout", options.wait_timeout_s, "exit when no world appears this long [s]")
      ->type_name("SEC");
  if (const auto exit_now = fleet::common::parse_flags(app, argc, argv)) return *exit_now;
  if (lanes >= 0) options.lanes = lanes;
  if (id_flag->count() == 0 && ids.empty()) throw fleet::common::FlagError("--id N or --ids A-B is required (see --help)");
  std::vector<int> batch;
  if (!ids.empty()) batch = fleet::common::parse_id_range(ids, "--ids");
  if (!auth_key.empty()) options.auth_secret = fleet::protocol::read_key_file(auth_key);
  for (const std::string& text : params) {
    const auto [key, value] = fleet::common::parse_name_value(text);
    options.params.insert_or_assign(key, value);
  }

  // Fail before joining when the flags alone make a bad controller.
  fleet::agent::ControllerParams controller_params;
  for (const auto& [key, value] : options.params) fleet::agent::set_param(controller_params, key, value);
  fleet::agent::make_controller(options.controller.value_or("fleet"), controller_params);

  fleet::common::install_stop_handlers();
  if (!batch.empty()) return fleet::agent::run_batch_agent_process(options, batch);
  return fleet::agent::run_agent_process(options);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return do_main(argc, argv);
  } catch (const fleet::common::FlagError& error) {
    std::fprintf(stderr, "fleet-agent: %s\n", error.what());
    return fleet::agent::kAgentExitBadInput;
  } catch (const std::invalid_argument& error) {
    std::fprintf(stderr, "fleet-agent: %s\n", error.what());
    return fleet::agent::kAgentExitBadInput;
  } catch (const std::exception& error) {  // not the world's silence: that has its own exit
    std::fprintf(stderr, "fleet-agent: %s\n", error.what());
    return fleet::agent::kAgentExitFailure;
  }
}
