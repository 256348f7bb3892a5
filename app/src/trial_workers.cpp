#include "trial_workers.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <exception>
#include <map>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/errors.h"
#include "autoscan/trial/trial_folder.h"

namespace autoscan::app {
namespace {

// The worker's end: exit 0 once its folder is written.
[[noreturn]] void RunWorker(const TrialJob& job, bool force, Interrupts& interrupts) {
  interrupts.RestartAfterFork();
  const int code = RunTrialJob(job, force, interrupts.Token());
  std::fflush(nullptr);
  _exit(code);
}

// A worker dies with the process that started it (killed outright, it cannot pass a Ctrl-C on):
// an orphan would still be writing its trial when a second run starts the same one again.
pid_t StartWorker(const TrialJob& job, bool force, Interrupts& interrupts) {
  std::fflush(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw core::Error("cannot start a worker process (fork failed)");
  if (pid == 0) {
    if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != parent) _exit(1);
    RunWorker(job, force, interrupts);
  }
  return pid;
}

}  // namespace

void PrintTimeCapWarning(const std::string& who, const trial::TrialResult& r) {
  const std::string warning = trial::TimeCapWarning(r);
  if (!warning.empty()) std::fprintf(stderr, "%s: warning: %s\n", who.c_str(), warning.c_str());
}

int RunTrialJob(const TrialJob& job, bool force, std::stop_token stop) {
  int code = 0;
  std::string message;
  try {
    if (job.tracking) {
      trial::RunTrackingToFolder(*job.tracking, job.out, force, std::move(stop));
    } else {
      trial::TrialHooks hooks;
      hooks.stop = std::move(stop);
      PrintTimeCapWarning("autoscan: " + job.out,
                          trial::RunTrialToFolder(job.spec, job.out, force, hooks));
    }
  } catch (const core::InputError& e) {
    message = e.what();
    code = 2;
  } catch (const std::exception& e) {
    message = e.what();
    code = 1;
  }
  if (code == 0) return code;
  std::fprintf(stderr, "autoscan: %s\n", message.c_str());
  if (!job.error_file.empty()) {
    try {
      core::WriteFileAtomically(job.error_file, message + "\n");
    } catch (const std::exception&) {  // the exit code still says it failed
    }
  }
  return code;
}

std::size_t RunTrialJobs(const std::vector<TrialJob>& all, int jobs, bool force,
                         Interrupts& interrupts, const TrialJobEvents& events) {
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  const std::stop_token stop = interrupts.Token();
  while ((next < all.size() && !stop.stop_requested()) || !running.empty()) {
    while (next < all.size() && !stop.stop_requested() && static_cast<int>(running.size()) < jobs) {
      if (events.started) events.started(next);
      running[StartWorker(all[next], force, interrupts)] = next;
      ++next;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0 && errno == EINTR) continue;
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    const std::size_t job = it->second;
    running.erase(it);
    if (events.ended) events.ended(job, ok);
  }
  return next;
}

}  // namespace autoscan::app
