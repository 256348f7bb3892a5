#include "interrupts.h"

#include <pthread.h>
#include <signal.h>

#include <csignal>
#include <cstdlib>

namespace autoscan::app {
namespace {

sigset_t StopSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

// The signal's default action (the process ends by it), as if it had never been caught.
[[noreturn]] void EndBy(int signal) {
  std::signal(signal, SIG_DFL);
  const sigset_t set = StopSignals();
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
  raise(signal);
  std::_Exit(128 + signal);
}

}  // namespace

Interrupts::Interrupts() {
  const sigset_t set = StopSignals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  Start();
}

Interrupts::~Interrupts() {
  // The waiter sleeps in sigwait: wake it with a signal it takes as "the process is ending".
  ending_ = true;
  pthread_kill(waiter_->native_handle(), SIGTERM);
  waiter_->join();
}

void Interrupts::Start() {
  waiter_ = std::make_unique<std::thread>([this] {
    const sigset_t set = StopSignals();
    while (true) {
      int signal = 0;
      if (sigwait(&set, &signal) != 0) continue;
      if (ending_) return;
      // A signal sent twice (timeout(1) signals the command and its process group) is one stop.
      if (!listened_) EndBy(signal);
      source_.request_stop();
    }
  });
}

std::stop_token Interrupts::Token() {
  listened_ = true;
  return source_.get_token();
}

void Interrupts::RestartAfterFork() {
  // The waiter was not copied into this process: its object is let go, never joined here.
  (void)waiter_.release();
  source_ = std::stop_source();
  listened_ = false;
  Start();
}

}  // namespace autoscan::app
