// A 10^6 m arena costs the world what its bodies cost, not its area: the real
// fleet-sim steps the world alone (--bench) in tools/bench/scenes/arena_1e6.yaml
// (walls, 120 cubes, 10 robots) and reports its peak RSS, which must stay
// under 50 MB (a dense grid of that arena did not fit in memory). Memory, not
// time, is what is checked. A thread count out of range is bad input.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/integration/process_harness.h"

namespace fleet::testing {
namespace {

nlohmann::json bench_line(const std::string& scene, const std::string& threads) {
  const std::string dir = fresh_dir("large_arena_" + scene + "_" + threads);
  const std::string log = dir + "/sim.log";
  Child sim({std::string(FLEET_BINARY_DIR) + "/sim/fleet-sim", "--bench", "--scenario",
             std::string(FLEET_SOURCE_DIR) + "/tools/bench/scenes/" + scene + ".yaml", "--moving", "0", "--ticks",
             "60", "--controller", "thesis", "--threads", threads},
            log);
  const auto code = sim.wait_for(120.0);
  EXPECT_EQ(code, std::optional<int>(0)) << read_file(log);
  const std::string text = read_file(log);
  const auto start = text.find('{');
  if (start == std::string::npos) return {};
  return nlohmann::json::parse(text.substr(start, text.find('\n', start) - start), nullptr, false);
}

TEST(LargeArena, MegametreArenaWorldStaysUnder50MB) {
  for (const std::string threads : {"1", "2"}) {
    const nlohmann::json line = bench_line("arena_1e6", threads);
    ASSERT_TRUE(line.is_object()) << "no JSON line from fleet-sim --bench";
    EXPECT_EQ(line["arena_m"][0].get<double>(), 1e6);
    EXPECT_EQ(line["robots"].get<int>(), 10);
    EXPECT_EQ(line["static_boxes"].get<int>(), 120);  // the cubes (the walls come on top)
    EXPECT_GT(line["peak_rss_mb"].get<double>(), 0.0);
    EXPECT_LT(line["peak_rss_mb"].get<double>(), 50.0) << "threads " << threads;
  }
}

TEST(LargeArena, ThreadCountOutsideOneToSixtyFourIsBadInput) {
  for (const std::string threads : {"0", "65"}) {
    const std::string log = fresh_dir("large_arena_threads_" + threads) + "/sim.log";
    Child sim({std::string(FLEET_BINARY_DIR) + "/sim/fleet-sim", "--bench", "--scenario",
               std::string(FLEET_SOURCE_DIR) + "/tools/bench/scenes/arena_1e6.yaml", "--threads", threads},
              log);
    EXPECT_EQ(sim.wait_for(30.0), std::optional<int>(2));
    EXPECT_EQ(read_file(log), "fleet-sim: --threads: must be in [1, 64], got " + threads + " (see --help)\n");
  }
}

}  // namespace
}  // namespace fleet::testing
