#include "tools/logger/arrival_order.h"

#include <algorithm>
#include <utility>

namespace fleet::logger {

void ArrivalOrder::add(const std::string& channel, const uint8_t* data, size_t size, int64_t recv_utime) {
  HeldMessage& held = next_slot();
  held.channel = channel;
  held.data.assign(data, data + size);
  held.recv_utime = recv_utime;
}

size_t ArrivalOrder::release_before(int64_t read_from_utime, const std::function<void(const HeldMessage&)>& write,
                                    bool everything) {
  order_.clear();
  for (size_t i = 0; i < used_; ++i) order_.push_back(i);
  std::stable_sort(order_.begin(), order_.end(),
                   [this](size_t a, size_t b) { return held_[a].recv_utime < held_[b].recv_utime; });
  size_t released = 0;
  for (size_t i : order_) {
    if (!everything && held_[i].recv_utime >= read_from_utime) break;
    write(held_[i]);
    ++released;
  }
  // Keep the rest, oldest first, at the front.
  rest_.clear();
  for (size_t k = released; k < order_.size(); ++k) rest_.push_back(std::move(held_[order_[k]]));
  for (size_t k = 0; k < rest_.size(); ++k) held_[k] = std::move(rest_[k]);
  used_ = rest_.size();
  return released;
}

HeldMessage& ArrivalOrder::next_slot() {
  if (used_ == held_.size()) held_.emplace_back();
  return held_[used_++];
}

}  // namespace fleet::logger
