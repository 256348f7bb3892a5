#include "autoscan/core/params.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace autoscan::core {

bool Range::Accepts(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above = min_inclusive ? v >= min : v > min;
  const bool below = max_inclusive ? v <= max : v < max;
  return above && below;
}

std::string Range::Describe() const {
  const bool low = std::isfinite(min), high = std::isfinite(max);
  if (low && high) {
    return std::string("in ") + (min_inclusive ? "[" : "(") + FormatNumber(min) + ", " +
           FormatNumber(max) + (max_inclusive ? "]" : ")");
  }
  if (low) return (min_inclusive ? ">= " : "> ") + FormatNumber(min);
  if (high) return (max_inclusive ? "<= " : "< ") + FormatNumber(max);
  return "a finite number";
}

std::string FormatNumber(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

const ParamDoc* FindDoc(const std::vector<ParamDoc>& docs, const std::string& key) {
  for (const ParamDoc& d : docs) {
    if (d.key == key) return &d;
  }
  return nullptr;
}

std::string FormatExact(double v) {
  char number[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(number, sizeof number, "%.*g", digits, v);
    if (std::strtod(number, nullptr) == v) break;
  }
  return number;
}

double ParseFiniteNumber(const std::string& token, const std::string& where) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(token, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != token.size() || token.empty() || !std::isfinite(v)) {
    throw InputError(where + ": '" + token + "' is not a finite number");
  }
  return v;
}

std::pair<std::string, double> ParseAssignment(const std::string& text, const std::string& where,
                                               const std::vector<ParamDoc>& docs) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(where + " '" + text + "': expected key=value, e.g. tracker.speed=0.8");
  }
  const std::string key = text.substr(0, eq);
  for (const ParamDoc& d : docs) {
    if (d.key == key) return {key, ParseValue(d, text.substr(eq + 1), where + " " + key)};
  }
  return {key, ParseFiniteNumber(text.substr(eq + 1), where + " " + key)};
}

double ParseValue(const ParamDoc& doc, const std::string& text, const std::string& where) {
  if (doc.type != ParamType::kChoice) return ParseFiniteNumber(text, where);
  std::string names;
  for (std::size_t k = 0; k < doc.choices.size(); ++k) {
    if (doc.choices[k] == text) return static_cast<double>(k);
    names += (k == 0 ? "" : ", ") + doc.choices[k];
  }
  throw InputError(where + ": '" + text + "' is not one of " + names);
}

std::string FormatValue(const ParamDoc& doc, double v) {
  if (doc.type == ParamType::kChoice && v >= 0 && v < static_cast<double>(doc.choices.size()) &&
      v == std::floor(v)) {
    return doc.choices[static_cast<std::size_t>(v)];
  }
  return FormatNumber(v);
}

namespace {

// What a field's valid values read in --help and the docs.
std::string ValidValues(const ParamDoc& d) {
  switch (d.type) {
    case ParamType::kSwitch:
      return "0 or 1";
    case ParamType::kInteger:
      return "whole, " + d.range.Describe();
    case ParamType::kChoice: {
      std::string names;
      for (const std::string& c : d.choices) names += (names.empty() ? "" : ", ") + c;
      return "one of " + names;
    }
    case ParamType::kReal:
      break;
  }
  return d.range.Describe();
}

}  // namespace

void CheckValue(const ParamDoc& doc, const std::string& key, double value) {
  const std::string what = key + " = " + FormatNumber(value) + ": must be ";
  if (doc.type == ParamType::kChoice && (!doc.range.Accepts(value) || value != std::floor(value))) {
    throw InputError(what + ValidValues(doc));
  }
  if (!doc.range.Accepts(value)) throw InputError(what + doc.range.Describe());
  if (doc.type == ParamType::kSwitch && value != 0.0 && value != 1.0) {
    throw InputError(what + "0 or 1");
  }
  if (doc.type == ParamType::kInteger && value != std::floor(value)) {
    throw InputError(what + "a whole number");
  }
}

std::string HelpLines(const std::vector<ParamDoc>& docs) {
  std::string out;
  for (const ParamDoc& d : docs) {
    const std::string value =
        FormatValue(d, d.default_value) + (d.unit.empty() ? "" : " " + d.unit);
    char line[400];
    std::snprintf(line, sizeof line, "  %-32s %-12s %s (%s)\n", d.key.c_str(), value.c_str(),
                  d.meaning.c_str(),
                  (d.type == ParamType::kChoice ? ValidValues(d) : d.range.Describe()).c_str());
    out += line;
  }
  return out;
}

std::string MarkdownTable(const std::vector<ParamDoc>& docs) {
  std::string out =
      "| key | default | unit | valid | meaning | source |\n| --- | --- | --- | --- | --- | --- "
      "|\n";
  for (const ParamDoc& d : docs) {
    out += "| `" + d.key + "` | " + FormatValue(d, d.default_value) + " | " + d.unit + " | " +
           ValidValues(d) + " | " + d.meaning + " | " + d.source + " |\n";
  }
  return out;
}

}  // namespace autoscan::core
