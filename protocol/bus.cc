#include "protocol/bus.h"

#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "protocol/lcm_connection.h"

namespace fleet::protocol {
namespace {

void call_handler(const lcm::ReceiveBuffer* buffer, const std::string& channel, Bus::Handler* handler) {
  (*handler)(buffer, channel);
}

}  // namespace

bool lcm_provider_forced() {
  const char* provider = std::getenv("FLEET_LCM_PROVIDER");
  return provider != nullptr && std::strcmp(provider, "lcm") == 0;
}

Bus::Bus(const std::string& url) {
  std::optional<UdpmAddress> address;
  try {
    address = lcm_provider_forced() ? std::nullopt : parse_udpm_url(url);
  } catch (const std::invalid_argument& error) {
    throw std::runtime_error(std::string("cannot open LCM: ") + error.what());
  }
  if (address) {
    socket_ = std::make_unique<UdpmSocket>(*address);
  } else {
    lcm_ = open_lcm(url);
  }
}

void Bus::subscribe_handler(const std::string& pattern, Handler handler) {
  if (lcm_) {
    // LCM's own matching; the handler lives as long as the Bus.
    lcm_handlers_.push_back(std::make_unique<Handler>(std::move(handler)));
    lcm::Subscription* subscription = lcm_->subscribeFunction(pattern, &call_handler, lcm_handlers_.back().get());
    // LCM's default queue holds 30 messages and drops the rest of a burst; the
    // udpm socket keeps every datagram its kernel buffer holds: so does this.
    if (subscription != nullptr) subscription->setQueueCapacity(0);
    return;
  }
  subscriptions_.push_back({std::regex(pattern, std::regex::ECMAScript | std::regex::optimize), std::move(handler)});
  matches_.clear();  // a channel met before may match the new pattern
}

int Bus::publish(const std::string& channel, const void* data, unsigned int size) {
  if (lcm_) return lcm_->publish(channel, data, size);
  try {
    return socket_->publish(channel, static_cast<const uint8_t*>(data), size) ? 0 : -1;
  } catch (const std::invalid_argument&) {
    return -1;  // a channel name LCM would refuse too
  }
}

int Bus::getFileno() const { return lcm_ ? lcm_->getFileno() : socket_->fd(); }

int Bus::handle() {
  if (lcm_) return lcm_->handle();
  return socket_->drain([this](const udpm::Message& m) { dispatch(m); }) < 0 ? -1 : 0;
}

const std::vector<size_t>& Bus::subscribers_of(const std::string& channel) {
  auto it = matches_.find(channel);
  if (it != matches_.end()) return it->second;
  std::vector<size_t> found;
  for (size_t i = 0; i < subscriptions_.size(); ++i) {
    if (std::regex_match(channel, subscriptions_[i].pattern)) found.push_back(i);
  }
  if (matches_.size() > 4096) matches_.clear();  // channels of a hostile sender cannot grow it without bound
  return matches_.emplace(channel, std::move(found)).first->second;
}

void Bus::dispatch(const udpm::Message& message) {
  const std::vector<size_t>& subscribers = subscribers_of(message.channel);
  if (subscribers.empty()) return;
  lcm::ReceiveBuffer buffer{const_cast<uint8_t*>(message.data.data()), static_cast<uint32_t>(message.data.size()),
                            message.recv_utime};
  // A handler may subscribe, which forgets the matches: take the indices first.
  targets_ = subscribers;
  for (size_t i : targets_) subscriptions_[i].handler(&buffer, message.channel);
}

}  // namespace fleet::protocol
