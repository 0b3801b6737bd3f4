// What a process reports about itself at the end of a run.
#pragma once

#include <string>

namespace fleet::common {

// Peak resident set of this process [MB], from VmHWM in /proc/self/status
// (getrusage's ru_maxrss would count the parent's RSS before exec too).
double peak_rss_mb();

// This machine's host name as hellos report it ("unknown" when it cannot be read).
std::string host_name();

}  // namespace fleet::common
