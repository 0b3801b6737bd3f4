// Fault specs: what to inject into a run, as text (`tools/fleet run --fault`,
// `fleet-sim --fault`, the scenario's `faults:` list). Pure parsing: every bad
// spec is a std::invalid_argument with one line naming the spec and what is
// wrong. The forms (docs/reliability.md "Fault injection"):
//   drop:GLOB:P%            drop P% of the channel's messages
//   delay:GLOB:TICKS:P%     hold P% of them for TICKS ticks
//   duplicate:GLOB:P%       send P% of them twice
//   reorder:GLOB:P%         hold P% of them back behind the next one
//   freeze:ROBOT:A-B        SIGSTOP robot ROBOT's agent at tick A, SIGCONT at B
//   kill:ROBOT:A[:restart=B]  SIGKILL it at tick A (the launcher restarts it at B)
// GLOB is a channel name with `*` (any run of characters) and `?` (one);
// only FLEET_SENSORS_<id> and FLEET_COMMAND_<id> channels can be faulted.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fleet::sim {

enum class FaultKind { kDrop, kDelay, kDuplicate, kReorder, kFreeze, kKill };

struct FaultSpec {
  std::string text;        // as given, for messages
  FaultKind kind{FaultKind::kDrop};
  std::string channel_glob;  // message faults
  double probability{};      // message faults, in [0, 1]
  int64_t delay_ticks{};     // delay
  int robot_id{-1};          // freeze, kill
  int64_t from_tick{};       // freeze: A; kill: A
  int64_t to_tick{-1};       // freeze: B; kill: the restart tick B, -1 for none

  bool is_message_fault() const { return kind != FaultKind::kFreeze && kind != FaultKind::kKill; }
};

// Parses one spec; throws std::invalid_argument("fault 'SPEC': WHAT").
FaultSpec parse_fault_spec(const std::string& text);

// `*` and `?` wildcards, the whole name.
bool glob_matches(const std::string& glob, const std::string& name);

// Checks specs against a run of `robot_count` robots: a glob that matches no
// sensor or command channel of the run, a robot id out of range, two process
// faults on one robot whose ticks overlap. Throws std::invalid_argument.
void check_faults_for_run(const std::vector<FaultSpec>& faults, int robot_count);

// The name of a kind as summary.json and FLEET_EVENTS spell it.
const char* fault_kind_name(FaultKind kind);

}  // namespace fleet::sim
