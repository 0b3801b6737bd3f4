// Reads a run's log and checks its tick continuity (the I/O half of fleet-logcheck).
#pragma once

#include <string>

#include "tools/log/log_reader.h"
#include "tools/logcheck/tick_continuity.h"

namespace fleet::logcheck {

struct LogCheck {
  ContinuityReport continuity;
  log::ReadReport read;
};

// Throws std::runtime_error when the log cannot be opened.
LogCheck check_log(const std::string& path);

}  // namespace fleet::logcheck
