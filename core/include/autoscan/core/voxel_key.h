#pragma once
/// Voxel keys and an open-addressing index from them, shared by the planner's scan map, its
/// thinning passes and GHPR's voxel thinning: every revolution looks up tens of thousands of
/// voxels, and std::unordered_map's node per entry costs a cache miss on each.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

namespace autoscan::core {

/// The hash key of the voxel with indices (x, y, z) along the axes: 21 bits per axis around the
/// origin, unique within +-2^20 voxels; 63 bits in all.
inline std::uint64_t VoxelKeyOfCell(std::int64_t x, std::int64_t y, std::int64_t z) {
  std::uint64_t key = 0;
  for (const std::int64_t cell : {x, y, z}) {
    key = (key << 21) | (static_cast<std::uint64_t>(cell + (1 << 20)) & 0x1FFFFFu);
  }
  return key;
}

/// The hash key of a point's voxel of edge `voxel` [m] (+-104 km around the origin at 0.1 m).
inline std::uint64_t VoxelKey(const Eigen::Vector3f& p, float voxel) {
  const auto cell = [&](int k) { return static_cast<std::int64_t>(std::floor(p[k] / voxel)); };
  return VoxelKeyOfCell(cell(0), cell(1), cell(2));
}

/// A map from voxel keys to 32-bit values (point indices) by open addressing with linear probing.
class VoxelIndex {
 public:
  /// The value stored for `key`, or `value` after storing it there when the key is new
  /// (`added` then set).
  std::uint32_t FindOrAdd(std::uint64_t key, std::uint32_t value, bool& added) {
    if (2 * (size_ + 1) > slots_.size()) Grow();
    std::size_t slot = Slot(key);
    while (slots_[slot].key != kEmpty) {
      if (slots_[slot].key == key) {
        added = false;
        return slots_[slot].value;
      }
      slot = (slot + 1) & mask_;
    }
    slots_[slot] = {key, value};
    ++size_;
    added = true;
    return value;
  }
  /// The value stored for `key` when its home slot holds it, else nullptr: a cheap look ahead.
  const std::uint32_t* Peek(std::uint64_t key) const {
    if (slots_.empty()) return nullptr;
    const Entry& e = slots_[Slot(key)];
    return e.key == key ? &e.value : nullptr;
  }
  /// The value stored for `key`, or nullptr when it has none.
  const std::uint32_t* Find(std::uint64_t key) const {
    if (slots_.empty()) return nullptr;
    for (std::size_t slot = Slot(key); slots_[slot].key != kEmpty; slot = (slot + 1) & mask_) {
      if (slots_[slot].key == key) return &slots_[slot].value;
    }
    return nullptr;
  }
  /// Asks the CPU to fetch the slot where `key` would be, for a FindOrAdd or Peek soon after.
  void Prefetch(std::uint64_t key) const {
    if (!slots_.empty()) __builtin_prefetch(&slots_[Slot(key)]);
  }
  std::size_t size() const { return size_; }
  /// Room for `n` keys without growing on the way.
  void Reserve(std::size_t n) {
    while (2 * n > slots_.size()) Grow();
  }
  /// Slots in the table (it grows when half of them would be taken).
  std::size_t capacity() const { return slots_.size(); }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};  // VoxelKey uses 63 bits
  struct Entry {  // key and value side by side: one cache miss per lookup
    std::uint64_t key = kEmpty;
    std::uint32_t value = 0;
  };
  std::size_t Slot(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_) & mask_;
  }
  void Grow() {
    const std::vector<Entry> old = std::move(slots_);
    const std::size_t capacity = old.empty() ? 1024 : 2 * old.size();
    slots_.assign(capacity, Entry{});
    mask_ = capacity - 1;
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
    size_ = 0;
    for (const Entry& e : old) {
      if (e.key == kEmpty) continue;
      std::size_t slot = Slot(e.key);
      while (slots_[slot].key != kEmpty) slot = (slot + 1) & mask_;
      slots_[slot] = e;
      ++size_;
    }
  }
  std::vector<Entry> slots_;
  std::size_t mask_ = 0, size_ = 0;
  int shift_ = 64;
};

}  // namespace autoscan::core
