#pragma once
// urdfdom (and libsdformat, which falls back on it) report through console_bridge: while a
// ConsoleCapture lives, its warnings and errors are collected for our own messages instead of
// reaching the terminal. One at a time across threads (console_bridge's handler is global).

#include <console_bridge/console.h>

#include <mutex>
#include <string>
#include <vector>

namespace autoscan::sim::detail {

class ConsoleCapture {
 public:
  ConsoleCapture() : lock_(Mutex()) { console_bridge::useOutputHandler(&handler_); }
  ~ConsoleCapture() { console_bridge::restorePreviousOutputHandler(); }
  ConsoleCapture(const ConsoleCapture&) = delete;
  ConsoleCapture& operator=(const ConsoleCapture&) = delete;
  const std::vector<std::string>& messages() const { return handler_.messages; }

 private:
  struct Handler : console_bridge::OutputHandler {
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
      if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
    }
    std::vector<std::string> messages;
  };
  static std::mutex& Mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  Handler handler_;
};

}  // namespace autoscan::sim::detail
