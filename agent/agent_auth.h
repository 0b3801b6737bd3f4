// The agent's side of signed messages (protocol/message_auth.h), shared by the
// one-robot and the batched agent process: it signs what the agent publishes,
// learns the run from an ANNOUNCE only when it is signed for that run, and
// counts what it drops. Without a secret it signs and checks nothing.
#pragma once

#include <cstdint>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include "protocol/bus.h"
#include "protocol/message_auth.h"

namespace fleet::agent {

class AgentAuth {
 public:
  // `run_id` empty: the run is learnt from its ANNOUNCE (adopt).
  AgentAuth(protocol::Bytes secret, const std::string& run_id);

  bool keyed() const { return !secret_.empty(); }

  // An ANNOUNCE of run `run_id`: whether the agent may join it (keyed: it is signed for it).
  bool adopt(const std::string& run_id, const lcm::ReceiveBuffer* buffer, const std::string& channel);
  // Whether to hear this message of the run (keyed: signed for it; a miss is counted).
  bool accepts(const lcm::ReceiveBuffer* buffer, const std::string& channel);
  // Unkeyed, and the message is signed: the run wants a key this agent lacks.
  bool missing_key_for(const lcm::ReceiveBuffer* buffer) const;

  template <class Message>
  void publish(protocol::Bus& lane, const std::string& channel, const Message& msg) {
    if (!keyed()) {
      lane.publish(channel, &msg);
      return;
    }
    run_.sign_message(channel, msg, signed_);
    lane.publish(channel, signed_.data(), static_cast<unsigned int>(signed_.size()));
  }

  // For the "no world answered" line: " (N messages had a bad signature: ...)", or "".
  std::string bad_signature_note() const;

 private:
  protocol::Bytes secret_;
  protocol::MessageAuth run_;  // keyed: this run's, once its id is known
  protocol::Bytes signed_;     // reused: the message being published, signed
  int64_t bad_signatures_{0};
};

}  // namespace fleet::agent
