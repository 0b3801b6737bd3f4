#include "protocol/lanes.h"

#include <fcntl.h>
#include <sys/select.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <gtest/gtest.h>

namespace fleet::protocol {
namespace {

TEST(LaneUrl, AddsTheOffsetToTheUdpmPortAndKeepsTheQuery) {
  EXPECT_EQ(lane_url("udpm://239.255.76.67:7667?ttl=0", 3), "udpm://239.255.76.67:7670?ttl=0");
  EXPECT_EQ(lane_url("udpm://239.255.76.67", 2), "udpm://239.255.76.67:7669") << "LCM's default port";
  EXPECT_EQ(lane_url("udpm://239.255.76.67:7667?ttl=0", 0), "udpm://239.255.76.67:7667?ttl=0");
}

TEST(LaneUrl, ProvidersWithoutPortsKeepTheirUrl) { EXPECT_EQ(lane_url("memq://", 5), "memq://"); }

TEST(LaneUrl, BadPortsAreErrors) {
  EXPECT_THROW(lane_url("udpm://239.255.76.67:x?ttl=0", 1), std::invalid_argument);
  EXPECT_THROW(lane_url("udpm://239.255.76.67:65535", 1), std::invalid_argument);
}

TEST(LaneLayout, WithoutLanesEverythingIsOnTheBaseUrl) {
  const LaneLayout layout{0};
  const std::string base = "udpm://239.255.76.67:7667?ttl=0";
  EXPECT_EQ(layout.world_url(base), base);
  EXPECT_EQ(layout.robot_url(base, 7), base);
  EXPECT_EQ(layout.all_urls(base), std::vector<std::string>{base});
}

TEST(LaneLayout, RobotsShareLanesModuloTheirCount) {
  const LaneLayout layout{3};
  const std::string base = "udpm://239.255.76.67:7000?ttl=0";
  EXPECT_EQ(layout.world_url(base), "udpm://239.255.76.67:7001?ttl=0");
  EXPECT_EQ(layout.robot_url(base, 0), "udpm://239.255.76.67:7002?ttl=0");
  EXPECT_EQ(layout.robot_url(base, 4), "udpm://239.255.76.67:7003?ttl=0");
  EXPECT_EQ(layout.robot_url(base, 4), layout.robot_url(base, 1));
  const std::vector<std::string> all = layout.all_urls(base);
  ASSERT_EQ(all.size(), 5u);  // control, world, three robot lanes
  EXPECT_EQ(all.front(), base);
  EXPECT_EQ(all.back(), "udpm://239.255.76.67:7004?ttl=0");
}

bool fcntl_is_closed(int fd) { return fcntl(fd, F_GETFD) == -1; }

// The process's open descriptors (those of /proc/self/fd, without the one
// that reads the directory).
std::vector<int> open_fds() {
  std::vector<int> fds;
  for (const auto& entry : std::filesystem::directory_iterator("/proc/self/fd")) {
    fds.push_back(std::stoi(entry.path().filename().string()));
  }
  std::sort(fds.begin(), fds.end());
  // The iterator's own descriptor is closed by now: keep only the live ones.
  fds.erase(std::remove_if(fds.begin(), fds.end(), [](int fd) { return fcntl_is_closed(fd); }), fds.end());
  return fds;
}

// A udpm URL of its own for this test process (ttl=0: never leaves the host).
std::string private_url() {
  return "udpm://239.255.76.67:" + std::to_string(20000 + getpid() % 7000) + "?ttl=0";
}

struct Sink {
  void on(const lcm::ReceiveBuffer*, const std::string&) {}
};

// LCM's own provider for every URL while it lives (protocol/bus.h).
struct LcmProvider {
  LcmProvider() { setenv("FLEET_LCM_PROVIDER", "lcm", 1); }
  ~LcmProvider() { unsetenv("FLEET_LCM_PROVIDER"); }
};

TEST(LaneFds, OneSubscribedUdpmInstanceHoldsKFdsPerUdpmInstance) {
  const LcmProvider lcm_provider;
  const size_t before = open_fds().size();
  LcmGroup group;
  Sink sink;
  group.at(private_url()).subscribe(".*", &Sink::on, &sink);
  EXPECT_EQ(open_fds().size() - before, static_cast<size_t>(kFdsPerUdpmInstance))
      << "LCM's udpm provider changed: update kFdsPerUdpmInstance and kMaxLanes (protocol/lanes.h)";
}

TEST(LaneFds, AUdpmUrlReadWithoutLcmsThreadHoldsTwo) {
  const size_t before = open_fds().size();
  LcmGroup group;
  Sink sink;
  group.at(private_url()).subscribe(".*", &Sink::on, &sink);
  EXPECT_EQ(open_fds().size() - before, static_cast<size_t>(kFdsPerDirectUdpm));
}

TEST(LaneFds, TheWorldsAndTheLoggersInstancesAtTheMostLanesStayUnderFdSetsize) {
  const LcmProvider lcm_provider;
  const size_t before = open_fds().size();
  LcmGroup group;
  Sink sink;
  const LaneLayout layout{kMaxLanesLcmProvider};
  for (const std::string& url : layout.all_urls(private_url())) group.at(url).subscribe(".*", &Sink::on, &sink);
  const std::vector<int> fds = open_fds();
  EXPECT_EQ(fds.size() - before, static_cast<size_t>(kFdsPerUdpmInstance * (kMaxLanesLcmProvider + 2)));
  EXPECT_LT(fds.back(), FD_SETSIZE) << "LCM's select() would abort on descriptor " << fds.back();
  EXPECT_LE(static_cast<int>(fds.size()), busiest_process_fds(kMaxLanesLcmProvider));
  EXPECT_LT(busiest_process_fds(kMaxLanesLcmProvider), FD_SETSIZE);
  EXPECT_GE(group.handle_timeout(0), 0) << "poll() over every instance works";
}

}  // namespace
}  // namespace fleet::protocol
