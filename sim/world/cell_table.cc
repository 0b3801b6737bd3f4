#include "sim/world/cell_table.h"

#include <algorithm>

namespace fleet::sim {

size_t CellTable::home_of(uint64_t key) const {
  // Fibonacci hashing: the top bits of key * 2^64 / phi spread neighbouring cells apart.
  return static_cast<size_t>((key * 0x9e3779b97f4a7c15ULL) >> shift_);
}

int CellTable::find(int32_t x, int32_t y) const {
  if (size_ == 0) return -1;
  const uint64_t key = key_of(x, y);
  const size_t mask = keys_.size() - 1;
  for (size_t i = home_of(key);; i = (i + 1) & mask) {
    if (slots_[i] < 0) return -1;
    if (keys_[i] == key) return slots_[i];
  }
}

int CellTable::insert(int32_t x, int32_t y) {
  if (2 * (static_cast<size_t>(size_) + 1) > keys_.size()) grow();
  const uint64_t key = key_of(x, y);
  const size_t mask = keys_.size() - 1;
  for (size_t i = home_of(key);; i = (i + 1) & mask) {
    if (slots_[i] < 0) {
      keys_[i] = key;
      slots_[i] = size_;
      return size_++;
    }
    if (keys_[i] == key) return slots_[i];
  }
}

void CellTable::clear() {
  if (size_ == 0) return;
  std::fill(slots_.begin(), slots_.end(), -1);
  size_ = 0;
}

void CellTable::grow() {
  const std::vector<uint64_t> keys = std::move(keys_);
  const std::vector<int32_t> slots = std::move(slots_);
  keys_.assign(std::max<size_t>(16, 2 * keys.size()), 0);
  slots_.assign(keys_.size(), -1);
  shift_ = 64;
  for (size_t n = keys_.size(); n > 1; n >>= 1) --shift_;
  const size_t mask = keys_.size() - 1;
  for (size_t j = 0; j < keys.size(); ++j) {
    if (slots[j] < 0) continue;
    size_t i = home_of(keys[j]);
    while (slots_[i] >= 0) i = (i + 1) & mask;
    keys_[i] = keys[j];
    slots_[i] = slots[j];
  }
}

}  // namespace fleet::sim
