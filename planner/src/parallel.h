#pragma once
// A fork-join loop for the planner's independent per-item stages (box counting per query, GHPR
// per viewpoint). Results written per item do not depend on which thread ran it, so a plan is
// the same whatever the thread count.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace autoscan::planner::detail {

/// Runs body(k) once for every k in [0, n), on the calling thread and up to threads - 1 helpers.
/// The first exception a body throws is rethrown here once every thread has stopped.
template <class Body>
void ParallelFor(int threads, int n, const Body& body) {
  threads = std::clamp(threads, 1, std::max(1, n));
  if (threads == 1) {
    for (int k = 0; k < n; ++k) body(k);
    return;
  }
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto work = [&] {
    for (int k = next++; k < n; k = next++) {
      try {
        body(k);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        next = n;  // no new items
      }
    }
  };
  {
    std::vector<std::jthread> helpers;
    for (int t = 1; t < threads; ++t) helpers.emplace_back(work);
    work();
  }
  if (error) std::rethrow_exception(error);
}

/// Runs body(begin, end) over [0, n) in contiguous blocks of `block` items, the blocks shared as
/// ParallelFor shares its items.
template <class Body>
void ParallelForBlocks(int threads, std::size_t n, std::size_t block, const Body& body) {
  const int blocks = static_cast<int>((n + block - 1) / block);
  ParallelFor(threads, blocks, [&](int b) {
    const std::size_t begin = static_cast<std::size_t>(b) * block;
    body(begin, std::min(n, begin + block));
  });
}

/// The k in [0, n) for which keep(k) holds, in increasing order, tested in blocks of `block` on
/// the planner's threads: the same list whatever their number. keep is called once for each k,
/// so it may also fill a per-item output.
template <class Keep>
std::vector<std::size_t> ParallelFilter(int threads, std::size_t n, std::size_t block,
                                        const Keep& keep) {
  std::vector<std::vector<std::size_t>> kept((n + block - 1) / block);
  ParallelForBlocks(threads, n, block, [&](std::size_t begin, std::size_t end) {
    std::vector<std::size_t>& mine = kept[begin / block];
    for (std::size_t k = begin; k < end; ++k) {
      if (keep(k)) mine.push_back(k);
    }
  });
  std::size_t total = 0;
  for (const std::vector<std::size_t>& part : kept) total += part.size();
  std::vector<std::size_t> out;
  out.reserve(total);
  for (const std::vector<std::size_t>& part : kept) out.insert(out.end(), part.begin(), part.end());
  return out;
}

}  // namespace autoscan::planner::detail
