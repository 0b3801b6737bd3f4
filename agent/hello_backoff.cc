#include "agent/hello_backoff.h"

#include <algorithm>

namespace fleet::agent {
namespace {

// splitmix64: a small, well-mixed stream; one per robot.
uint64_t next_u64(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

HelloBackoff::HelloBackoff(int robot_id) : state_(0x48454c4c4fULL ^ static_cast<uint64_t>(static_cast<uint32_t>(robot_id))) {}

int64_t HelloBackoff::next_interval_us() {
  const double u = static_cast<double>(next_u64(state_) >> 11) * (1.0 / 9007199254740992.0);  // [0, 1)
  const int64_t interval = static_cast<int64_t>(static_cast<double>(base_us_) * (0.5 + u));
  base_us_ = std::min(base_us_ * 2, kHelloMaxIntervalUs);
  return interval;
}

}  // namespace fleet::agent
