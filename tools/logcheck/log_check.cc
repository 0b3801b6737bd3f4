#include "tools/logcheck/log_check.h"

#include <fleet/fleet_event_t.hpp>
#include <fleet/world_state_t.hpp>

namespace fleet::logcheck {

LogCheck check_log(const std::string& path) {
  log::LogReader reader(path);
  TickContinuity continuity;
  log::LogEvent event;
  const int max_size = 1 << 30;
  while (reader.next(event)) {
    const int size = static_cast<int>(std::min<size_t>(event.data.size(), max_size));
    if (event.channel == "FLEET_WORLD") {
      fleet::world_state_t msg;
      if (msg.decode(event.data.data(), 0, size) == size) continuity.on_world_frame(msg.run_id, msg.tick);
    } else if (event.channel == "FLEET_EVENTS") {
      fleet::fleet_event_t msg;
      if (msg.decode(event.data.data(), 0, size) == size && msg.kind == fleet::fleet_event_t::RUN_END) {
        continuity.on_run_end(msg.run_id);
      }
    }
  }
  return {continuity.report(), reader.report()};
}

}  // namespace fleet::logcheck
