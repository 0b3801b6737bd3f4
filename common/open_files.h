// The process's open-file limit (RLIMIT_NOFILE), raised before a process opens
// a socket per lane: the soft limit is often 1024 while the hard one allows more.
#pragma once

#include <string>

namespace fleet::common {

// Raises the soft limit to the hard one where allowed; throws FlagError (exit 2)
// with one line naming `what` when even that is below `needed` descriptors.
void require_open_files(int needed, const std::string& what);

}  // namespace fleet::common
