// Reading what a recorded run's agents did, for tools/fleet resim.
#pragma once

#include <string>

#include "inproc/replay_bus.h"

namespace fleet::inproc {

// Every FLEET_COMMAND_<id> of the log (the first per robot and tick) and every
// MISSED_DEADLINE event. Throws std::runtime_error naming the log when it
// cannot be read.
RecordedCommands read_recorded_commands(const std::string& log_path);

}  // namespace fleet::inproc
