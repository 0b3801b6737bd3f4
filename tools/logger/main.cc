// fleet-logger: records every message of an LCM URL into an LCM event log
// (LCM's own log format and writer; lcm-logplayer and lcm-logger's readers
// read it). It exists because lcm-logger 1.3.1 keeps LCM's default
// subscription queue of 30 messages and drops messages when a lockstep world
// publishes in bursts faster than it is scheduled; here the queue is
// unbounded and the kernel receive buffer is the URL's recv_buf_size. It reads
// a run's lanes itself (protocol/bus.h), a burst at a time, and writes what it
// read in arrival order (arrival_order.h).
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <fleet/fleet_event_t.hpp>
#include <lcm/lcm.h>

#include "common/cli.h"
#include "common/open_files.h"
#include "common/stop_flag.h"
#include "common/wall_clock.h"
#include "protocol/lanes.h"
#include "tools/logger/arrival_order.h"

namespace {

constexpr const char* kDescription = R"(Records every LCM message on URL into FILE (an LCM event log), losing none
while the machine keeps up on average.)";

constexpr const char* kFooter = R"(SIGINT / SIGTERM flush and close the log. A write that fails (a full disk)
ends the recording at once with one line "fleet-logger: FILE: CAUSE". Exit codes: 0 done, 1 I/O or LCM
failure, 2 bad flags.)";

// Every flag of fleet-logger; what has a default here holds it.
struct Flags {
  std::string path;
  std::string lcm_url;
  int lanes{0};
  std::string channel{".*"};
  std::string ready_file;
  bool until_run_end{false};
  double idle_exit_s{5.0};
  double flush_ms{100.0};
  double batch_ms{2.0};
};

void declare_flags(CLI::App& app, Flags& f) {
  fleet::common::use_fleet_conventions(app);
  app.footer(kFooter);
  app.add_option("FILE", f.path, "the log to write")->required();
  app.add_option("--lcm-url", f.lcm_url,
                 "LCM provider to record (udpm://...; add recv_buf_size=N to size the kernel receive buffer "
                 "for bursts)")
      ->type_name("URL")->required();
  app.add_option("--lanes", f.lanes,
                 "also record the run's K robot lanes and its world lane (the ports after URL's; see fleet-sim "
                 "--lanes)")
      ->type_name("K")->check(fleet::common::within(0, fleet::protocol::max_lanes()));
  app.add_option("--channel", f.channel, "only channels matching REGEX")->type_name("REGEX");
  app.add_option("--ready-file", f.ready_file, "create PATH once subscribed (a readiness handshake)")
      ->type_name("PATH");
  app.add_flag("--until-run-end", f.until_run_end,
               "exit by itself once the run's FLEET_EVENTS run end is logged and the network has been quiet "
               "for 0.2 s");
  app.add_option("--idle-exit", f.idle_exit_s,
                 "exit once the network has been silent this long after the first message (the world died; "
                 "0 = never) [s]")
      ->type_name("SEC");
  app.add_option("--flush-ms", f.flush_ms, "flush the file this often [ms]")->type_name("MS");
  app.add_option("--batch-ms", f.batch_ms,
                 "after the first message of a burst, wait this long and read the burst at once (fewer wakeups; "
                 "the kernel's timestamps keep each message's arrival time) [ms]")
      ->type_name("MS")->check(fleet::common::within(0.0, 100.0));
}

struct Recorder {
  lcm_eventlog_t* log{};
  int64_t events{};
  bool run_end_seen{};
  int write_errno{};  // the cause of the first failed write or flush; 0 while none failed

  bool write_failed() const { return write_errno != 0; }
  void failed(int error) {
    if (write_errno == 0) write_errno = error != 0 ? error : EIO;
  }
  // Flushes the file's buffer to the kernel; a full disk shows here at the latest.
  void flush() {
    if (!write_failed() && std::fflush(log->f) != 0) failed(errno);
  }
  void write(const std::string& channel, const std::vector<uint8_t>& data, int64_t recv_utime) {
    if (write_failed()) return;
    lcm_eventlog_event_t event{};
    event.eventnum = events;
    event.timestamp = recv_utime;
    event.channellen = static_cast<int32_t>(channel.size());
    event.datalen = static_cast<int32_t>(data.size());
    event.channel = const_cast<char*>(channel.c_str());
    event.data = const_cast<uint8_t*>(data.data());
    if (lcm_eventlog_write_event(log, &event) != 0) {
      failed(errno);
      return;
    }
    ++events;
    if (channel == "FLEET_EVENTS") {
      fleet::fleet_event_t msg;
      if (msg.decode(data.data(), 0, static_cast<int>(data.size())) > 0 &&
          msg.kind == fleet::fleet_event_t::RUN_END) {
        run_end_seen = true;
      }
    }
  }
};

int do_main(int argc, char** argv) {
  Flags flags;
  CLI::App app(kDescription, "fleet-logger");
  declare_flags(app, flags);
  if (const auto exit_now = fleet::common::parse_flags(app, argc, argv)) return *exit_now;
  fleet::common::require_open_files(fleet::protocol::busiest_process_fds(flags.lanes),
                                    "--lanes " + std::to_string(flags.lanes));
  const std::string& path = flags.path;
  const int64_t flush_us = static_cast<int64_t>(flags.flush_ms * 1000.0);

  Recorder recorder;
  recorder.log = lcm_eventlog_create(path.c_str(), "w");
  if (recorder.log == nullptr) {
    std::fprintf(stderr, "fleet-logger: cannot write %s: %s\n", path.c_str(), std::strerror(errno));
    return 1;
  }
  const fleet::protocol::LaneLayout layout{flags.lanes};
  fleet::protocol::LcmGroup lanes;
  fleet::logger::ArrivalOrder arrived;
  try {
    for (const std::string& lane : layout.all_urls(flags.lcm_url)) {
      lanes.at(lane).subscribe_handler(
          flags.channel, [&arrived](const lcm::ReceiveBuffer* b, const std::string& c) {
            arrived.add(c, static_cast<const uint8_t*>(b->data), b->data_size, b->recv_utime);
          });
    }
  } catch (const std::exception& error) {  // a bad URL, a port taken by a socket that does not share it
    std::fprintf(stderr, "fleet-logger: %s\n", error.what());
    lcm_eventlog_destroy(recorder.log);
    return 1;
  }
  const int64_t batch_us = static_cast<int64_t>(flags.batch_ms * 1000.0);
  // Waits up to timeout_ms for a message on any lane, lets a batch gather, reads
  // every lane and writes what every lane was read past; returns how many
  // messages it wrote, -1 on error.
  const auto write = [&recorder](const fleet::logger::HeldMessage& m) {
    recorder.write(m.channel, m.data, m.recv_utime);
  };
  const auto record = [&](int timeout_ms) {
    const int64_t waiting_from = fleet::common::epoch_us();
    const int ready = lanes.wait(timeout_ms);
    if (ready < 0) return ready;
    // Quiet: every lane was read past what is held (a run's last messages).
    if (ready == 0) return static_cast<int>(arrived.release_before(waiting_from, write));
    // A lockstep tick sends a burst: reading it in one go wakes the logger once
    // per burst instead of once per datagram (the kernel keeps them meanwhile).
    if (batch_us > 0) std::this_thread::sleep_for(std::chrono::microseconds(batch_us));
    const int64_t read_from = fleet::common::epoch_us();
    if (lanes.handle_timeout(0) < 0) return -1;
    return static_cast<int>(arrived.release_before(read_from, write));
  };
  fleet::common::install_stop_handlers();
  if (const std::string* ready = flags.ready_file.empty() ? nullptr : &flags.ready_file) {
    // The launcher waits for this file: not being able to write it must end the run, not hang it.
    FILE* f = std::fopen(ready->c_str(), "w");
    if (f == nullptr || std::fclose(f) != 0) {
      std::fprintf(stderr, "fleet-logger: cannot write the ready file %s: %s\n", ready->c_str(),
                   std::strerror(errno));
      lcm_eventlog_destroy(recorder.log);
      return 1;
    }
  }

  const bool until_run_end = flags.until_run_end;
  const int64_t idle_exit_us = static_cast<int64_t>(flags.idle_exit_s * 1e6);
  int64_t next_flush_us = fleet::common::monotonic_us() + flush_us;
  int64_t last_message_us = 0;
  while (!fleet::common::stop_requested() && !recorder.write_failed()) {
    const int got = record(recorder.run_end_seen ? 200 : 50);
    if (got == 0 && until_run_end && recorder.run_end_seen) break;  // quiet after the end
    if (got < 0) break;
    const int64_t now = fleet::common::monotonic_us();
    if (got > 0) last_message_us = now;
    if (idle_exit_us > 0 && last_message_us > 0 && now - last_message_us > idle_exit_us) {
      std::fprintf(stderr, "fleet-logger: no message for %.1f s, closing %s\n", idle_exit_us * 1e-6, path.c_str());
      break;
    }
    if (fleet::common::monotonic_us() >= next_flush_us) {
      recorder.flush();
      next_flush_us = fleet::common::monotonic_us() + flush_us;
    }
  }
  // Take what is already queued before closing.
  while (!recorder.write_failed() && lanes.handle_timeout(0) > 0) {
  }
  arrived.release_before(0, write, true);
  recorder.flush();
  lcm_eventlog_destroy(recorder.log);
  if (recorder.write_failed()) {
    std::fprintf(stderr, "fleet-logger: %s: %s\n", path.c_str(), std::strerror(recorder.write_errno));
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return do_main(argc, argv);
  } catch (const fleet::common::FlagError& error) {
    std::fprintf(stderr, "fleet-logger: %s\n", error.what());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "fleet-logger: %s\n", error.what());
    return 1;
  }
}
