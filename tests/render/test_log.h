// Test helpers: writing real LCM event logs with lcm_eventlog_write_event, and
// a synthetic but plausible world to put in them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <fleet/world_state_t.hpp>

namespace fleet::test {

struct RawEvent {
  int64_t timestamp_us{};
  std::string channel;
  std::vector<uint8_t> data;
};

// Writes `events` to `path` through LCM's writer; throws on failure.
void write_log(const std::string& path, const std::vector<RawEvent>& events);

template <class T>
RawEvent encode_event(const std::string& channel, const T& message, int64_t timestamp_us) {
  RawEvent event{timestamp_us, channel, {}};
  event.data.resize(static_cast<size_t>(message.getEncodedSize()));
  message.encode(event.data.data(), 0, static_cast<int>(event.data.size()));
  return event;
}

// Frame `tick` of a 60 Hz run: a 20 m x 14 m arena with walls, three boxes, one
// moving obstacle, and `robots` robots crossing the arena along straight lines
// (robot 0 from (-8, -4) to (8, -4), robot 1 from (-8, 4) to (8, 4), ...).
world_state_t synthetic_frame(int64_t tick, int robots);

// `frames` FLEET_WORLD events of synthetic_frame, interleaved with some other
// channels a real run has.
std::vector<RawEvent> synthetic_run(int frames, int robots);

// Reads a whole file / writes bytes to a file.
std::vector<uint8_t> read_bytes(const std::string& path);
void write_bytes(const std::string& path, const std::vector<uint8_t>& bytes);

// A fresh, empty directory under the system temp dir, named after `tag`.
std::string make_temp_dir(const std::string& tag);

}  // namespace fleet::test
