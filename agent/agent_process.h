// The fleet-agent process: one robot's controller wired to LCM.
//
//   FLEET_CONTROL (ANNOUNCE: learn run id; WELCOME: scenario params; STOP: exit)
//   FLEET_SENSORS_<id> ──> Observation ──> Controller::step ──> FLEET_COMMAND_<id>
//   FLEET_HELLO <── repeated until welcomed, with backoff (hello_backoff.h), on the
//                   robot's lane; the world answers there (lcm_run_bus.h)
// With a key (auth_secret, protocol/message_auth.h) it signs what it sends and
// hears only what the world signed: ANNOUNCE too, so a forger cannot name the run.
// A re-sent tick is answered with the same command: no tick is computed twice.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agent/robot_agent.h"

namespace fleet::agent {

struct AgentOptions {
  int robot_id{};
  std::string lcm_url;
  std::string run_id;                     // empty: join the first run announced
  // The run's robot lanes (fleet-sim --lanes, protocol/lanes.h) when the launcher
  // knows them: the first hello goes on the robot's lane at once. Unset: learnt
  // from the world's first control message (after 0.2 s without one: hello on
  // the control lane).
  std::optional<int> lanes;
  std::vector<uint8_t> auth_secret;       // --auth-key: sign and verify every message (empty: none)
  std::optional<std::string> controller;  // set: overrides the scenario's
  std::map<std::string, double> params;   // --param overrides, applied last
  double silence_timeout_s{5.0};          // world silent this long after joining: exit
  double wait_timeout_s{60.0};            // no world at all this long: exit
  ControllerFactory make{make_controller};  // tests drive robots with their own controllers
};

inline constexpr int kAgentExitDone = 0;      // the run ended (STOP)
inline constexpr int kAgentExitSilent = 1;    // the world vanished or never came
inline constexpr int kAgentExitBadInput = 2;  // bad flags, parameters or sensor layout
inline constexpr int kAgentExitRefused = 3;   // the world refused this agent
inline constexpr int kAgentExitFailure = 4;   // anything else: LCM could not be opened, an internal error

int run_agent_process(const AgentOptions& options);

}  // namespace fleet::agent
