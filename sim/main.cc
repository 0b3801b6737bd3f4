// fleet-sim: the world process. Parses flags, loads the scenario, hands both
// to run_world_process (sim/runner/world_process.h), which does the rest.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "bench/world_alone.h"
#include "common/cli.h"
#include "common/open_files.h"
#include "common/process_stats.h"
#include "common/thread_pool.h"
#include "common/stop_flag.h"
#include "inproc/inproc_run.h"
#include "protocol/key_file.h"
#include "protocol/lanes.h"
#include "protocol/lcm_connection.h"
#include "sim/runner/world_process.h"
#include "sim/scenario/moving_overrides.h"
#include "sim/scenario/scenario_parser.h"

namespace {

constexpr const char* kDescription = R"(The Fleet world process: an ODE world that publishes one FLEET_SENSORS_<id>
message per robot per tick over LCM and applies each robot's FLEET_COMMAND_<id>.

Forms: fleet-sim --scenario FILE [flags]
       fleet-sim --scenario FILE [--agents N] [--seed S] --check
       fleet-sim --list-scenarios DIR
       fleet-sim --bench --scenario FILE --agents N [--moving M] [--ticks T])";

constexpr const char* kExitCodes = "Exit codes: 0 run completed (all_reached or timeout), 1 aborted, 2 bad input.";

// Every flag of fleet-sim; what has a default here holds it.
struct Flags {
  std::string scenario;
  std::optional<int> agents;
  std::optional<int64_t> seed;
  std::string mode{"lockstep"};
  std::optional<double> max_time_s;
  bool check{false};
  std::string list_scenarios;
  bool bench{false};
  std::optional<int> moving;
  std::optional<double> obstacle_speed_mps;
  std::optional<std::string> moving_kind;
  bool neighbours{false};
  bool track_moving{false};
  int64_t ticks{600};
  bool inproc{false};
  std::string replay;
  int64_t takeover_tick{-1};
  std::vector<int> takeover_robots;
  std::optional<std::string> agent_controller;
  std::vector<std::string> params;
  int threads{fleet::common::default_thread_count()};
  std::vector<std::string> faults;
  std::string auth_key;
  fleet::sim::ProcessOptions process;
};

void declare_flags(CLI::App& app, Flags& f) {
  fleet::common::use_fleet_conventions(app);
  app.add_option("--scenario", f.scenario, "scenario file (YAML, see docs/scenarios.md)")->type_name("FILE");
  app.add_option("--agents", f.agents,
                 "robot count (default: the scenario's); extra robots are placed by the scenario's documented rule")
      ->type_name("N")->check(fleet::common::above(0));
  app.add_option("--seed", f.seed, "scenario seed override (random boxes, walks, noise)")
      ->type_name("S")->check(fleet::common::at_least(0));
  app.add_option("--mode", f.mode, "lockstep (deterministic) or realtime")
      ->type_name("M")->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--max-time", f.max_time_s, "simulated time limit [s] (default: the scenario's)")
      ->type_name("SEC")->check(fleet::common::above(0));
  app.add_option("--lcm-url", f.process.lcm_url, "LCM provider")->type_name("URL");
  app.add_option("--lanes", f.process.lanes,
                 "spread the robots' sensor and command channels over K more UDP ports after the URL's "
                 "(FLEET_WORLD on port+1), so an agent hears only its robot's traffic (0: everything on the "
                 "one URL; above K robots several share a lane); each WELCOME names the robot's lane; at most " +
                     std::to_string(fleet::protocol::max_lanes()) + " (" +
                     std::to_string(fleet::protocol::kMaxLanesLcmProvider) +
                     " with FLEET_LCM_PROVIDER=lcm, which keeps LCM's descriptors under FD_SETSIZE)")
      ->type_name("K")->check(fleet::common::within(0, fleet::protocol::max_lanes()));
  app.add_option("--run-id", f.process.run_id, "run id every message carries (empty: random)")->type_name("ID");
  app.add_option("--auth-key", f.auth_key,
                 "sign every message and accept only signed ones, with the secret in FILE (hex or raw, at least 32 "
                 "bytes, mode 0600; tools/fleet keygen makes one); agents need the same file")
      ->type_name("FILE");
  app.add_option("--controller", f.process.controller,
                 "controller the agents are told to run unless the scenario names one per robot")
      ->type_name("NAME");
  app.add_option("--summary", f.process.summary_path, "write summary.json there at the end")->type_name("FILE");
  app.add_option("--hello-timeout", f.process.hello_timeout_s, "wait this long for every agent's hello [s]")
      ->type_name("SEC")->check(fleet::common::above(0));
  app.add_option("--retry-ms", f.process.retry_ms, "lockstep: re-send sensors to a late agent [ms]")
      ->type_name("MS")->check(fleet::common::above(0));
  app.add_option("--deadline-ms", f.process.deadline_ms, "lockstep: then brake the robot for the tick [ms]")
      ->type_name("MS")->check(fleet::common::above(0));
  app.add_option("--lost-timeout", f.process.lost_timeout_s, "an agent silent this long is lost [s]")
      ->type_name("SEC")->check(fleet::common::above(0));
  app.add_option("--rejoin-timeout", f.process.rejoin_timeout_s,
                 "when every agent is lost, wait this long for one to rejoin before aborting [s]")
      ->type_name("SEC")->check(fleet::common::above(0));
  app.add_option("--command-timeout", f.process.command_timeout_s, "realtime: an older command brakes the robot [s]")
      ->type_name("SEC")->check(fleet::common::above(0));
  app.add_option("--status-interval", f.process.status_interval_s, "status line period on stdout [s]")
      ->type_name("SEC")->check(fleet::common::above(0));
  app.add_option("--fault", f.faults,
                 "inject a fault (repeatable; after the scenario's `faults:`): drop:CHANNEL:P%, "
                 "delay:CHANNEL:TICKS:P%, duplicate:CHANNEL:P%, reorder:CHANNEL:P% on FLEET_SENSORS_<id> or "
                 "FLEET_COMMAND_<id> channels (wildcards * and ?), freeze:ROBOT:A-B (SIGSTOP from tick A to B), "
                 "kill:ROBOT:A[:restart=B] (SIGKILL at tick A; the launcher restarts it at B); drawn from the "
                 "scenario seed (docs/reliability.md, Fault injection)")
      ->type_name("SPEC")->default_str("")->allow_extra_args(false);
  app.add_flag("--check", f.check, "validate the scenario, print robots=N, start nothing");
  app.add_option("--list-scenarios", f.list_scenarios, "print name<TAB>description of every scenario in DIR")
      ->type_name("DIR");
  app.add_flag("--bench", f.bench,
               "no LCM: step the world with the controllers in-process for --ticks ticks, then the same bodies "
               "and rays with a bare ODE loop; print one JSON line");
  app.add_option("--moving", f.moving,
                 "keep the scenario's first M moving obstacles, or add seeded random walkers up to M "
                 "(with --bench: add M, default 20)")
      ->type_name("M")->check(fleet::common::at_least(0));
  app.add_option("--obstacle-speed", f.obstacle_speed_mps, "every moving obstacle moves at MPS")
      ->type_name("MPS")->check(fleet::common::at_least(0));
  app.add_option("--moving-kind", f.moving_kind,
                 "every moving obstacle is blind (passes through everything), static_aware or social_force "
                 "(a pedestrian)")
      ->type_name("K")->check(CLI::IsMember({"blind", "static_aware", "social_force"}));
  app.add_flag("--neighbours", f.neighbours,
               "turn the neighbour sensor on (the robots' beacons), with the scenario's settings or its defaults");
  app.add_flag("--track-moving", f.track_moving,
               "the neighbour sensor (on, with the scenario's settings or its defaults) also reports the moving "
               "obstacles and pedestrians: position, velocity and size, as a tracker on the robot would");
  app.add_option("--ticks", f.ticks, "--bench: ticks to step")->type_name("T")->check(fleet::common::above(0));
  app.add_flag("--inproc", f.inproc,
               "run every robot's agent inside this process (same controllers and commands as fleet-agent; "
               "no agent processes)");
  app.add_option("--agent-controller", f.agent_controller,
                 "--inproc: every robot's controller, as fleet-agent --controller (default: the scenario's)")
      ->type_name("NAME");
  app.add_option("--replay", f.replay,
                 "re-simulate: the agents are LOG's recorded commands (tools/fleet resim; same scenario, flags "
                 "and --run-id as the recorded run)")
      ->type_name("LOG");
  app.add_option("--takeover-tick", f.takeover_tick,
                 "--replay: from tick K the --takeover-robot robots are driven by live in-process agents")
      ->type_name("K")->check(fleet::common::at_least(0));
  app.add_option("--takeover-robot", f.takeover_robots, "--replay: a robot taken over at --takeover-tick (repeatable)")
      ->type_name("ID")->check(fleet::common::at_least(0))->allow_extra_args(false);
  app.add_option("--param", f.params, "--inproc / --takeover-robot: a controller parameter, as fleet-agent --param (repeatable)")
      ->type_name("NAME=VALUE")->default_str("")->allow_extra_args(false)->check(fleet::common::name_value());
  app.add_option("--threads", f.threads,
                 "threads for the world's per-robot and per-pedestrian work (rays, clearances, contacts, social "
                 "forces; with --bench also the in-process controllers); 1 is the serial loop, results are the "
                 "same for any N")
      ->type_name("N")->check(fleet::common::within(1, 64));
}

int list_scenarios(const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  int status = 0;
  for (const fs::path& file : files) {
    try {
      const fleet::sim::Scenario scenario = fleet::sim::load_scenario_file(file.string(), std::nullopt);
      std::printf("%s\t%s\n", file.stem().c_str(), scenario.description.c_str());
    } catch (const std::exception& error) {
      std::fprintf(stderr, "fleet-sim: %s\n", error.what());
      status = fleet::sim::kExitBadInput;
    }
  }
  return status;
}

int run_bench(const fleet::sim::Scenario& arena, const Flags& flags) {
  const int moving = flags.moving.value_or(20);
  const int64_t ticks = flags.ticks;
  fleet::sim::Scenario scenario = arena;
  fleet::sim::set_moving_count(scenario, static_cast<int>(scenario.moving.size()) + moving, scenario.seed);
  const auto ours = fleet::bench::bench_world_alone(scenario, flags.process.controller, ticks, flags.threads);
  const double world_rss_mb = fleet::common::peak_rss_mb();
  const auto bare = fleet::bench::bench_bare_ode(scenario, ticks);
  const double dt = scenario.stepping.dt_s;
  nlohmann::ordered_json line = {
      {"robots", ours.robots},
      {"static_boxes", scenario.boxes.size()},
      {"moving", scenario.moving.size()},
      {"ticks", ticks},
      {"threads", flags.threads},
      {"arena_m", {scenario.arena.size_x_m, scenario.arena.size_y_m}},
      {"ticks_per_s", ours.ticks_per_s()},
      {"rtf", ours.ticks_per_s() * dt},
      {"cpu_ms_per_tick", ticks > 0 ? 1e3 * ours.cpu_s / static_cast<double>(ticks) : 0.0},
      {"bare_ode_ticks_per_s", bare.ticks_per_s()},
      {"overhead", ours.ticks_per_s() > 0.0 ? bare.ticks_per_s() / ours.ticks_per_s() : 0.0},
      {"peak_rss_mb", world_rss_mb},
  };
  std::cout << line.dump() << std::endl;
  return 0;
}

// FLEET_SCENE carries the scenario's text and the flags that changed it, so a
// log can be re-simulated (tools/fleet resim).
void record_how_it_was_made(const Flags& flags, fleet::sim::ProcessOptions& options) {
  std::ifstream in(flags.scenario);
  std::ostringstream text;
  text << in.rdbuf();
  options.scenario_file = std::filesystem::path(flags.scenario).filename().string();
  options.scenario_text = text.str();
  auto& args = options.world_args;
  if (flags.agents) args.insert(args.end(), {"--agents", std::to_string(*flags.agents)});
  if (flags.seed) args.insert(args.end(), {"--seed", std::to_string(*flags.seed)});
  if (flags.max_time_s) args.insert(args.end(), {"--max-time", fleet::common::exact_text(*flags.max_time_s)});
  if (flags.moving) args.insert(args.end(), {"--moving", std::to_string(*flags.moving)});
  if (flags.obstacle_speed_mps) {
    args.insert(args.end(), {"--obstacle-speed", fleet::common::exact_text(*flags.obstacle_speed_mps)});
  }
  if (flags.moving_kind) args.insert(args.end(), {"--moving-kind", *flags.moving_kind});
  if (flags.neighbours) args.push_back("--neighbours");
  if (flags.track_moving) args.push_back("--track-moving");
  for (const std::string& fault : flags.faults) args.insert(args.end(), {"--fault", fault});
}

// The --fault specs after the scenario's own, checked against the run: robots,
// channels, and a restart that comes after the robot is lost (before it, the
// new agent would be refused: the robot is still driven by the killed one).
void add_faults(const Flags& flags, fleet::sim::Scenario& scenario) {
  for (const std::string& text : flags.faults) scenario.faults.push_back(fleet::sim::parse_fault_spec(text));
  fleet::sim::check_faults_for_run(scenario.faults, static_cast<int>(scenario.robots.size()));
  const int lost_after = fleet::sim::lost_after_missed_deadlines(flags.process);
  for (const fleet::sim::FaultSpec& f : scenario.faults) {
    if (flags.inproc && !f.is_message_fault()) {
      throw fleet::common::FlagError("fault '" + f.text + "': --inproc has no agent processes to freeze or kill");
    }
    if (f.kind == fleet::sim::FaultKind::kKill && f.to_tick >= 0 && f.to_tick < f.from_tick + lost_after) {
      throw fleet::common::FlagError("fault '" + f.text + "': the restart tick must be at least " +
                                     std::to_string(f.from_tick + lost_after) + " (tick A + " +
                                     std::to_string(lost_after) +
                                     "): the robot is lost after " + std::to_string(lost_after) +
                                     " missed deadlines in a row (--lost-timeout / --deadline-ms), and only a lost "
                                     "robot takes a new agent");
    }
  }
}

int do_main(int argc, char** argv) {
  Flags flags;
  flags.process.lcm_url = fleet::protocol::kDefaultLcmUrl;
  CLI::App app(kDescription, "fleet-sim");
  app.footer(kExitCodes);
  declare_flags(app, flags);
  if (const auto exit_now = fleet::common::parse_flags(app, argc, argv)) return *exit_now;

  if (!flags.list_scenarios.empty()) return list_scenarios(flags.list_scenarios);
  fleet::common::require_open_files(fleet::protocol::busiest_process_fds(flags.process.lanes),
                                    "--lanes " + std::to_string(flags.process.lanes));
  if (flags.scenario.empty()) throw fleet::common::FlagError("--scenario FILE is required (see --help)");
  if (!flags.auth_key.empty()) {
    if (flags.inproc || flags.bench) {
      throw fleet::common::FlagError("--auth-key is for runs with agent processes (not --inproc or --bench)");
    }
    flags.process.auth_secret = fleet::protocol::read_key_file(flags.auth_key);
  }

  std::optional<uint64_t> seed;
  if (flags.seed) seed = static_cast<uint64_t>(*flags.seed);
  fleet::sim::Scenario scenario = fleet::sim::load_scenario_file(flags.scenario, seed);
  if (flags.agents) fleet::sim::resize_fleet(scenario, *flags.agents);
  if (flags.max_time_s) scenario.stepping.max_time_s = *flags.max_time_s;
  if (flags.bench) return run_bench(scenario, flags);
  if (flags.moving) fleet::sim::set_moving_count(scenario, *flags.moving, scenario.seed);
  if (flags.obstacle_speed_mps) fleet::sim::set_moving_speed(scenario, *flags.obstacle_speed_mps);
  if (flags.moving_kind) {
    fleet::sim::MovingKind kind{};
    if (!fleet::sim::parse_moving_kind(*flags.moving_kind, &kind)) {
      throw fleet::common::FlagError("--moving-kind must be blind, static_aware or social_force, got '" +
                                     *flags.moving_kind + "'");
    }
    fleet::sim::set_moving_kind(scenario, kind);
  }
  if (flags.neighbours) scenario.sensors.neighbours.enabled = true;
  if (flags.track_moving) fleet::sim::track_moving(scenario);
  add_faults(flags, scenario);
  if (flags.check) {
    std::printf("robots=%zu moving=%zu max_time_s=%g\n", scenario.robots.size(), scenario.moving.size(),
                scenario.stepping.max_time_s);
    return 0;
  }

  fleet::sim::ProcessOptions options = flags.process;
  options.lockstep = flags.mode == "lockstep";
  options.threads = flags.threads;
  record_how_it_was_made(flags, options);
  fleet::common::install_stop_handlers();
  fleet::inproc::InprocAgents agents;
  agents.controller = flags.agent_controller;
  for (const std::string& text : flags.params) {
    const auto [name, value] = fleet::common::parse_name_value(text);
    agents.params.insert_or_assign(name, value);
  }
  if (!flags.replay.empty()) {
    if (flags.inproc) throw fleet::common::FlagError("--replay and --inproc exclude each other");
    if ((flags.takeover_tick >= 0) != !flags.takeover_robots.empty()) {
      throw fleet::common::FlagError("--takeover-tick and --takeover-robot go together");
    }
    if (flags.takeover_tick >= 0 && flags.takeover_tick * scenario.stepping.dt_s >= scenario.stepping.max_time_s) {
      throw fleet::common::FlagError("--takeover-tick " + std::to_string(flags.takeover_tick) +
                                     " is past the run's end (max time " +
                                     fleet::common::exact_text(scenario.stepping.max_time_s) + " s)");
    }
    // The recorded run's faults are in its log (its missed deadlines replay as silence; its
    // message faults left the frames as they were); its agents' pids are not ours to signal.
    scenario.faults.clear();
    fleet::inproc::Takeover takeover;
    takeover.from_tick = flags.takeover_tick;
    takeover.robots.insert(flags.takeover_robots.begin(), flags.takeover_robots.end());
    takeover.agents = agents;
    return fleet::inproc::run_replay(scenario, options, flags.replay, takeover);
  }
  if (flags.takeover_tick >= 0 || !flags.takeover_robots.empty()) {
    throw fleet::common::FlagError("--takeover-tick and --takeover-robot need --replay");
  }
  if (flags.inproc) return fleet::inproc::run_inproc(scenario, options, agents);
  if (flags.agent_controller || !flags.params.empty()) {
    throw fleet::common::FlagError(
        "--agent-controller and --param need --inproc or --replay (agent processes take them otherwise)");
  }
  return fleet::sim::run_world_process(scenario, options);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return do_main(argc, argv);
  } catch (const fleet::common::FlagError& error) {
    std::fprintf(stderr, "fleet-sim: %s\n", error.what());
    return fleet::sim::kExitBadInput;
  } catch (const std::invalid_argument& error) {  // a bad --auth-key file; --inproc: a bad controller, parameter or ray layout
    std::fprintf(stderr, "fleet-sim: %s\n", error.what());
    return fleet::sim::kExitBadInput;
  } catch (const fleet::sim::ScenarioError& error) {
    std::fprintf(stderr, "fleet-sim: %s\n", error.what());
    return fleet::sim::kExitBadInput;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "fleet-sim: %s\n", error.what());
    return fleet::sim::kExitAborted;
  }
}
