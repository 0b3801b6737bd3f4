// One LCM URL, opened for publishing and subscribing: what lcm::LCM offers the
// processes, with the same calls (subscribe, subscribeFunction, publish,
// getFileno, handle) so that handlers keep LCM's signature. A udpm:// URL is
// served by protocol/udpm_socket.h, read in the caller's thread (no receive
// thread, no pipe); any other provider (memq://, file://) by LCM itself, as is
// every URL when the environment sets FLEET_LCM_PROVIDER=lcm.
#pragma once

#include <functional>
#include <memory>
#include <regex>
#include <string>
#include <unordered_map>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "protocol/udpm_socket.h"

namespace fleet::protocol {

// Whether the environment hands every URL to LCM's own provider (FLEET_LCM_PROVIDER=lcm).
bool lcm_provider_forced();

class Bus {
 public:
  using Handler = std::function<void(const lcm::ReceiveBuffer*, const std::string&)>;

  // Throws std::runtime_error naming the URL when it cannot be opened.
  explicit Bus(const std::string& url);

  // `pattern` is a regular expression matched against the whole channel name, as LCM's.
  void subscribe_handler(const std::string& pattern, Handler handler);
  template <class H>
  void subscribe(const std::string& pattern, void (H::*method)(const lcm::ReceiveBuffer*, const std::string&),
                 H* target) {
    subscribe_handler(pattern, [method, target](const lcm::ReceiveBuffer* b, const std::string& c) {
      (target->*method)(b, c);
    });
  }
  template <class C>
  void subscribeFunction(const std::string& pattern,
                         void (*function)(const lcm::ReceiveBuffer*, const std::string&, C*), C* context) {
    subscribe_handler(pattern, [function, context](const lcm::ReceiveBuffer* b, const std::string& c) {
      function(b, c, context);
    });
  }

  // 0 when sent, as lcm::LCM::publish.
  int publish(const std::string& channel, const void* data, unsigned int size);
  template <class Message>
  int publish(const std::string& channel, const Message* msg) {
    const int size = msg->getEncodedSize();
    encoded_.resize(static_cast<size_t>(size));
    if (msg->encode(encoded_.data(), 0, size) != size) return -1;
    return publish(channel, encoded_.data(), static_cast<unsigned int>(size));
  }

  // What to poll for messages.
  int getFileno() const;
  // Handles what is waiting: every message on a udpm socket (never blocking),
  // one message of LCM's (blocking if none, as lcm_handle). 0 unless it failed.
  int handle();

  // Whether this URL is read without LCM's receive thread.
  bool direct() const { return socket_ != nullptr; }

 private:
  struct Subscription {
    std::regex pattern;
    Handler handler;
  };
  void dispatch(const udpm::Message& message);
  const std::vector<size_t>& subscribers_of(const std::string& channel);

  std::unique_ptr<UdpmSocket> socket_;
  std::unique_ptr<lcm::LCM> lcm_;
  std::vector<Subscription> subscriptions_;
  std::unordered_map<std::string, std::vector<size_t>> matches_;  // channel -> subscriptions, as met
  std::vector<size_t> targets_;  // reused by dispatch
  std::vector<std::unique_ptr<Handler>> lcm_handlers_;
  std::vector<uint8_t> encoded_;
};

}  // namespace fleet::protocol
