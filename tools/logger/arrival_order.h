// The logger's ordering of what it reads from several sockets: messages are
// held until every lane has been read past their arrival time (the kernel's
// receive timestamps), then released oldest first, so the log's time stamps
// never go backwards. Pure: no I/O, no clock.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace fleet::logger {

struct HeldMessage {
  std::string channel;
  std::vector<uint8_t> data;
  int64_t recv_utime{};
};

class ArrivalOrder {
 public:
  void add(const std::string& channel, const uint8_t* data, size_t size, int64_t recv_utime);
  // Hands `write` every held message that arrived before `read_from_utime`
  // (every lane was read after it), or every one, oldest first (equal times in
  // the order they were added); keeps the rest. Returns how many it handed.
  size_t release_before(int64_t read_from_utime, const std::function<void(const HeldMessage&)>& write,
                        bool everything = false);
  size_t held() const { return used_; }

 private:
  HeldMessage& next_slot();

  std::vector<HeldMessage> held_;  // [0, used_) hold messages; the rest keep their buffers for reuse
  size_t used_{0};
  std::vector<size_t> order_;      // reused
  std::vector<HeldMessage> rest_;  // reused
};

}  // namespace fleet::logger
