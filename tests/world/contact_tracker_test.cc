#include "sim/world/contact_tracker.h"

#include <gtest/gtest.h>

namespace fleet::sim {
namespace {

TEST(ContactTracker, OneCollisionPerEpisode) {
  ContactTracker dut(3);
  const BodyTag wall{BodyKind::kStatic, 3};
  int collisions = 0;
  for (int tick = 0; tick < 20; ++tick) {
    dut.begin_tick();
    if (tick >= 2 && tick < 8 && tick != 5) {  // a one-tick flicker is still the same episode
      dut.touch(0, wall);
      dut.touch(0, wall);  // several contact points of one pair
    }
    if (tick == 15) dut.touch(0, wall);  // apart for longer than the gap: a new episode
    collisions += static_cast<int>(dut.end_tick().size());
  }
  EXPECT_EQ(collisions, 2);
}

TEST(ContactTracker, DistinguishesWhatWasHit) {
  ContactTracker dut;
  dut.begin_tick();
  dut.touch(0, {BodyKind::kStatic, 1});
  dut.touch(0, {BodyKind::kRobot, 1});
  dut.touch(1, {BodyKind::kRobot, 0});
  const auto began = dut.end_tick();
  ASSERT_EQ(began.size(), 3u);
}

}  // namespace
}  // namespace fleet::sim
