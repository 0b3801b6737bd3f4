// Checks a lockstep run's log: one FLEET_WORLD per tick from 0, none missing,
// none repeated, and whether the run's end made it into the log.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fleet::logcheck {

struct ContinuityReport {
  int64_t world_frames{};
  int64_t first_tick{-1};
  int64_t last_tick{-1};
  int64_t missing_ticks{};           // ticks between first and last without a frame
  int64_t repeated_ticks{};          // frames whose tick was already seen
  std::vector<int64_t> first_gaps;   // up to 10 missing ticks, for the message
  bool run_end_seen{};
  std::string run_id;                // of the first frame
  int64_t foreign_frames{};          // frames of another run id

  bool continuous() const { return world_frames > 0 && first_tick == 0 && missing_ticks == 0 && repeated_ticks == 0; }
};

class TickContinuity {
 public:
  void on_world_frame(const std::string& run_id, int64_t tick);
  void on_run_end(const std::string& run_id);
  // Computed on demand: gaps are only known once every frame has been seen.
  ContinuityReport report() const;

 private:
  ContinuityReport report_;
  std::vector<bool> seen_;
};

// One line for people: "1200 FLEET_WORLD frames, ticks 0..1199, continuous".
std::string describe(const ContinuityReport& report);

}  // namespace fleet::logcheck
