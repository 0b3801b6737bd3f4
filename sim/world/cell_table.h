// An open-addressing hash table from a floor cell (x, y) to a dense slot
// number 0, 1, 2, ... in the order cells were first inserted: what makes the
// body grid sparse (memory by occupied cells, not arena area). Linear probing
// over a power-of-two table kept at most half full; no erase, only clear()
// (the grid refiles its moving bodies from scratch every step).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fleet::sim {

class CellTable {
 public:
  // The slot of cell (x, y), -1 when it holds none.
  int find(int32_t x, int32_t y) const;
  // The slot of cell (x, y), a new one (== size() before the call) when it had none.
  int insert(int32_t x, int32_t y);
  // Forgets every cell; keeps the table's capacity.
  void clear();
  int size() const { return size_; }

 private:
  static uint64_t key_of(int32_t x, int32_t y) {
    return (static_cast<uint64_t>(static_cast<uint32_t>(x)) << 32) | static_cast<uint32_t>(y);
  }
  size_t home_of(uint64_t key) const;
  void grow();

  std::vector<uint64_t> keys_;
  std::vector<int32_t> slots_;  // -1: empty
  int size_{0};
  int shift_{64};  // 64 - log2(table size)
};

}  // namespace fleet::sim
