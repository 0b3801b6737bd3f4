#include "inproc/replay_log.h"

#include <fleet/fleet_event_t.hpp>

#include "tools/log/log_reader.h"

namespace fleet::inproc {

RecordedCommands read_recorded_commands(const std::string& log_path) {
  RecordedCommands recorded;
  log::LogReader reader(log_path);
  log::LogEvent event;
  const std::string prefix = "FLEET_COMMAND_";
  while (reader.next(event)) {
    const int size = static_cast<int>(event.data.size());
    if (event.channel.compare(0, prefix.size(), prefix) == 0) {
      fleet::robot_command_t command;
      if (command.decode(event.data.data(), 0, size) < 0) continue;
      recorded.commands.emplace(std::make_pair(command.robot_id, command.tick), command);  // the first wins
    } else if (event.channel == "FLEET_EVENTS") {
      fleet::fleet_event_t e;
      if (e.decode(event.data.data(), 0, size) < 0) continue;
      if (e.kind == fleet::fleet_event_t::MISSED_DEADLINE) recorded.missed.emplace(e.robot_id, e.tick);
    }
  }
  return recorded;
}

}  // namespace fleet::inproc
