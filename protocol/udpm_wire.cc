#include "protocol/udpm_wire.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace fleet::protocol::udpm {
namespace {

void put32(Datagram& d, uint32_t v) {
  d.push_back(static_cast<uint8_t>(v >> 24));
  d.push_back(static_cast<uint8_t>(v >> 16));
  d.push_back(static_cast<uint8_t>(v >> 8));
  d.push_back(static_cast<uint8_t>(v));
}
void put16(Datagram& d, uint16_t v) {
  d.push_back(static_cast<uint8_t>(v >> 8));
  d.push_back(static_cast<uint8_t>(v));
}
uint32_t get32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}
uint16_t get16(const uint8_t* p) { return static_cast<uint16_t>((p[0] << 8) | p[1]); }

// The NUL-terminated channel at the start of `p` (at most `size` bytes), or
// npos when it has no NUL or is too long for LCM.
size_t channel_length(const uint8_t* p, size_t size) {
  const size_t limit = std::min(size, kMaxChannelBytes + 1);
  const void* nul = std::memchr(p, 0, limit);
  return nul == nullptr ? std::string::npos : static_cast<size_t>(static_cast<const uint8_t*>(nul) - p);
}

Datagram& next_datagram(std::vector<Datagram>& out, size_t& used) {
  if (used == out.size()) out.emplace_back();
  Datagram& d = out[used++];
  d.clear();
  return d;
}

}  // namespace

void encode(uint32_t seqno, const std::string& channel, const uint8_t* data, size_t size,
            std::vector<Datagram>& out) {
  if (channel.empty() || channel.size() > kMaxChannelBytes) {
    throw std::invalid_argument("LCM channel name '" + channel + "' must have 1 to 63 bytes");
  }
  size_t used = 0;
  const size_t payload = channel.size() + 1 + size;
  const auto append = [](Datagram& d, const void* bytes, size_t n) {
    const auto* b = static_cast<const uint8_t*>(bytes);
    d.insert(d.end(), b, b + n);
  };
  if (payload <= kShortMessageMaxBytes) {
    Datagram& d = next_datagram(out, used);
    put32(d, kMagicShort);
    put32(d, seqno);
    append(d, channel.c_str(), channel.size() + 1);
    append(d, data, size);
    out.resize(used);
    return;
  }
  const size_t fragments = (payload + kFragmentMaxPayloadBytes - 1) / kFragmentMaxPayloadBytes;
  if (fragments > 65535 || size > kMaxMessageBytes) {
    throw std::invalid_argument("LCM message on '" + channel + "' is too large");
  }
  size_t offset = 0;
  for (size_t number = 0; number < fragments; ++number) {
    Datagram& d = next_datagram(out, used);
    put32(d, kMagicLong);
    put32(d, seqno);
    put32(d, static_cast<uint32_t>(size));
    put32(d, static_cast<uint32_t>(offset));
    put16(d, static_cast<uint16_t>(number));
    put16(d, static_cast<uint16_t>(fragments));
    size_t room = kFragmentMaxPayloadBytes;
    if (number == 0) {
      append(d, channel.c_str(), channel.size() + 1);
      room -= channel.size() + 1;
    }
    const size_t n = std::min(room, size - offset);
    append(d, data + offset, n);
    offset += n;
  }
  out.resize(used);
}

bool Reassembler::feed(const uint8_t* datagram, size_t size, uint64_t sender, int64_t recv_utime, Message& out) {
  if (size < kShortHeaderBytes) {
    ++discarded_;
    return false;
  }
  const uint32_t magic = get32(datagram);
  if (magic == kMagicLong) return feed_fragment(datagram, size, sender, recv_utime, out);
  if (magic != kMagicShort) {
    ++discarded_;
    return false;
  }
  const uint8_t* body = datagram + kShortHeaderBytes;
  const size_t rest = size - kShortHeaderBytes;
  const size_t length = channel_length(body, rest);
  if (length == std::string::npos || length == 0) {
    ++discarded_;
    return false;
  }
  out.channel.assign(reinterpret_cast<const char*>(body), length);
  out.data.assign(body + length + 1, body + rest);
  out.recv_utime = recv_utime;
  return true;
}

bool Reassembler::feed_fragment(const uint8_t* datagram, size_t size, uint64_t sender, int64_t recv_utime,
                                Message& out) {
  if (size < kLongHeaderBytes) {
    ++discarded_;
    return false;
  }
  const uint32_t seqno = get32(datagram + 4);
  const uint32_t total = get32(datagram + 8);
  const uint32_t offset = get32(datagram + 12);
  const uint16_t number = get16(datagram + 16);
  const uint16_t count = get16(datagram + 18);
  const uint8_t* body = datagram + kLongHeaderBytes;
  size_t length = size - kLongHeaderBytes;
  if (total > kMaxMessageBytes || count == 0 || number >= count) {
    ++discarded_;
    return false;
  }
  std::string channel;
  if (number == 0) {
    const size_t n = channel_length(body, length);
    if (n == std::string::npos || n == 0) {
      ++discarded_;
      return false;
    }
    channel.assign(reinterpret_cast<const char*>(body), n);
    body += n + 1;
    length -= n + 1;
  }
  auto it = partial_.find(sender);
  if (it != partial_.end() && (it->second.seqno != seqno || it->second.size != total)) {
    ++discarded_;  // the sender moved on: its earlier message will not complete
    partial_.erase(it);
    it = partial_.end();
  }
  if (it == partial_.end()) {
    if (partial_.size() >= kMaxSenders) {
      auto oldest = std::min_element(partial_.begin(), partial_.end(),
                                     [](const auto& a, const auto& b) { return a.second.age < b.second.age; });
      partial_.erase(oldest);
      ++discarded_;
    }
    Partial fresh;
    fresh.seqno = seqno;
    fresh.size = total;
    fresh.remaining = count;
    fresh.data.resize(total);
    it = partial_.emplace(sender, std::move(fresh)).first;
  }
  Partial& p = it->second;
  p.age = ++clock_;
  if (static_cast<uint64_t>(offset) + length > p.size) {
    ++discarded_;
    partial_.erase(it);
    return false;
  }
  if (number == 0) p.channel = channel;
  std::memcpy(p.data.data() + offset, body, length);
  if (--p.remaining > 0) return false;
  const bool named = !p.channel.empty();
  if (named) {
    out.channel = std::move(p.channel);
    out.data = std::move(p.data);
    out.recv_utime = recv_utime;
  } else {
    ++discarded_;
  }
  partial_.erase(it);
  return named;
}

}  // namespace fleet::protocol::udpm
