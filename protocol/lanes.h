// Lanes: spreading a run's traffic over several UDP ports of one multicast
// group. On one port every process receives every robot's packets and drops
// what it did not subscribe to, so lockstep cost grows as N^2. With lanes:
//   port + 0   FLEET_CONTROL, FLEET_EVENTS (FLEET_HELLO of Python agents)   (everyone)
//   port + 1   FLEET_WORLD                                (world, logger, viewers)
//   port + 2 + (id % lanes)   FLEET_SENSORS_<id>, FLEET_COMMAND_<id>, and
//              fleet-agent's FLEET_HELLO with the WELCOME / REFUSE answering it
// so an agent hears only the control lane and its own robot's lane.
// lanes = 0 keeps everything on the one URL.
//
// File descriptors: the world and the logger hold one URL per lane. A udpm URL
// is read by protocol/udpm_socket.h with poll(): two descriptors and no
// ceiling but RLIMIT_NOFILE, so up to kMaxLanes (1024) robots have a lane of
// their own. LCM's own provider (FLEET_LCM_PROVIDER=lcm, protocol/bus.h) waits
// in select(), which cannot watch a descriptor >= FD_SETSIZE (1024; glibc
// aborts "bit out of range"), in its receive thread and in lcm_handle_timeout;
// descriptors are handed out lowest first, so there kMaxLanesLcmProvider keeps
// the process under it. Above the cap several robots share a lane
// (tools/fleet run --lanes auto).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <poll.h>

#include "protocol/bus.h"

namespace fleet::protocol {

// Measured on LCM 1.3.1 (tests/protocol/lanes_test.cc): its notify pipe (2),
// send socket, receive socket and receive thread's pipe (2).
inline constexpr int kFdsPerUdpmInstance = 6;
// A udpm URL read without LCM's thread: its receive and send sockets.
inline constexpr int kFdsPerDirectUdpm = 2;
// The rest of a process: stdio, the log, the ready file, what libraries open.
inline constexpr int kFdsReserved = 64;
// Robot lanes the world and the logger may hold (control and world lanes
// extra): (1024 + 2) * 2 + 64 = 2116 descriptors, or with LCM's provider
// (128 + 2) * 6 + 64 = 844, under FD_SETSIZE with margin.
inline constexpr int kMaxLanes = 1024;
inline constexpr int kMaxLanesLcmProvider = 128;

// The cap for this process's provider, and the descriptors one URL holds.
int max_lanes();
int fds_per_url();
// Descriptors the busiest process of a run (world, logger) holds with `lanes`.
int busiest_process_fds(int lanes);

// The URL of lane `offset` (added to the port of a udpm URL); other providers
// (memq, file) have no ports and get the base URL back.
std::string lane_url(const std::string& base_url, int offset);

struct LaneLayout {
  int lanes{0};  // robot lanes; 0: everything on the base URL

  std::string control_url(const std::string& base) const { return base; }
  std::string world_url(const std::string& base) const { return lanes > 0 ? lane_url(base, 1) : base; }
  std::string robot_url(const std::string& base, int robot_id) const {
    return lanes > 0 ? lane_url(base, 2 + robot_id % lanes) : base;
  }
  // Every distinct URL of the run, control first (what a logger records).
  std::vector<std::string> all_urls(const std::string& base) const;
};

// Several LCM URLs handled as one: poll() over their file descriptors.
class LcmGroup {
 public:
  // Opens (or reuses, for a URL already open) the bus for `url`.
  Bus& at(const std::string& url);
  // Waits up to timeout_ms for a message on any instance and handles every
  // instance that has one; returns how many were handled, -1 on error. Always
  // poll(), never lcm_handle_timeout's select().
  int handle_timeout(int timeout_ms);
  // Waits up to timeout_ms until some instance has a message, handling none;
  // returns how many have one, -1 on error.
  int wait(int timeout_ms);

 private:
  std::vector<std::string> urls_;
  std::vector<std::unique_ptr<Bus>> instances_;
  std::vector<pollfd> fds_;  // one per instance, kept so polling allocates nothing
};

}  // namespace fleet::protocol
