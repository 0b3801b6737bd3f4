// fleet-lcm-pingpong: the LCM floor under the lockstep loop. One process forks
// an echo child; the parent publishes a robot_sensors_t-sized message on
// BENCH_PING, the child republishes the same bytes on BENCH_PONG, and the
// parent counts round trips per second. A lockstep tick cannot be faster than
// one such round trip, so `tools/fleet bench` compares lockstep ticks/s with it.
//
//   parent --BENCH_PING--> echo child --BENCH_PONG--> parent   (tick = sequence)
//
// The transport is the processes' own (protocol/bus.h): a udpm URL is read
// without LCM's receive thread unless FLEET_LCM_PROVIDER=lcm.
//
// The handshake is part of the protocol: the parent re-sends ping 0 until the
// first pong arrives, so no sleep waits for the child to subscribe.
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fleet/robot_sensors_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include "common/cli.h"
#include "common/stop_flag.h"
#include "common/wall_clock.h"
#include "protocol/bus.h"
#include "protocol/lanes.h"
#include "protocol/sensor_layout.h"

namespace {

constexpr const char* kDescription = R"(Measures LCM round trips per second between this process and a forked echo
process, with messages of a robot_sensors_t's size (7 rays). Prints one JSON
line: round_trips, elapsed_s, round_trips_per_s, message_bytes, p50_us, p99_us,
max_us, resends.)";

constexpr const char* kPingChannel = "BENCH_PING";
constexpr const char* kPongChannel = "BENCH_PONG";
constexpr const char* kStopChannel = "BENCH_STOP";
constexpr int kResendAfterMs = 200;      // a lost datagram is re-sent after this
constexpr int kGiveUpAfterResends = 50;  // ~10 s of silence: the echo is not there

// A message the size of what the world sends each robot each tick.
fleet::robot_sensors_t make_sensor_message() {
  fleet::robot_sensors_t msg{};
  msg.run_id = "0123456789ab";  // run ids are 12 hex characters
  msg.robot_id = 0;
  msg.num_rays = fleet::protocol::kSensorCount;
  for (const auto& slot : fleet::protocol::kSensorLayout) {
    fleet::ray_reading_t ray{};
    ray.angle_rad = static_cast<float>(slot.angle_rad);
    ray.max_range_m = 4.0f;
    ray.range_m = 4.0f;
    msg.rays.push_back(ray);
  }
  return msg;
}

class Echo {
 public:
  explicit Echo(fleet::protocol::Bus* lcm) : lcm_(lcm) {}
  void on_ping(const lcm::ReceiveBuffer* buffer, const std::string&) {
    lcm_->publish(kPongChannel, buffer->data, buffer->data_size);
  }
  void on_stop(const lcm::ReceiveBuffer*, const std::string&) { stop_ = true; }
  bool stopped() const { return stop_; }

 private:
  fleet::protocol::Bus* lcm_;
  bool stop_{};
};

// The child: echoes until told to stop, signalled, or orphaned.
int run_echo(const std::string& url, pid_t parent) {
  fleet::protocol::LcmGroup group;
  fleet::protocol::Bus* lcm = &group.at(url);
  Echo echo(lcm);
  lcm->subscribe(kPingChannel, &Echo::on_ping, &echo);
  lcm->subscribe(kStopChannel, &Echo::on_stop, &echo);
  while (!echo.stopped() && !fleet::common::stop_requested() && getppid() == parent) {
    if (group.handle_timeout(100) < 0) return 1;
  }
  return 0;
}

class Pinger {
 public:
  Pinger(fleet::protocol::LcmGroup* group, fleet::protocol::Bus* lcm, fleet::robot_sensors_t msg)
      : group_(group), lcm_(lcm), msg_(std::move(msg)) {
    lcm_->subscribe(kPongChannel, &Pinger::on_pong, this);
  }

  // One round trip of sequence number `seq`; returns its time [us].
  int64_t round_trip(int64_t seq) {
    msg_.tick = seq;
    answered_ = false;
    const int64_t start_us = fleet::common::monotonic_us();
    lcm_->publish(kPingChannel, &msg_);
    int silent = 0;
    while (!answered_) {
      if (fleet::common::stop_requested()) throw std::runtime_error("interrupted");
      const int handled = group_->handle_timeout(kResendAfterMs);
      if (handled < 0) throw std::runtime_error("LCM receive failed");
      if (handled == 0 && !answered_) {
        if (++silent > kGiveUpAfterResends) {
          throw std::runtime_error("no echo on " + std::string(kPongChannel) + " for " +
                                   std::to_string(kGiveUpAfterResends * kResendAfterMs / 1000) +
                                   " s (is multicast on loopback working?)");
        }
        ++resends_;
        lcm_->publish(kPingChannel, &msg_);
      }
    }
    return fleet::common::monotonic_us() - start_us;
  }

  void on_pong(const lcm::ReceiveBuffer* buffer, const std::string&) {
    fleet::robot_sensors_t reply;
    if (reply.decode(buffer->data, 0, static_cast<int>(buffer->data_size)) < 0) return;
    if (reply.tick == msg_.tick) answered_ = true;  // a late duplicate of a resend is ignored
  }

  int message_bytes() const { return msg_.getEncodedSize(); }
  int64_t resends() const { return resends_; }

 private:
  fleet::protocol::LcmGroup* group_;
  fleet::protocol::Bus* lcm_;
  fleet::robot_sensors_t msg_;
  bool answered_{};
  int64_t resends_{};
};

double percentile_us(std::vector<int64_t> sorted, double fraction) {
  if (sorted.empty()) return 0.0;
  const auto index = static_cast<size_t>(fraction * static_cast<double>(sorted.size() - 1) + 0.5);
  return static_cast<double>(sorted[std::min(index, sorted.size() - 1)]);
}

// Stops the echo child: a stop message, then SIGTERM if it has not exited.
void stop_child(fleet::protocol::LcmGroup* group, fleet::protocol::Bus* lcm, pid_t child) {
  fleet::robot_sensors_t stop{};
  for (int attempt = 0; attempt < 20; ++attempt) {
    lcm->publish(kStopChannel, &stop);
    group->handle_timeout(50);
    int status = 0;
    if (waitpid(child, &status, WNOHANG) == child) return;
  }
  kill(child, SIGTERM);
  int status = 0;
  waitpid(child, &status, 0);
}

int measure(const std::string& url, pid_t child, long long count, long long warmup) {
  fleet::protocol::LcmGroup group;
  fleet::protocol::Bus* lcm = &group.at(url);
  Pinger pinger(&group, lcm, make_sensor_message());
  std::vector<int64_t> times_us;
  times_us.reserve(static_cast<size_t>(count));
  int64_t elapsed_us = 0;
  try {
    int64_t seq = 0;
    // The first round trip is the readiness handshake: it is re-sent until the child listens.
    for (long long i = 0; i < warmup + 1; ++i) pinger.round_trip(seq++);
    const int64_t start_us = fleet::common::monotonic_us();
    for (long long i = 0; i < count; ++i) times_us.push_back(pinger.round_trip(seq++));
    elapsed_us = fleet::common::monotonic_us() - start_us;
  } catch (...) {
    stop_child(&group, lcm, child);
    throw;
  }
  stop_child(&group, lcm, child);
  std::sort(times_us.begin(), times_us.end());
  const double elapsed_s = static_cast<double>(elapsed_us) * 1e-6;
  std::printf(
      "{\"round_trips\": %lld, \"elapsed_s\": %.6f, \"round_trips_per_s\": %.1f, "
      "\"message_bytes\": %d, \"p50_us\": %.1f, \"p99_us\": %.1f, \"max_us\": %.1f, "
      "\"resends\": %lld, \"lcm_url\": \"%s\"}\n",
      count, elapsed_s, static_cast<double>(count) / elapsed_s, pinger.message_bytes(),
      percentile_us(times_us, 0.5), percentile_us(times_us, 0.99),
      static_cast<double>(times_us.back()), static_cast<long long>(pinger.resends()),
      url.c_str());
  return 0;
}

int do_main(int argc, char** argv) {
  // A private port derived from the process id, below the ephemeral ports.
  std::string url = "udpm://239.255.76.67:" + std::to_string(10000 + getpid() % 18000) + "?ttl=0";
  long long count = 20000;
  long long warmup = 500;
  CLI::App app(kDescription, "fleet-lcm-pingpong");
  fleet::common::use_fleet_conventions(app);
  app.footer("Exit codes: 0 done, 1 LCM failure or no echo, 2 bad flags.");
  app.add_option("--lcm-url", url, "LCM provider")->type_name("URL");
  app.add_option("--count", count, "round trips to time")->type_name("N")->check(fleet::common::above(0));
  app.add_option("--warmup", warmup, "untimed round trips first")->type_name("N")->check(fleet::common::at_least(0));
  if (const auto exit_now = fleet::common::parse_flags(app, argc, argv)) return *exit_now;

  fleet::protocol::Bus check(url);  // a bad URL fails here once, not in both processes
  fleet::common::install_stop_handlers();
  const pid_t parent = getpid();
  std::fflush(stdout);
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error("fork failed: errno " + std::to_string(errno));
  if (child == 0) {
    int code = 1;
    try {
      code = run_echo(url, parent);
    } catch (const std::exception& error) {
      std::cerr << "fleet-lcm-pingpong echo: " << error.what() << "\n";
    }
    _exit(code);
  }
  return measure(url, child, count, warmup);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return do_main(argc, argv);
  } catch (const fleet::common::FlagError& error) {
    std::cerr << "fleet-lcm-pingpong: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "fleet-lcm-pingpong: " << error.what() << "\n";
    return 1;
  }
}
