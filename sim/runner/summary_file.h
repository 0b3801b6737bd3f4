// summary.json on disk: written atomically, and never lost when the disk says
// no (full, read-only): the cause is named and the summary goes to stdout for
// the launcher (tools/fleet run), which stores it elsewhere.
#pragma once

#include <cstdio>
#include <string>

namespace fleet::sim {

// Writes `json` to PATH.tmp, then renames it to PATH (a reader never sees half
// a file). Returns "" or the failure as "FILE: CAUSE" (strerror), and leaves
// no PATH.tmp behind.
std::string write_summary_file(const std::string& path, const std::string& json);

// The summary as the one stdout line a launcher reads: "summary {...}\n".
std::string summary_line(const std::string& json);

// write_summary_file; on failure one line "fleet-sim: cannot write the summary:
// FILE: CAUSE" on `errors` and summary_line on `out`. Returns whether the file
// was written.
bool save_summary(const std::string& path, const std::string& json, std::FILE* out, std::FILE* errors);

}  // namespace fleet::sim
