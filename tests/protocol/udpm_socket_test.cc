// The udpm socket against LCM itself, over loopback multicast: what one
// publishes the other receives, short and fragmented, with the same channel,
// bytes and regular-expression subscriptions.
#include "protocol/udpm_socket.h"

#include <poll.h>
#include <unistd.h>

#include <cstdlib>
#include <numeric>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "protocol/bus.h"
#include "protocol/lcm_connection.h"

namespace fleet::protocol {
namespace {

std::string fresh_url() {
  std::random_device seed;
  const int port = 20000 + static_cast<int>(seed() % 20000);
  return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0&recv_buf_size=2097152";
}

std::vector<uint8_t> bytes(size_t n) {
  std::vector<uint8_t> b(n);
  std::iota(b.begin(), b.end(), uint8_t{3});
  return b;
}

struct Received {
  std::string channel;
  std::vector<uint8_t> data;
  int64_t utime{0};
};

// Handles `fd` through `handle` until `done` or 3 s have passed.
template <class Handle, class Done>
void handle_until(int fd, Handle handle, Done done) {
  for (int i = 0; i < 300 && !done(); ++i) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 10) > 0) {
      ASSERT_EQ(handle(), 0);
    }
  }
}

TEST(UdpmUrl, ParsesLcmsDefaultsAndOptions) {
  const UdpmAddress a = *parse_udpm_url("udpm://239.255.76.67:7700?ttl=1&recv_buf_size=4096");
  EXPECT_EQ(a.port, 7700);
  EXPECT_EQ(a.ttl, 1);
  EXPECT_EQ(a.recv_buf_size, 4096);
  const UdpmAddress d = *parse_udpm_url("udpm://239.255.76.67");
  EXPECT_EQ(d.port, 7667) << "LCM's default port";
  EXPECT_EQ(d.ttl, 0);
  EXPECT_FALSE(parse_udpm_url("memq://").has_value());
}

TEST(UdpmUrl, BadUrlsAreOneLineErrors) {
  EXPECT_THROW(parse_udpm_url("udpm://239.255.76.67:x"), std::invalid_argument);
  EXPECT_THROW(parse_udpm_url("udpm://239.255.76.67:70000"), std::invalid_argument);
  EXPECT_THROW(parse_udpm_url("udpm://nowhere:7667"), std::invalid_argument);
  EXPECT_THROW(parse_udpm_url("udpm://239.255.76.67:7667?ttl=300"), std::invalid_argument);
  try {
    parse_udpm_url("udpm://239.255.76.67:7667?tll=0");
    FAIL() << "a misspelt option must not pass";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("tll"), std::string::npos) << error.what();
  }
}

TEST(UdpmBus, ReceivesWhatLcmPublishesShortAndFragmented) {
  const std::string url = fresh_url();
  Bus bus(url);
  ASSERT_TRUE(bus.direct());
  std::vector<Received> got;
  bus.subscribe_handler("FLEET_COMMAND_[0-9]+", [&got](const lcm::ReceiveBuffer* b, const std::string& c) {
    const auto* p = static_cast<const uint8_t*>(b->data);
    got.push_back({c, std::vector<uint8_t>(p, p + b->data_size), b->recv_utime});
  });
  auto lcm = open_lcm(url);
  const std::vector<uint8_t> small = bytes(60), large = bytes(200000);
  lcm->publish("FLEET_COMMAND_12", small.data(), static_cast<unsigned>(small.size()));
  lcm->publish("FLEET_COMMAND_X", small.data(), static_cast<unsigned>(small.size()));  // no match
  lcm->publish("FLEET_COMMAND_3", large.data(), static_cast<unsigned>(large.size()));
  handle_until(bus.getFileno(), [&bus] { return bus.handle(); }, [&got] { return got.size() >= 2; });
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].channel, "FLEET_COMMAND_12");
  EXPECT_EQ(got[0].data, small);
  EXPECT_GT(got[0].utime, 1600000000000000) << "stamped with the epoch time, as LCM";
  EXPECT_EQ(got[1].channel, "FLEET_COMMAND_3");
  EXPECT_EQ(got[1].data, large);
}

TEST(UdpmBus, LcmReceivesWhatItPublishesShortAndFragmented) {
  const std::string url = fresh_url();
  Bus bus(url);
  auto lcm = open_lcm(url);
  std::vector<Received> got;
  struct Sink {
    std::vector<Received>* got;
    void on(const lcm::ReceiveBuffer* b, const std::string& c) {
      const auto* p = static_cast<const uint8_t*>(b->data);
      got->push_back({c, std::vector<uint8_t>(p, p + b->data_size), b->recv_utime});
    }
  } sink{&got};
  lcm->subscribe("FLEET_.*", &Sink::on, &sink);
  const std::vector<uint8_t> small = bytes(220), large = bytes(150000);
  ASSERT_EQ(bus.publish("FLEET_SENSORS_0", small.data(), static_cast<unsigned>(small.size())), 0);
  ASSERT_EQ(bus.publish("FLEET_WORLD", large.data(), static_cast<unsigned>(large.size())), 0);
  handle_until(lcm->getFileno(), [&lcm] { return lcm->handle(); }, [&got] { return got.size() >= 2; });
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].channel, "FLEET_SENSORS_0");
  EXPECT_EQ(got[0].data, small);
  EXPECT_EQ(got[1].channel, "FLEET_WORLD");
  EXPECT_EQ(got[1].data, large);
}

TEST(UdpmBus, HandlingNeverBlocksAndAHandlerMaySubscribe) {
  const std::string url = fresh_url();
  Bus bus(url);
  EXPECT_EQ(bus.handle(), 0) << "nothing waiting: returns at once";
  int first = 0, later = 0;
  bus.subscribe_handler("A", [&](const lcm::ReceiveBuffer*, const std::string&) {
    ++first;
    bus.subscribe_handler("A", [&later](const lcm::ReceiveBuffer*, const std::string&) { ++later; });
  });
  const uint8_t b = 1;
  bus.publish("A", &b, 1);
  handle_until(bus.getFileno(), [&bus] { return bus.handle(); }, [&first] { return first >= 1; });
  EXPECT_EQ(first, 1);
  EXPECT_EQ(later, 0) << "subscribed during the message: hears the next one";
  bus.publish("A", &b, 1);
  handle_until(bus.getFileno(), [&bus] { return bus.handle(); }, [&later] { return later >= 1; });
  EXPECT_EQ(later, 1);
}

TEST(UdpmBus, TheEnvironmentCanHandEveryUrlToLcm) {
  setenv("FLEET_LCM_PROVIDER", "lcm", 1);
  Bus bus(fresh_url());
  unsetenv("FLEET_LCM_PROVIDER");
  EXPECT_FALSE(bus.direct());
  EXPECT_TRUE(Bus(fresh_url()).direct());
  EXPECT_FALSE(Bus("memq://").direct());
}

TEST(UdpmBus, ABadUrlIsAnErrorNamingIt) {
  try {
    Bus bus("udpm://239.255.76.67:7667?ttl=zero");
    FAIL();
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("ttl=zero"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace fleet::protocol
