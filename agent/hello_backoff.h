// When an agent says hello again: exponential backoff with per-robot jitter.
// A hello that went unanswered is repeated after 200 ms, then 400, 800, ... up to
// 3.2 s, each interval scaled by a factor in [0.5, 1.5) drawn from a stream seeded
// by the robot id, so 1000 agents started together do not repeat in step and the
// world is not flooded while it is slow to answer. Pure: the same robot id gives the
// same schedule. The jitter only moves the wall-clock time of a hello; nothing the
// simulation computes depends on it (lockstep ticking starts after every hello).
#pragma once

#include <cstdint>

namespace fleet::agent {

inline constexpr int64_t kHelloFirstIntervalUs = 200000;
inline constexpr int64_t kHelloMaxIntervalUs = 3200000;

class HelloBackoff {
 public:
  explicit HelloBackoff(int robot_id);

  // The wait after the hello just sent before the next one.
  int64_t next_interval_us();
  // The world answered (or a new run began): the next wait is the first again.
  void reset() { base_us_ = kHelloFirstIntervalUs; }

 private:
  uint64_t state_;
  int64_t base_us_{kHelloFirstIntervalUs};
};

}  // namespace fleet::agent
