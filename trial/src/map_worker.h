#pragma once
// One thread that runs queued jobs in the order they came: the trial hands it each revolution's
// merge into the planner's map and drives on, and waits for the queue to drain (Drain) only
// before it asks the planner anything. The planner then sees the map it would see with every scan
// merged in place, and the trial never waits for one scan's merge before queueing the next.

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace autoscan::trial {

class MapWorker {
 public:
  MapWorker();
  /// Runs the jobs still queued, then stops the thread.
  ~MapWorker();
  MapWorker(const MapWorker&) = delete;
  MapWorker& operator=(const MapWorker&) = delete;

  void Push(std::function<void()> job);
  /// Waits until every queued job has run and returns the seconds they took since the last
  /// Drain. A job's exception is rethrown here (the jobs after it still run).
  double Drain();

 private:
  void Run();
  std::mutex mutex_;
  std::condition_variable queued_, drained_;
  std::deque<std::function<void()>> jobs_;
  bool busy_ = false, stop_ = false;
  double seconds_ = 0.0;
  std::exception_ptr error_;
  std::thread thread_;  // last: started once the members above exist
};

}  // namespace autoscan::trial
