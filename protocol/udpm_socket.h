// An LCM udpm endpoint without LCM's receive thread. LCM 1.3.1 reads every
// datagram in a thread of its own and hands it to the caller's thread through a
// pipe: two wakeups and a pipe write and read per message, which is most of a
// lockstep tick's cost (docs/BENCHMARKS.md). This socket is read by the thread
// that polls it, drains every datagram waiting in one go, and speaks LCM's wire
// format (udpm_wire.h), so LCM processes (lcm-logger, lcm-spy, Python agents)
// share a group and port with it as with any LCM instance.
#pragma once

#include <netinet/in.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "protocol/udpm_wire.h"

namespace fleet::protocol {

// What a udpm:// URL names, with LCM's defaults and query keys.
struct UdpmAddress {
  in_addr group{};
  uint16_t port{7667};
  int ttl{0};
  int recv_buf_size{0};  // 0: the kernel's default
};

// A udpm:// URL's parts as written: host text (LCM's group when empty), port
// (7667 when absent) and the query after '?'; nullopt for another provider.
// Throws std::invalid_argument naming the URL for a bad port.
struct UdpmUrlParts {
  std::string host;
  int port{7667};
  std::string query;
};
std::optional<UdpmUrlParts> split_udpm_url(const std::string& url);

// The address of a udpm:// URL; nullopt for another provider. Throws
// std::invalid_argument naming the URL for a bad address, port or option.
std::optional<UdpmAddress> parse_udpm_url(const std::string& url);

class UdpmSocket {
 public:
  using Handler = std::function<void(const udpm::Message&)>;

  // Joins the group on the port (shared with every other process there, as LCM
  // does) and opens the sending socket; throws std::runtime_error with the cause.
  explicit UdpmSocket(const UdpmAddress& address);
  ~UdpmSocket();
  UdpmSocket(const UdpmSocket&) = delete;
  UdpmSocket& operator=(const UdpmSocket&) = delete;

  // What to poll for incoming datagrams.
  int fd() const { return recv_fd_; }
  // Sends one message (one datagram, or LCM's fragments); false when the kernel refused.
  bool publish(const std::string& channel, const uint8_t* data, size_t size);
  // Reads every datagram waiting, never blocking, and calls `on_message` for each
  // whole message; returns how many it completed, -1 when the socket failed.
  int drain(const Handler& on_message);

 private:
  int recv_fd_{-1};
  int send_fd_{-1};
  sockaddr_in destination_{};
  uint32_t seqno_{0};
  std::vector<udpm::Datagram> outgoing_;  // reused
  std::vector<uint8_t> incoming_;         // one datagram's room, reused
  udpm::Message message_;                 // reused
  udpm::Reassembler reassembler_;
};

}  // namespace fleet::protocol
