// The shape of the trailer a signed message ends with (message_auth.h), with
// no key and no crypto: what a log reader needs to see a signed message's
// own bytes. A signed message is `payload || "FLA1" || tag (32 bytes)`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace fleet::protocol {

inline constexpr char kAuthMagic[4] = {'F', 'L', 'A', '1'};
inline constexpr size_t kAuthTagSize = 32;  // HMAC-SHA256
inline constexpr size_t kAuthTrailerSize = sizeof(kAuthMagic) + kAuthTagSize;

// True when the last kAuthTrailerSize bytes of `data` start with the magic. An
// unsigned message ends like that only if its own bytes 36 from the end are
// "FLA1"; readers that also decode check the payload decodes to its full size.
inline bool has_auth_trailer(const uint8_t* data, size_t size) {
  return size >= kAuthTrailerSize &&
         std::memcmp(data + size - kAuthTrailerSize, kAuthMagic, sizeof(kAuthMagic)) == 0;
}

// The size of the message's own bytes: without its trailer when it has one.
inline size_t payload_size(const uint8_t* data, size_t size) {
  return has_auth_trailer(data, size) ? size - kAuthTrailerSize : size;
}

}  // namespace fleet::protocol
