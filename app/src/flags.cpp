#include "flags.h"

#include <CLI/CLI.hpp>

namespace autoscan::app {

CLI::App* Subcommand(CLI::App& parent, const std::string& name, const std::string& help) {
  return parent.add_subcommand(name, help);
}
void NeedsSubcommand(CLI::App& cmd) { cmd.require_subcommand(1); }
void Footer(CLI::App& cmd, const std::string& text) { cmd.footer(text); }
bool Given(const CLI::App& cmd, const std::string& name) { return cmd.count(name) > 0; }
const std::string& NameOf(const CLI::App& cmd) { return cmd.get_name(); }

template <class T>
void Required(CLI::App& cmd, const std::string& name, T& value, const std::string& help) {
  cmd.add_option(name, value, help)->required();
}
template <class T>
void WithDefault(CLI::App& cmd, const std::string& name, T& value, const std::string& help) {
  cmd.add_option(name, value, help)->capture_default_str();
}
template <class T>
void Optional(CLI::App& cmd, const std::string& name, T& value, const std::string& help) {
  cmd.add_option(name, value, help);
}
template <class T>
void Bounded(CLI::App& cmd, const std::string& name, T& value, const std::string& help, T lo,
             T hi) {
  cmd.add_option(name, value, help)->check(CLI::Range(lo, hi))->capture_default_str();
}

#define AUTOSCAN_OPTION_TYPE(T)                                                        \
  template void Required<T>(CLI::App&, const std::string&, T&, const std::string&);    \
  template void WithDefault<T>(CLI::App&, const std::string&, T&, const std::string&); \
  template void Optional<T>(CLI::App&, const std::string&, T&, const std::string&);
AUTOSCAN_OPTION_TYPE(std::string)
AUTOSCAN_OPTION_TYPE(double)
AUTOSCAN_OPTION_TYPE(int)
AUTOSCAN_OPTION_TYPE(std::size_t)  // std::uint64_t too: the same type here
AUTOSCAN_OPTION_TYPE(std::optional<double>)
#undef AUTOSCAN_OPTION_TYPE
template void Bounded<int>(CLI::App&, const std::string&, int&, const std::string&, int, int);
template void Bounded<std::size_t>(CLI::App&, const std::string&, std::size_t&, const std::string&,
                                   std::size_t, std::size_t);

void Flag(CLI::App& cmd, const std::string& name, bool& value, const std::string& help) {
  cmd.add_flag(name, value, help);
}

void Repeated(CLI::App& cmd, const std::string& name, std::vector<std::string>& values,
              const std::string& help) {
  cmd.add_option(name, values, help)
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void Exclusive(CLI::App& cmd, const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (std::size_t j = i + 1; j < names.size(); ++j) {
      cmd.get_option(names[i])->excludes(cmd.get_option(names[j]));
    }
  }
}

}  // namespace autoscan::app
