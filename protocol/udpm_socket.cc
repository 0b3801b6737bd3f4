#include "protocol/udpm_socket.h"

#include <arpa/inet.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace fleet::protocol {
namespace {

int parse_int(const std::string& text, const std::string& url, const char* what) {
  size_t used = 0;
  int value = 0;
  try {
    value = std::stoi(text, &used, 0);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw std::invalid_argument(std::string("bad ") + what + " '" + text + "' in LCM URL '" + url + "'");
  }
  return value;
}

[[noreturn]] void fail(const std::string& what, const UdpmAddress& a) {
  char group[INET_ADDRSTRLEN] = "?";
  inet_ntop(AF_INET, &a.group, group, sizeof group);
  throw std::runtime_error(what + " for udpm://" + group + ":" + std::to_string(a.port) + ": " +
                           std::strerror(errno));
}

}  // namespace

std::optional<UdpmUrlParts> split_udpm_url(const std::string& url) {
  const std::string scheme = "udpm://";
  if (url.rfind(scheme, 0) != 0) return std::nullopt;
  const size_t query = url.find('?', scheme.size());
  const std::string address =
      url.substr(scheme.size(), query == std::string::npos ? std::string::npos : query - scheme.size());
  UdpmUrlParts parts;
  const size_t colon = address.rfind(':');
  parts.host = address.substr(0, colon);
  if (colon != std::string::npos) {
    parts.port = parse_int(address.substr(colon + 1), url, "port");
    if (parts.port < 0 || parts.port > 65535) throw std::invalid_argument("bad port in LCM URL '" + url + "'");
  }
  parts.query = query == std::string::npos ? "" : url.substr(query + 1);
  return parts;
}

std::optional<UdpmAddress> parse_udpm_url(const std::string& url) {
  const std::optional<UdpmUrlParts> parts = split_udpm_url(url);
  if (!parts) return std::nullopt;
  UdpmAddress out;
  const std::string host = parts->host.empty() ? "239.255.76.67" : parts->host;
  if (inet_pton(AF_INET, host.c_str(), &out.group) != 1) {
    throw std::invalid_argument("bad multicast address '" + host + "' in LCM URL '" + url + "'");
  }
  out.port = static_cast<uint16_t>(parts->port);
  std::string rest = parts->query;
  while (!rest.empty()) {
    const size_t amp = rest.find('&');
    const std::string pair = rest.substr(0, amp);
    rest = amp == std::string::npos ? "" : rest.substr(amp + 1);
    const size_t eq = pair.find('=');
    const std::string key = pair.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : pair.substr(eq + 1);
    if (key == "ttl") {
      out.ttl = parse_int(value, url, "ttl");
      if (out.ttl < 0 || out.ttl > 255) throw std::invalid_argument("bad ttl in LCM URL '" + url + "'");
    } else if (key == "recv_buf_size") {
      out.recv_buf_size = parse_int(value, url, "recv_buf_size");
    } else if (!key.empty()) {
      throw std::invalid_argument("unknown option '" + key + "' in LCM URL '" + url + "'");
    }
  }
  return out;
}

UdpmSocket::UdpmSocket(const UdpmAddress& a) {
  recv_fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  send_fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  try {
    if (recv_fd_ < 0 || send_fd_ < 0) fail("cannot open a socket", a);
    const int one = 1;
    if (setsockopt(recv_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one) < 0) fail("SO_REUSEADDR", a);
    if (a.recv_buf_size > 0) {
      // Like LCM: ask, and live with what the kernel grants (net.core.rmem_max).
      setsockopt(recv_fd_, SOL_SOCKET, SO_RCVBUF, &a.recv_buf_size, sizeof a.recv_buf_size);
    }
    setsockopt(recv_fd_, SOL_SOCKET, SO_TIMESTAMP, &one, sizeof one);  // LCM's recv_utime
    sockaddr_in bound{};
    bound.sin_family = AF_INET;
    bound.sin_addr = a.group;
    bound.sin_port = htons(a.port);
    if (bind(recv_fd_, reinterpret_cast<const sockaddr*>(&bound), sizeof bound) < 0) fail("cannot bind", a);
    ip_mreq join{};
    join.imr_multiaddr = a.group;
    join.imr_interface.s_addr = htonl(INADDR_ANY);
    if (setsockopt(recv_fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &join, sizeof join) < 0) {
      fail("cannot join the multicast group (is there a multicast route? see docs/architecture.md)", a);
    }
    const unsigned char ttl = static_cast<unsigned char>(a.ttl);
    if (setsockopt(send_fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl) < 0) fail("IP_MULTICAST_TTL", a);
    const unsigned char loop = 1;
    if (setsockopt(send_fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop) < 0) fail("IP_MULTICAST_LOOP", a);
  } catch (...) {
    if (recv_fd_ >= 0) close(recv_fd_);
    if (send_fd_ >= 0) close(send_fd_);
    throw;
  }
  destination_.sin_family = AF_INET;
  destination_.sin_addr = a.group;
  destination_.sin_port = htons(a.port);
  incoming_.resize(65536);
}

UdpmSocket::~UdpmSocket() {
  close(recv_fd_);
  close(send_fd_);
}

bool UdpmSocket::publish(const std::string& channel, const uint8_t* data, size_t size) {
  udpm::encode(seqno_++, channel, data, size, outgoing_);
  for (const udpm::Datagram& d : outgoing_) {
    const ssize_t sent = sendto(send_fd_, d.data(), d.size(), 0, reinterpret_cast<const sockaddr*>(&destination_),
                                sizeof destination_);
    if (sent != static_cast<ssize_t>(d.size())) return false;
  }
  return true;
}

int UdpmSocket::drain(const Handler& on_message) {
  int completed = 0;
  for (;;) {
    sockaddr_in from{};
    iovec vec{incoming_.data(), incoming_.size()};
    alignas(cmsghdr) char control[64];
    msghdr msg{};
    msg.msg_name = &from;
    msg.msg_namelen = sizeof from;
    msg.msg_iov = &vec;
    msg.msg_iovlen = 1;
    msg.msg_control = control;
    msg.msg_controllen = sizeof control;
    const ssize_t got = recvmsg(recv_fd_, &msg, 0);
    if (got < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) return completed;
      if (errno == EINTR) continue;
      return -1;
    }
    int64_t utime = 0;
    for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMP) {
        timeval t{};
        std::memcpy(&t, CMSG_DATA(c), sizeof t);
        utime = static_cast<int64_t>(t.tv_sec) * 1000000 + t.tv_usec;
      }
    }
    if (utime == 0) {
      timeval now{};
      gettimeofday(&now, nullptr);
      utime = static_cast<int64_t>(now.tv_sec) * 1000000 + now.tv_usec;
    }
    const uint64_t sender = (uint64_t{from.sin_addr.s_addr} << 16) | from.sin_port;
    if (reassembler_.feed(incoming_.data(), static_cast<size_t>(got), sender, utime, message_)) {
      ++completed;
      on_message(message_);
    }
  }
}

}  // namespace fleet::protocol
