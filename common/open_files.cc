#include "common/open_files.h"

#include <sys/resource.h>

#include "common/cli.h"

namespace fleet::common {

void require_open_files(int needed, const std::string& what) {
  rlimit limit{};
  if (getrlimit(RLIMIT_NOFILE, &limit) != 0) return;
  if (limit.rlim_cur != RLIM_INFINITY && (limit.rlim_max == RLIM_INFINITY || limit.rlim_cur < limit.rlim_max)) {
    rlimit raised = limit;
    raised.rlim_cur = limit.rlim_max;
    if (setrlimit(RLIMIT_NOFILE, &raised) == 0) limit = raised;
  }
  if (limit.rlim_cur != RLIM_INFINITY && limit.rlim_cur < static_cast<rlim_t>(needed)) {
    throw FlagError(what + " needs " + std::to_string(needed) + " open files but RLIMIT_NOFILE is " +
                    std::to_string(limit.rlim_cur) + ": raise it (ulimit -n " + std::to_string(needed) +
                    ") or use fewer lanes");
  }
}

}  // namespace fleet::common
