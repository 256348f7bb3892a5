#pragma once
// Ctrl-C and SIGTERM for every subcommand, installed once in main(): a subcommand that can stop
// cleanly takes the stop token (trials, drives and tracking end "interrupted" with their outputs
// whole); for one that does not, the signal keeps its default action.

#include <atomic>
#include <memory>
#include <stop_token>
#include <thread>

namespace autoscan::app {

class Interrupts {
 public:
  /// Blocks SIGINT and SIGTERM in this thread and every thread started after it, and starts the
  /// thread that waits for them. Call before any other thread exists.
  Interrupts();
  ~Interrupts();
  Interrupts(const Interrupts&) = delete;
  Interrupts& operator=(const Interrupts&) = delete;

  /// The token a signal stops; taking it says the caller stops cleanly on it.
  std::stop_token Token();
  /// In a process forked from this one: a waiting thread of its own (fork copies only the
  /// calling thread) and a fresh stop source.
  void RestartAfterFork();

 private:
  void Start();

  std::stop_source source_;
  std::atomic<bool> listened_{false};
  std::atomic<bool> ending_{false};
  std::unique_ptr<std::thread> waiter_;
};

}  // namespace autoscan::app
