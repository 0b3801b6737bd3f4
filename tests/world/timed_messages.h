// For the coordinator's scripted buses: hellos and commands due at a time of
// the fake clock, delivered in time order when the coordinator waits.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "sim/runner/run_bus.h"

namespace fleet::sim::testing {

class TimedMessages {
 public:
  void hello(int64_t at_us, const fleet::hello_t& h) { pending_.push_back({at_us, true, h, {}}); }
  void command(int64_t at_us, const fleet::robot_command_t& c) { pending_.push_back({at_us, false, {}, c}); }

  // A wait of the coordinator from `now_us` for up to `timeout_us`: the clock
  // moves to the first message due in that time and delivers everything due
  // then, or to the end of the wait when none is. Returns the new time.
  int64_t deliver(int64_t now_us, int64_t timeout_us, RunInbox& inbox) {
    const int64_t until = now_us + timeout_us;
    std::stable_sort(pending_.begin(), pending_.end(), [](const Pending& x, const Pending& y) { return x.at < y.at; });
    if (pending_.empty() || pending_.front().at > until) return until;
    const int64_t now = std::max(now_us, pending_.front().at);
    while (!pending_.empty() && pending_.front().at <= now) {
      const Pending p = pending_.front();
      pending_.erase(pending_.begin());
      if (p.is_hello) {
        inbox.on_hello(p.hello);
      } else {
        inbox.on_command(p.command, p.command.robot_id);
      }
    }
    return now;
  }

 private:
  struct Pending {
    int64_t at;
    bool is_hello;
    fleet::hello_t hello;
    fleet::robot_command_t command;
  };
  std::vector<Pending> pending_;
};

}  // namespace fleet::sim::testing
