#include "agent/agent_auth.h"

#include <utility>

namespace fleet::agent {
namespace {

const uint8_t* bytes_of(const lcm::ReceiveBuffer* buffer) { return static_cast<const uint8_t*>(buffer->data); }

}  // namespace

AgentAuth::AgentAuth(protocol::Bytes secret, const std::string& run_id) : secret_(std::move(secret)) {
  if (!run_id.empty()) run_ = protocol::MessageAuth(secret_, run_id);
}

bool AgentAuth::adopt(const std::string& run_id, const lcm::ReceiveBuffer* buffer, const std::string& channel) {
  if (!keyed()) return true;
  protocol::MessageAuth candidate(secret_, run_id);
  if (!candidate.verify(channel, bytes_of(buffer), buffer->data_size)) {
    ++bad_signatures_;
    return false;
  }
  run_ = std::move(candidate);
  return true;
}

bool AgentAuth::accepts(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
  if (!keyed() || run_.verify(channel, bytes_of(buffer), buffer->data_size)) return true;
  ++bad_signatures_;
  return false;
}

bool AgentAuth::missing_key_for(const lcm::ReceiveBuffer* buffer) const {
  return !keyed() && protocol::has_auth_trailer(bytes_of(buffer), buffer->data_size);
}

std::string AgentAuth::bad_signature_note() const {
  if (bad_signatures_ == 0) return "";
  return " (" + std::to_string(bad_signatures_) + " messages had a bad signature: is --auth-key the world's key file?)";
}

}  // namespace fleet::agent
