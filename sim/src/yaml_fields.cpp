#include "autoscan/sim/yaml_fields.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "autoscan/sim/errors.h"

namespace autoscan::sim::detail {

YAML::Node LoadYamlFile(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(path + ": file not found (check the path; relative paths resolve against " +
                     "the current directory)");
  }
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": cannot read YAML: " + e.msg);
  }
}

std::string YamlErrorText(const std::string& file, const YAML::Exception& e) {
  const std::string at = e.mark.is_null() ? file
                                          : file + ":" + std::to_string(e.mark.line + 1) + ":" +
                                                std::to_string(e.mark.column + 1);
  return at + ": a key or value here is not of the kind its field takes (yaml-cpp: " + e.msg +
         "); compare it with the format's documentation";
}

std::string LocateNode(const YAML::Node& node, const std::string& file) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null() || mark.line < 0) return file;
  return file + ":" + std::to_string(mark.line + 1);
}

Fields::Fields(const YAML::Node& node, std::string file, std::string where,
               const std::vector<std::string>& allowed)
    : node_(node), file_(std::move(file)), where_(std::move(where)) {
  if (!node_.IsMap()) {
    throw InputError(LocateNode(node_, file_) + ": " + where_ +
                     " must be a mapping of keys to values");
  }
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string message =
        LocateNode(entry.first, file_) + ": unknown key '" + key + "' in " + where_;
    const std::string guess = core::DidYouMean(key, allowed);
    if (!guess.empty()) {
      message += "; did you mean '" + guess + "'?";
    } else {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      message += "; allowed keys: " + list;
    }
    throw InputError(message);
  }
}

bool Fields::Has(const std::string& key) const { return static_cast<bool>(node_[key]); }

std::string Fields::Locate(const std::string& key) const {
  const YAML::Node n = key.empty() ? node_ : node_[key];
  const std::string place = LocateNode(n ? n : node_, file_);
  return place + ": " + where_ + (key.empty() ? "" : "." + key);
}

void Fields::Fail(const std::string& key, const std::string& message) const {
  throw InputError(Locate(key) + message);
}

double Fields::RequiredNumber(const std::string& key, core::Range rule) const {
  if (!Has(key)) Fail(key, " is missing: add it (a number " + rule.Describe() + ")");
  double v = 0.0;
  try {
    v = node_[key].as<double>();
  } catch (const YAML::Exception&) {
    Fail(key, " = '" + node_[key].as<std::string>("?") + "': must be a number");
  }
  if (!rule.Accepts(v)) {
    Fail(key, " = " + core::FormatNumber(v) + ": must be " + rule.Describe());
  }
  return v;
}

double Fields::Number(const std::string& key, double fallback, core::Range rule) const {
  return Has(key) ? RequiredNumber(key, rule) : fallback;
}

int Fields::Integer(const std::string& key, int fallback, core::Range rule) const {
  if (!Has(key)) return fallback;
  const double v = RequiredNumber(key, rule);
  if (v != std::floor(v) || std::abs(v) > 2e9) {
    Fail(key, " = " + core::FormatNumber(v) + ": must be a whole number");
  }
  return static_cast<int>(v);
}

std::string Fields::RequiredString(const std::string& key) const {
  if (!Has(key)) Fail(key, " is missing: add it");
  if (!node_[key].IsScalar()) Fail(key, ": must be a single value, not a list or mapping");
  return node_[key].as<std::string>();
}

std::string Fields::String(const std::string& key, const std::string& fallback) const {
  return Has(key) ? RequiredString(key) : fallback;
}

bool Fields::Bool(const std::string& key, bool fallback) const {
  if (!Has(key)) return fallback;
  try {
    return node_[key].as<bool>();
  } catch (const YAML::Exception&) {
    Fail(key, " = '" + node_[key].as<std::string>("?") + "': must be true or false");
  }
}

std::vector<double> Fields::NumberList(const std::string& key) const {
  const YAML::Node list = node_[key];
  if (!list.IsSequence()) Fail(key, ": must be a list of numbers, e.g. [1.0, 2.0]");
  std::vector<double> out;
  for (const auto& item : list) {
    double v = 0.0;
    try {
      v = item.as<double>();
    } catch (const YAML::Exception&) {
      Fail(key, ": '" + item.as<std::string>("?") + "' is not a number");
    }
    if (!std::isfinite(v)) Fail(key, ": every entry must be a finite number");
    out.push_back(v);
  }
  return out;
}

std::vector<double> Fields::Numbers(const std::string& key, std::size_t n,
                                    const std::vector<double>& fallback) const {
  if (!Has(key)) return fallback;
  if (!node_[key].IsSequence() || node_[key].size() != n) {
    Fail(key, ": must be a list of " + std::to_string(n) + " numbers, e.g. [" +
                  (n == 2 ? "1.0, 2.0" : "1.0, 2.0, 3.0") + "]");
  }
  return NumberList(key);
}

YAML::Node Fields::Child(const std::string& key) const { return node_[key]; }

}  // namespace autoscan::sim::detail
