#include "tools/logger/arrival_order.h"

#include <gtest/gtest.h>

namespace fleet::logger {
namespace {

void add(ArrivalOrder& order, const std::string& channel, int64_t utime) {
  const uint8_t byte = static_cast<uint8_t>(utime);
  order.add(channel, &byte, 1, utime);
}

std::vector<std::string> release(ArrivalOrder& order, int64_t before, bool everything = false) {
  std::vector<std::string> written;
  order.release_before(before, [&written](const HeldMessage& m) { written.push_back(m.channel); }, everything);
  return written;
}

TEST(ArrivalOrder, LanesReadOneAfterTheOtherComeOutByArrival) {
  ArrivalOrder order;
  // The world lane read first, then a robot lane whose command came in between.
  add(order, "FLEET_WORLD", 10);
  add(order, "FLEET_WORLD", 30);
  add(order, "FLEET_COMMAND_0", 20);
  EXPECT_EQ(release(order, 100), (std::vector<std::string>{"FLEET_WORLD", "FLEET_COMMAND_0", "FLEET_WORLD"}));
  EXPECT_EQ(order.held(), 0u);
}

TEST(ArrivalOrder, WhatArrivedAfterTheReadBeganWaitsForTheNextRead) {
  ArrivalOrder order;
  add(order, "A", 50);  // came after the read began at 40: a lane read earlier may still hold older ones
  add(order, "B", 30);
  EXPECT_EQ(release(order, 40), std::vector<std::string>{"B"});
  EXPECT_EQ(order.held(), 1u);
  add(order, "C", 45);  // read next time, older than the held one
  EXPECT_EQ(release(order, 60), (std::vector<std::string>{"C", "A"}));
}

TEST(ArrivalOrder, EqualTimesKeepTheirReadOrderAndTheEndReleasesEverything) {
  ArrivalOrder order;
  add(order, "first", 70);
  add(order, "second", 70);
  add(order, "later", 90);
  EXPECT_TRUE(release(order, 10).empty());
  EXPECT_EQ(release(order, 0, true), (std::vector<std::string>{"first", "second", "later"}));
  EXPECT_EQ(order.held(), 0u);
}

TEST(ArrivalOrder, TheBytesComeOutAsTheyWentIn) {
  ArrivalOrder order;
  const uint8_t data[] = {1, 2, 3, 4};
  order.add("X", data, sizeof data, 5);
  std::vector<uint8_t> out;
  int64_t utime = 0;
  order.release_before(10, [&](const HeldMessage& m) {
    out = m.data;
    utime = m.recv_utime;
  });
  EXPECT_EQ(out, (std::vector<uint8_t>{1, 2, 3, 4}));
  EXPECT_EQ(utime, 5);
}

}  // namespace
}  // namespace fleet::logger
