// LCM's UDP multicast wire format (LCM's "UDP Multicast Protocol"), as LCM
// 1.3.1 writes it: a message whose channel, NUL and payload fit 65,499 bytes is
// one "LC02" datagram (magic, sequence number, channel, NUL, payload); a larger
// one is split into "LC03" fragments of at most 65,487 bytes after a 20-byte
// header (magic, sequence number, payload size, fragment offset, fragment
// number, fragment count), the first carrying the channel before its data. All
// integers big-endian. Pure: no sockets (protocol/udpm_socket.h sends them).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace fleet::protocol::udpm {

inline constexpr uint32_t kMagicShort = 0x4c433032;  // "LC02"
inline constexpr uint32_t kMagicLong = 0x4c433033;   // "LC03"
inline constexpr size_t kShortHeaderBytes = 8;
inline constexpr size_t kLongHeaderBytes = 20;
inline constexpr size_t kShortMessageMaxBytes = 65499;   // channel + NUL + payload
inline constexpr size_t kFragmentMaxPayloadBytes = 65487;
inline constexpr size_t kMaxChannelBytes = 63;
inline constexpr size_t kMaxMessageBytes = size_t{1} << 28;

using Datagram = std::vector<uint8_t>;

// The datagrams of one message, in sending order (appended to `out`, whose
// buffers are reused). Throws std::invalid_argument for a channel LCM refuses
// (empty or longer than 63 bytes) or a message of more than 65,535 fragments.
void encode(uint32_t seqno, const std::string& channel, const uint8_t* data, size_t size,
            std::vector<Datagram>& out);

// A whole message as it was published.
struct Message {
  std::string channel;
  std::vector<uint8_t> data;
  int64_t recv_utime{0};  // of its last datagram, as LCM stamps it
};

// Turns datagrams back into messages. Fragments are collected per sender (one
// message in flight per sender, as LCM keys them); a fragment of another
// message from the same sender drops the incomplete one. Bounded: at most
// kMaxSenders partial messages, the oldest dropped first.
class Reassembler {
 public:
  static constexpr size_t kMaxSenders = 1000;

  // Feeds one datagram from `sender` (any key unique per source address and
  // port). Returns true and fills `out` when it completes a message; false for a
  // fragment that does not (yet), or for a datagram that is not LCM's.
  bool feed(const uint8_t* datagram, size_t size, uint64_t sender, int64_t recv_utime, Message& out);

  size_t partial() const { return partial_.size(); }
  int64_t discarded() const { return discarded_; }

 private:
  struct Partial {
    uint32_t seqno{0};
    uint32_t size{0};
    uint16_t remaining{0};
    uint64_t age{0};
    std::string channel;
    std::vector<uint8_t> data;
  };
  bool feed_fragment(const uint8_t* datagram, size_t size, uint64_t sender, int64_t recv_utime, Message& out);

  std::map<uint64_t, Partial> partial_;
  uint64_t clock_{0};
  int64_t discarded_{0};
};

}  // namespace fleet::protocol::udpm
