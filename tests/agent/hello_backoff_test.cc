// The agent's hello schedule (agent/hello_backoff.h): an unanswered agent backs
// off so that a slow world is not flooded, 1000 agents do not repeat in step, and
// the same robot always gets the same schedule.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <vector>

#include "agent/hello_backoff.h"

namespace fleet::agent {
namespace {

TEST(HelloBackoff, IntervalsDoubleUpToTheCapEachWithinHalfToOneAndAHalfOfItsBase) {
  HelloBackoff backoff(7);
  int64_t base = kHelloFirstIntervalUs;
  for (int k = 0; k < 12; ++k) {
    const int64_t interval = backoff.next_interval_us();
    EXPECT_GE(interval, base / 2) << "hello " << k;
    EXPECT_LT(interval, base + base / 2) << "hello " << k;
    base = std::min(base * 2, kHelloMaxIntervalUs);
  }
}

TEST(HelloBackoff, AnAgentTheWorldNeverAnswersSaysHelloFarLessOftenThanEvery200Ms) {
  // 130 s, the launcher's hello timeout at 1000 robots: a fixed 200 ms interval sent 650.
  HelloBackoff backoff(3);
  int hellos = 0;
  for (int64_t t = 0; t < 130 * 1000000LL; t += backoff.next_interval_us()) ++hellos;
  EXPECT_LE(hellos, 70);
  EXPECT_GE(hellos, 30);  // still trying: one at least every 4.8 s
}

TEST(HelloBackoff, TheSameRobotGetsTheSameScheduleAndAResetStartsItOver) {
  HelloBackoff a(42);
  HelloBackoff b(42);
  std::vector<int64_t> first;
  for (int k = 0; k < 8; ++k) {
    first.push_back(a.next_interval_us());
    EXPECT_EQ(first.back(), b.next_interval_us());
  }
  a.reset();
  const int64_t again = a.next_interval_us();
  EXPECT_GE(again, kHelloFirstIntervalUs / 2);
  EXPECT_LT(again, kHelloFirstIntervalUs * 3 / 2);
}

TEST(HelloBackoff, AThousandAgentsStartedTogetherRepeatSpreadOverTheInterval) {
  // Their first repeat falls in [100, 300) ms: in 20 bins of 10 ms each bin holds about 50.
  std::map<int64_t, int> bins;
  for (int id = 0; id < 1000; ++id) ++bins[HelloBackoff(id).next_interval_us() / 10000];
  EXPECT_EQ(bins.size(), 20u);
  for (const auto& [bin, count] : bins) EXPECT_LT(count, 100) << "bin " << bin * 10 << " ms";
}

}  // namespace
}  // namespace fleet::agent
