#include "protocol/udpm_wire.h"

#include <numeric>
#include <stdexcept>

#include <gtest/gtest.h>

namespace fleet::protocol::udpm {
namespace {

std::vector<uint8_t> bytes(size_t n) {
  std::vector<uint8_t> b(n);
  std::iota(b.begin(), b.end(), uint8_t{7});
  return b;
}

TEST(UdpmWire, AShortMessageIsOneLc02Datagram) {
  const std::vector<uint8_t> data = bytes(220);
  std::vector<Datagram> out;
  encode(5, "FLEET_SENSORS_3", data.data(), data.size(), out);
  ASSERT_EQ(out.size(), 1u);
  const Datagram& d = out[0];
  ASSERT_EQ(d.size(), kShortHeaderBytes + 16 + 220);
  EXPECT_EQ(std::string(d.begin(), d.begin() + 4), "LC02");
  EXPECT_EQ(d[7], 5) << "big-endian sequence number";
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(d.data() + 8)), "FLEET_SENSORS_3");
  Reassembler r;
  Message m;
  ASSERT_TRUE(r.feed(d.data(), d.size(), 1, 42, m));
  EXPECT_EQ(m.channel, "FLEET_SENSORS_3");
  EXPECT_EQ(m.data, data);
  EXPECT_EQ(m.recv_utime, 42);
}

TEST(UdpmWire, ALargeMessageIsSplitAsLcmSplitsIt) {
  // LCM 1.3.1 sends 70,000 bytes on "X" as 65,507 + 4,535 bytes (measured with a raw socket).
  const std::vector<uint8_t> data = bytes(70000);
  std::vector<Datagram> out;
  encode(1, "X", data.data(), data.size(), out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].size(), 65507u);
  EXPECT_EQ(out[1].size(), 4535u);
  EXPECT_EQ(std::string(out[1].begin(), out[1].begin() + 4), "LC03");
  Reassembler r;
  Message m;
  EXPECT_FALSE(r.feed(out[0].data(), out[0].size(), 9, 1, m));
  EXPECT_EQ(r.partial(), 1u);
  ASSERT_TRUE(r.feed(out[1].data(), out[1].size(), 9, 2, m));
  EXPECT_EQ(m.channel, "X");
  EXPECT_EQ(m.data, data);
  EXPECT_EQ(m.recv_utime, 2) << "stamped by its last datagram, as LCM";
  EXPECT_EQ(r.partial(), 0u);
}

TEST(UdpmWire, FragmentsOutOfOrderAndFromTwoSendersStillJoin) {
  const std::vector<uint8_t> a = bytes(140000), b = bytes(90000);
  std::vector<Datagram> da, db;
  encode(1, "A", a.data(), a.size(), da);
  encode(1, "B", b.data(), b.size(), db);
  ASSERT_EQ(da.size(), 3u);
  Reassembler r;
  Message m;
  EXPECT_FALSE(r.feed(da[2].data(), da[2].size(), 1, 0, m));
  EXPECT_FALSE(r.feed(db[0].data(), db[0].size(), 2, 0, m));
  EXPECT_FALSE(r.feed(da[0].data(), da[0].size(), 1, 0, m));
  ASSERT_TRUE(r.feed(db[1].data(), db[1].size(), 2, 0, m));
  EXPECT_EQ(m.channel, "B");
  EXPECT_EQ(m.data, b);
  ASSERT_TRUE(r.feed(da[1].data(), da[1].size(), 1, 0, m));
  EXPECT_EQ(m.channel, "A");
  EXPECT_EQ(m.data, a);
}

TEST(UdpmWire, ALostFragmentDropsOnlyItsMessage) {
  const std::vector<uint8_t> data = bytes(70000);
  std::vector<Datagram> first, second;
  encode(1, "X", data.data(), data.size(), first);
  encode(2, "X", data.data(), data.size(), second);
  Reassembler r;
  Message m;
  EXPECT_FALSE(r.feed(first[0].data(), first[0].size(), 1, 0, m));  // its second fragment is lost
  EXPECT_FALSE(r.feed(second[0].data(), second[0].size(), 1, 0, m));
  ASSERT_TRUE(r.feed(second[1].data(), second[1].size(), 1, 0, m));
  EXPECT_EQ(m.data, data);
  EXPECT_EQ(r.discarded(), 1);
}

TEST(UdpmWire, WhatIsNotLcmIsDiscardedNotDelivered) {
  Reassembler r;
  Message m;
  const uint8_t junk[] = {'H', 'T', 'T', 'P', '/', '1', '.', '1', ' ', '2'};
  EXPECT_FALSE(r.feed(junk, sizeof junk, 1, 0, m));
  const uint8_t too_short[] = {'L', 'C', '0', '2'};
  EXPECT_FALSE(r.feed(too_short, sizeof too_short, 1, 0, m));
  Datagram unterminated = {'L', 'C', '0', '2', 0, 0, 0, 1, 'A', 'B'};
  EXPECT_FALSE(r.feed(unterminated.data(), unterminated.size(), 1, 0, m));
  // A fragment claiming bytes past its message's end.
  const std::vector<uint8_t> data = bytes(70000);
  std::vector<Datagram> out;
  encode(3, "X", data.data(), data.size(), out);
  out[1][12] = 0xff;  // fragment offset
  EXPECT_FALSE(r.feed(out[0].data(), out[0].size(), 1, 0, m));
  EXPECT_FALSE(r.feed(out[1].data(), out[1].size(), 1, 0, m));
  EXPECT_EQ(r.discarded(), 4);
  EXPECT_EQ(r.partial(), 0u);
}

TEST(UdpmWire, ChannelsLcmRefusesAreRefused) {
  std::vector<Datagram> out;
  const uint8_t b = 0;
  EXPECT_THROW(encode(0, "", &b, 1, out), std::invalid_argument);
  EXPECT_THROW(encode(0, std::string(64, 'C'), &b, 1, out), std::invalid_argument);
  EXPECT_NO_THROW(encode(0, std::string(63, 'C'), &b, 1, out));
}

TEST(UdpmWire, PartialMessagesAreBounded) {
  const std::vector<uint8_t> data = bytes(70000);
  std::vector<Datagram> out;
  encode(1, "X", data.data(), data.size(), out);
  Reassembler r;
  Message m;
  for (uint64_t sender = 0; sender < Reassembler::kMaxSenders + 10; ++sender) {
    r.feed(out[0].data(), out[0].size(), sender, 0, m);
  }
  EXPECT_EQ(r.partial(), Reassembler::kMaxSenders);
}

}  // namespace
}  // namespace fleet::protocol::udpm
