#pragma once
// Reading YAML input files with errors that name the file, line, key and fix.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "autoscan/core/did_you_mean.h"
#include "autoscan/core/params.h"

namespace autoscan::sim::detail {

/// Parses a YAML file; throws InputError "file:line:col: malformed YAML: ..." on syntax errors
/// and "file: not found" when it is missing.
YAML::Node LoadYamlFile(const std::string& path);

/// A YAML mapping with its place in a file. Construction checks that it is a mapping and that
/// every key is one of `allowed` (an unknown key is an error with a did-you-mean).
class Fields {
 public:
  Fields(const YAML::Node& node, std::string file, std::string where,
         const std::vector<std::string>& allowed);

  bool Has(const std::string& key) const;
  double Number(const std::string& key, double fallback,
                core::Range rule = core::Range::Any()) const;
  double RequiredNumber(const std::string& key, core::Range rule = core::Range::Any()) const;
  int Integer(const std::string& key, int fallback, core::Range rule = core::Range::Any()) const;
  std::string String(const std::string& key, const std::string& fallback) const;
  std::string RequiredString(const std::string& key) const;
  bool Bool(const std::string& key, bool fallback) const;
  /// A list of exactly `n` finite numbers, e.g. `[1.0, 2.0]`.
  std::vector<double> Numbers(const std::string& key, std::size_t n,
                              const std::vector<double>& fallback) const;
  /// A list of any length of finite numbers.
  std::vector<double> NumberList(const std::string& key) const;
  YAML::Node Child(const std::string& key) const;

  /// "file:line: where.key" for messages about `key` (or about this mapping when key is empty).
  std::string Locate(const std::string& key = "") const;
  /// Throws InputError with Locate(key) and the message.
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;
  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }

 private:
  YAML::Node node_;
  std::string file_;
  std::string where_;
};

/// Reads every field of a params table the mapping gives (its keys are the table's), each checked
/// against the table's range and kind with the file and line in the message; the table's rules
/// are checked afterwards.
template <class P>
void ReadTableFields(const Fields& f, const core::ParamTable<P>& table, P& params) {
  for (const core::ParamDoc& d : table.Docs()) {
    if (!f.Has(d.key)) continue;
    const double v = f.RequiredNumber(d.key, d.range);
    try {
      table.Set(params, d.key, v);
    } catch (const core::InputError& e) {
      f.Fail(d.key, std::string(": ") + e.what());
    }
  }
  try {
    table.Validate(params, f.where() + ".");
  } catch (const core::InputError& e) {
    f.Fail("", std::string(": ") + e.what());
  }
}

/// "file:line:col: ..." for a yaml-cpp exception met reading `file` (a value of another kind
/// than the reader converts it to, a key that is not a scalar).
std::string YamlErrorText(const std::string& file, const YAML::Exception& e);

/// Runs `read`, a reader of `file`'s YAML, turning a yaml-cpp exception that escapes it into
/// core::InputError (YamlErrorText): every reader of a user's YAML file runs inside one.
template <class F>
auto ReadingYaml(const std::string& file, F&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const YAML::Exception& e) {
    throw core::InputError(YamlErrorText(file, e));
  }
}

/// "file:line" of a node (1-based line), or just the file when the node has no mark.
std::string LocateNode(const YAML::Node& node, const std::string& file);

}  // namespace autoscan::sim::detail
