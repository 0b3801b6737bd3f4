// Signed messages (docs/reliability.md, "Signed messages"): every LCM message
// of a keyed run ends in a trailer `"FLA1" || HMAC-SHA256(run_key, channel ||
// 0x00 || payload)`, where payload is the message's usual encoding (the types
// are unchanged, decoders ignore the trailer) and run_key = HMAC-SHA256(secret,
// run_id), so a message of one run does not verify in another. Pure: no I/O,
// no globals (OpenSSL's HMAC). The key file is read by key_file.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "protocol/auth_trailer.h"

namespace fleet::protocol {

using Bytes = std::vector<uint8_t>;

inline constexpr size_t kMinSecretBytes = 32;

// HMAC-SHA256 (RFC 2104, FIPS 180-4): 32 bytes.
Bytes hmac_sha256(const uint8_t* key, size_t key_size, const uint8_t* data, size_t size);
Bytes hmac_sha256(const Bytes& key, const std::string& data);

// The secret a key file holds: its text as hex digits when it is only that
// (an even count, surrounding whitespace ignored), else its bytes as they are.
// Throws std::invalid_argument when it is shorter than kMinSecretBytes.
Bytes parse_secret(const std::string& file_bytes);

// Why a key file of this st_mode must not be used ("" when it may): group or
// others may read or write it.
std::string key_mode_problem(unsigned mode);

// Signs and verifies one run's messages. Default-constructed (or from an empty
// secret) it is off: enabled() is false and nothing is signed.
class MessageAuth {
 public:
  MessageAuth() = default;
  MessageAuth(const Bytes& secret, const std::string& run_id);

  bool enabled() const { return !run_key_.empty(); }

  // `payload` with its trailer appended, into `out` (resized; reuse it).
  void sign(const std::string& channel, const uint8_t* payload, size_t size, Bytes& out) const;
  // Appends the trailer of the first `size` bytes of `buffer` (resized to size + trailer).
  void append_trailer(const std::string& channel, size_t size, Bytes& buffer) const;
  // The payload's size when `data` ends in a trailer that is this run's for
  // `channel` and these bytes; nullopt when the trailer is missing or wrong.
  std::optional<size_t> verify(const std::string& channel, const uint8_t* data, size_t size) const;

  // LCM message `msg` encoded and signed, into `out`.
  template <class Message>
  void sign_message(const std::string& channel, const Message& msg, Bytes& out) const {
    const size_t size = static_cast<size_t>(msg.getEncodedSize());
    out.resize(size + kAuthTrailerSize);
    msg.encode(out.data(), 0, static_cast<int>(size));
    append_trailer(channel, size, out);
  }

 private:
  Bytes tag(const std::string& channel, const uint8_t* payload, size_t size) const;

  Bytes run_key_;
};

}  // namespace fleet::protocol
