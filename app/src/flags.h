#pragma once
// Declaring a subcommand's flags without CLI11 in view: the one file that includes CLI11
// (flags.cpp, and main.cpp to parse) instantiates its templates once, where every command file
// did before (about 20 s of compiling each).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace autoscan::app {

/// A subcommand of `parent`.
CLI::App* Subcommand(CLI::App& parent, const std::string& name, const std::string& help);
/// `cmd` wants exactly one of its subcommands.
void NeedsSubcommand(CLI::App& cmd);
/// Text after the flags in --help.
void Footer(CLI::App& cmd, const std::string& text);
/// Whether the flag `name` ("--seed", or a positional's name) was given.
bool Given(const CLI::App& cmd, const std::string& name);
const std::string& NameOf(const CLI::App& cmd);

/// An option bound to `value`: "--name" (several names: "--force,--overwrite") or a positional
/// "name". Required: must be given; WithDefault: --help shows its value; Optional: neither.
/// Defined for std::string, double, int, std::size_t (std::uint64_t) and std::optional<double>.
template <class T>
void Required(CLI::App& cmd, const std::string& name, T& value, const std::string& help);
template <class T>
void WithDefault(CLI::App& cmd, const std::string& name, T& value, const std::string& help);
template <class T>
void Optional(CLI::App& cmd, const std::string& name, T& value, const std::string& help);
/// As WithDefault, refusing values outside [lo, hi] at parse time.
template <class T>
void Bounded(CLI::App& cmd, const std::string& name, T& value, const std::string& help, T lo, T hi);
/// A switch: true when given.
void Flag(CLI::App& cmd, const std::string& name, bool& value, const std::string& help);
/// An option given any number of times, one value each ("--param a=1 --param b=2").
void Repeated(CLI::App& cmd, const std::string& name, std::vector<std::string>& values,
              const std::string& help);
/// At most one of these options may be given.
void Exclusive(CLI::App& cmd, const std::vector<std::string>& names);

}  // namespace autoscan::app
