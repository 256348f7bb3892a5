#pragma once
// The path graph's open sets: an ordered heap for A* and a radix heap for Dijkstra.

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <utility>
#include <vector>

namespace autoscan::planner::detail {

// A*'s open set: a 4-ary min-heap of (key, node) entries, ordered as std::pair orders
// them. Equal entries are the same value, so it pops the very sequence a binary heap (the
// std::priority_queue it replaces) pops, in fewer cache lines per step.
class OpenSet {
 public:
  struct Entry {
    float key;
    std::uint32_t node;
  };
  bool empty() const { return heap_.empty(); }
  void Push(float key, std::uint32_t node) {
    heap_.push_back({key, node});
    std::size_t i = heap_.size() - 1;
    while (i > 0) {
      const std::size_t parent = (i - 1) / kArity;
      if (!Less(heap_[i], heap_[parent])) break;
      std::swap(heap_[i], heap_[parent]);
      i = parent;
    }
  }
  Entry Pop() {
    const Entry top = heap_.front();
    heap_.front() = heap_.back();
    heap_.pop_back();
    const std::size_t n = heap_.size();
    for (std::size_t i = 0;;) {
      const std::size_t first = kArity * i + 1;
      if (first >= n) break;
      std::size_t least = first;
      for (std::size_t c = first + 1; c < std::min(first + kArity, n); ++c) {
        if (Less(heap_[c], heap_[least])) least = c;
      }
      if (!Less(heap_[least], heap_[i])) break;
      std::swap(heap_[i], heap_[least]);
      i = least;
    }
    return top;
  }

 private:
  static constexpr std::size_t kArity = 4;
  static bool Less(const Entry& a, const Entry& b) {
    return a.key < b.key || (a.key == b.key && a.node < b.node);
  }
  std::vector<Entry> heap_;
};

// Dijkstra's open set: a radix heap (Ahuja, Mehlhorn, Orlin and Tarjan, "Faster algorithms for
// the shortest path problem", J. ACM 37(2), 1990) over the lengths' bits, which order as the
// lengths do for lengths >= 0. A search's keys never fall below the last one popped, which is
// all it needs. Nodes of equal length come out in no particular order, which changes no length:
// each is the least of the same candidates, and a candidate from a node of equal length is never
// less than that length.
class MonotoneQueue {
 public:
  bool empty() const { return size_ == 0; }
  void Push(float key, std::uint32_t node) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(key);
    buckets_[Bucket(bits)].push_back({bits, node});
    ++size_;
  }
  // The least entry (one of them on a tie): its key and node.
  std::pair<float, std::uint32_t> Pop() {
    if (buckets_[0].empty()) {
      std::size_t b = 1;
      while (buckets_[b].empty()) ++b;
      std::vector<Entry>& from = buckets_[b];
      last_ = std::min_element(from.begin(), from.end(), [](const Entry& x, const Entry& y) {
                return x.bits < y.bits;
              })->bits;
      for (const Entry& e : from) buckets_[Bucket(e.bits)].push_back(e);
      from.clear();
    }
    const Entry e = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return {std::bit_cast<float>(e.bits), e.node};
  }

 private:
  struct Entry {
    std::uint32_t bits, node;
  };
  // 0 for the last key popped, else one more than the highest bit in which the key differs.
  std::size_t Bucket(std::uint32_t bits) const {
    return bits == last_ ? 0 : 32 - static_cast<std::size_t>(std::countl_zero(bits ^ last_));
  }
  std::array<std::vector<Entry>, 33> buckets_;
  std::uint32_t last_ = 0;
  std::size_t size_ = 0;
};

}  // namespace autoscan::planner::detail
