#include "protocol/message_auth.h"

#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/hmac.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iterator>
#include <stdexcept>

namespace fleet::protocol {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

}  // namespace

Bytes hmac_sha256(const uint8_t* key, size_t key_size, const uint8_t* data, size_t size) {
  Bytes out(kAuthTagSize);
  unsigned int out_size = 0;
  static const uint8_t kNothing = 0;  // HMAC wants a pointer even for empty input
  if (HMAC(EVP_sha256(), key_size > 0 ? key : &kNothing, static_cast<int>(key_size),
           size > 0 ? data : &kNothing, size, out.data(), &out_size) == nullptr ||
      out_size != kAuthTagSize) {
    throw std::runtime_error("HMAC-SHA256 failed (OpenSSL)");
  }
  return out;
}

Bytes hmac_sha256(const Bytes& key, const std::string& data) {
  return hmac_sha256(key.data(), key.size(), reinterpret_cast<const uint8_t*>(data.data()), data.size());
}

Bytes parse_secret(const std::string& file_bytes) {
  size_t begin = 0;
  size_t end = file_bytes.size();
  while (begin < end && is_space(file_bytes[begin])) ++begin;
  while (end > begin && is_space(file_bytes[end - 1])) --end;
  bool hex = end > begin && (end - begin) % 2 == 0;
  for (size_t i = begin; hex && i < end; ++i) hex = hex_value(file_bytes[i]) >= 0;
  Bytes secret;
  if (hex) {
    for (size_t i = begin; i < end; i += 2) {
      secret.push_back(static_cast<uint8_t>(hex_value(file_bytes[i]) * 16 + hex_value(file_bytes[i + 1])));
    }
  } else {
    secret.assign(file_bytes.begin(), file_bytes.end());
  }
  if (secret.size() < kMinSecretBytes) {
    throw std::invalid_argument("the secret has " + std::to_string(secret.size()) + " bytes, at least " +
                                std::to_string(kMinSecretBytes) + " needed (tools/fleet keygen FILE makes one)");
  }
  return secret;
}

std::string key_mode_problem(unsigned mode) {
  if ((mode & 077u) == 0) return "";
  char octal[8];
  std::snprintf(octal, sizeof(octal), "%04o", mode & 07777u);
  return std::string("mode ") + octal + " lets group or others read it (chmod 600 the file)";
}

MessageAuth::MessageAuth(const Bytes& secret, const std::string& run_id) {
  if (!secret.empty()) run_key_ = hmac_sha256(secret, run_id);
}

Bytes MessageAuth::tag(const std::string& channel, const uint8_t* payload, size_t size) const {
  Bytes message(channel.begin(), channel.end());
  message.push_back(0);
  message.insert(message.end(), payload, payload + size);
  return hmac_sha256(run_key_.data(), run_key_.size(), message.data(), message.size());
}

void MessageAuth::append_trailer(const std::string& channel, size_t size, Bytes& buffer) const {
  const Bytes mac = tag(channel, buffer.data(), size);
  buffer.resize(size + kAuthTrailerSize);
  std::copy(std::begin(kAuthMagic), std::end(kAuthMagic), buffer.begin() + static_cast<std::ptrdiff_t>(size));
  std::copy(mac.begin(), mac.end(), buffer.begin() + static_cast<std::ptrdiff_t>(size + sizeof(kAuthMagic)));
}

void MessageAuth::sign(const std::string& channel, const uint8_t* payload, size_t size, Bytes& out) const {
  out.assign(payload, payload + size);
  append_trailer(channel, size, out);
}

std::optional<size_t> MessageAuth::verify(const std::string& channel, const uint8_t* data, size_t size) const {
  if (!enabled() || !has_auth_trailer(data, size)) return std::nullopt;
  const size_t payload = size - kAuthTrailerSize;
  const Bytes expected = tag(channel, data, payload);
  if (CRYPTO_memcmp(expected.data(), data + payload + sizeof(kAuthMagic), kAuthTagSize) != 0) return std::nullopt;
  return payload;
}

}  // namespace fleet::protocol
