#include "autoscan/core/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "autoscan/core/errors.h"

namespace autoscan::core {

namespace fs = std::filesystem;

void WriteFileAtomically(const std::string& path, std::string_view content) {
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  std::FILE* file = std::fopen(temp.c_str(), "wb");
  if (file == nullptr) {
    // A path the user cannot write to is bad input (exit code 2), not an internal failure.
    throw InputError(path + ": cannot write (" + std::strerror(errno) +
                     "); check that the folder exists and is writable");
  }
  const bool written = std::fwrite(content.data(), 1, content.size(), file) == content.size();
  const bool flushed = std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  const bool closed = std::fclose(file) == 0;
  if (!written || !flushed || !closed) {
    std::remove(temp.c_str());
    throw Error(path + ": write failed (" + std::strerror(errno) + "); is the disk full?");
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw Error(path + ": cannot move the finished file into place (" + ec.message() + ")");
  }
}

namespace {

// What names this machine's boot: the kernel's boot id (its first 8 hex digits), so that a pid
// left from before a reboot is not taken for a live process; "noboot" where there is none.
std::string BootId() {
  std::FILE* file = std::fopen("/proc/sys/kernel/random/boot_id", "r");
  char id[9] = {};
  const bool read = file != nullptr && std::fread(id, 1, 8, file) == 8;
  if (file != nullptr) std::fclose(file);
  return read ? std::string(id) : std::string("noboot");
}

// The host's name with anything but letters, digits and '-' made '-', so that it cannot break
// the staging folder's name apart.
std::string HostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "nohost";
  std::string host(name);
  for (char& c : host) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '-';
  }
  return host;
}

// Whether Linux lists process `pid` as a zombie: dead, not yet reaped (a killed run's workers
// stay so where process 1 does not reap orphans, as in many containers).
bool Zombie(long pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const std::size_t name_end = line.rfind(')');  // "PID (NAME) STATE ...", NAME may hold ')'
  return name_end != std::string::npos && name_end + 2 < line.size() && line[name_end + 2] == 'Z';
}

// True while process `pid` runs on this machine (a process of another user counts; a zombie
// does not).
bool ProcessAlive(long pid) {
  return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM) && !Zombie(pid);
}

}  // namespace

StagingOwner StagingOwner::Here() { return {HostName(), BootId(), static_cast<long>(::getpid())}; }

std::string StagingOwner::Suffix() const {
  std::string suffix = host;
  suffix.append(".").append(boot).append(".").append(std::to_string(pid));
  return suffix;
}

std::optional<StagingOwner> StagingOwner::Parse(const std::string& suffix) {
  const std::size_t last = suffix.rfind('.');
  if (last == std::string::npos || last == 0) return std::nullopt;
  const std::size_t middle = suffix.rfind('.', last - 1);
  if (middle == std::string::npos || middle == 0) return std::nullopt;
  StagingOwner owner{suffix.substr(0, middle), suffix.substr(middle + 1, last - middle - 1), 0};
  const std::string pid = suffix.substr(last + 1);
  if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos || pid.size() > 9) {
    return std::nullopt;
  }
  owner.pid = std::stol(pid);
  return owner;
}

std::vector<std::string> RemoveStaleStaging(const std::string& final_dir,
                                            const StagingOwner& here) {
  std::vector<std::string> removed;
  const fs::path parent = fs::absolute(final_dir).parent_path();
  std::string prefix(".");
  prefix.append(fs::path(final_dir).filename().string()).append(".partial.");
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::optional<StagingOwner> owner = StagingOwner::Parse(name.substr(prefix.size()));
    // Only this host's: another machine sharing the folder may still be writing its own.
    if (!owner || owner->host != here.host) continue;
    if (owner->boot == here.boot && ProcessAlive(owner->pid)) continue;
    std::error_code gone;
    fs::remove_all(it->path(), gone);
    if (!gone) removed.push_back(it->path().string());
  }
  return removed;
}

StagedDir::StagedDir(std::string final_dir, bool replace) : final_dir_(std::move(final_dir)) {
  while (final_dir_.size() > 1 && final_dir_.back() == '/') final_dir_.pop_back();
  if (fs::exists(final_dir_) && !(fs::is_directory(final_dir_) && fs::is_empty(final_dir_)) &&
      !replace) {
    throw InputError("--out " + final_dir_ +
                     ": already exists and is not empty; choose another folder or pass --force");
  }
  const fs::path parent = fs::absolute(final_dir_).parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  const StagingOwner here = StagingOwner::Here();
  for (const std::string& stale : RemoveStaleStaging(final_dir_, here)) {
    std::fprintf(stderr, "autoscan: removed %s, a staging folder whose run on this host is gone\n",
                 stale.c_str());
  }
  // Hidden sibling ".NAME.partial.HOST.BOOT.PID" (built by appends: GCC 12 warns wrongly on
  // "." + str).
  std::string staging_name(".");
  staging_name.append(fs::path(final_dir_).filename().string()).append(".partial.");
  staging_name.append(here.Suffix());
  staging_dir_ = (parent / staging_name).string();
  fs::remove_all(staging_dir_, ec);
  if (!fs::create_directory(staging_dir_, ec)) {
    throw Error("--out " + final_dir_ + ": cannot create a folder in " + parent.string() + " (" +
                ec.message() + ")");
  }
}

StagedDir::~StagedDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_dir_, ec);
  }
}

std::string StagedDir::File(const std::string& name) const {
  return (fs::path(staging_dir_) / name).string();
}

void StagedDir::Commit() {
  std::error_code ec;
  if (fs::exists(final_dir_)) fs::remove_all(final_dir_, ec);
  fs::rename(staging_dir_, final_dir_, ec);
  if (ec) {
    throw Error("--out " + final_dir_ + ": cannot move the results into place (" + ec.message() +
                ")");
  }
  committed_ = true;
}

}  // namespace autoscan::core
