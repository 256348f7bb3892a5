#pragma once
// An open-addressing hash from voxel keys to point indices for the scan map: every revolution
// looks up tens of thousands of voxels, and std::unordered_map's node per entry costs a cache
// miss on each.

#include <cstdint>
#include <vector>

namespace autoscan::planner::detail {

class VoxelIndex {
 public:
  /// The value stored for `key`, or `value` after storing it there when the key is new
  /// (`added` then set).
  std::uint32_t FindOrAdd(std::uint64_t key, std::uint32_t value, bool& added) {
    if (2 * (size_ + 1) > keys_.size()) Grow();
    std::size_t slot = Slot(key);
    while (keys_[slot] != kEmpty) {
      if (keys_[slot] == key) {
        added = false;
        return values_[slot];
      }
      slot = (slot + 1) & mask_;
    }
    keys_[slot] = key;
    values_[slot] = value;
    ++size_;
    added = true;
    return value;
  }
  std::size_t size() const { return size_; }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};  // VoxelKey uses 63 bits
  std::size_t Slot(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_) & mask_;
  }
  void Grow() {
    const std::vector<std::uint64_t> keys = std::move(keys_);
    const std::vector<std::uint32_t> values = std::move(values_);
    const std::size_t capacity = keys.empty() ? 1024 : 2 * keys.size();
    keys_.assign(capacity, kEmpty);
    values_.assign(capacity, 0);
    mask_ = capacity - 1;
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
    size_ = 0;
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (keys[i] == kEmpty) continue;
      std::size_t slot = Slot(keys[i]);
      while (keys_[slot] != kEmpty) slot = (slot + 1) & mask_;
      keys_[slot] = keys[i];
      values_[slot] = values[i];
      ++size_;
    }
  }
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> values_;
  std::size_t mask_ = 0, size_ = 0;
  int shift_ = 64;
};

}  // namespace autoscan::planner::detail
