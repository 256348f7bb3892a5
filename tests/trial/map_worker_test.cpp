// The trial's map worker: queued jobs run one at a time in order, Drain waits for all of them and
// passes a job's exception on, and the worker runs what is still queued when it goes.

#include "map_worker.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace autoscan::trial {
namespace {

TEST(MapWorker, RunsTheJobsInOrderAndDrainWaitsForThemAll) {
  MapWorker worker;
  std::vector<int> order;  // touched by the worker's jobs only until Drain returns
  std::atomic<int> running{0}, most{0};
  for (int k = 0; k < 200; ++k) {
    worker.Push([&, k] {
      most = std::max(most.load(), ++running);
      if (k % 50 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      order.push_back(k);
      --running;
    });
  }
  const double seconds = worker.Drain();
  ASSERT_EQ(order.size(), 200u);
  for (int k = 0; k < 200; ++k) EXPECT_EQ(order[static_cast<std::size_t>(k)], k);
  EXPECT_EQ(most.load(), 1);       // one at a time
  EXPECT_GE(seconds, 0.015);       // the four sleeps at least
  EXPECT_EQ(worker.Drain(), 0.0);  // nothing ran since
}

TEST(MapWorker, DrainRethrowsAJobsErrorOnceAndTheJobsAfterItStillRun) {
  MapWorker worker;
  int after = 0;
  worker.Push([] { throw std::runtime_error("bad scan"); });
  worker.Push([&] { ++after; });
  EXPECT_THROW(worker.Drain(), std::runtime_error);
  EXPECT_EQ(after, 1);
  EXPECT_NO_THROW(worker.Drain());
}

TEST(MapWorker, RunsWhatIsStillQueuedWhenItGoes) {
  std::atomic<int> done{0};
  {
    MapWorker worker;
    for (int k = 0; k < 20; ++k) {
      worker.Push([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        ++done;
      });
    }
  }
  EXPECT_EQ(done.load(), 20);
}

}  // namespace
}  // namespace autoscan::trial
