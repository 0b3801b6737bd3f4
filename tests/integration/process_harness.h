// Real processes for integration tests: each child in its own process group,
// its output in a log file, torn down with its group when the test ends.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace fleet::testing {

class Child {
 public:
  Child(const std::vector<std::string>& argv, const std::string& log_path);
  ~Child();  // SIGTERM to the group, then SIGKILL; always reaped
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  // The exit code (128 + signal when killed), or nothing when still running after timeout_s.
  std::optional<int> wait_for(double timeout_s);
  void signal_group(int sig) const;
  // Stops the whole group: SIGTERM, a grace period, SIGKILL; returns the exit code.
  int terminate(double grace_s = 2.0);

 private:
  pid_t pid_{-1};
  std::optional<int> status_;
};

// A udpm URL on a port of its own (ttl=0: the host only), so tests running in
// parallel never hear each other.
std::string unique_lcm_url();
// A fresh empty directory under the build tree's test area.
std::string fresh_dir(const std::string& name);
// Polls for a file to appear (a readiness handshake with a deadline).
bool wait_for_file(const std::string& path, double timeout_s);
// Pids of live processes whose command line contains `needle`.
std::vector<pid_t> processes_mentioning(const std::string& needle);
std::string read_file(const std::string& path);
// Polls a log file until it contains `text` (a handshake on what a process printed).
bool wait_for_text(const std::string& path, const std::string& text, double timeout_s);

}  // namespace fleet::testing
