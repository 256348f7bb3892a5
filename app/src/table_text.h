#pragma once
// Cells of the CSV and Markdown tables the commands write.

#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "autoscan/core/atomic_file.h"

namespace autoscan::app {

// A CSV cell: quoted when it holds a comma, a quote or a line break.
inline std::string Cell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// The value under the keys `path` in j; null where one of them is missing (a trial that ended
// before its first plan has no planner times).
inline nlohmann::json At(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* v = &j;
  for (const char* key : path) {
    if (!v->is_object() || !v->contains(key)) return nullptr;
    v = &v->at(key);
  }
  return *v;
}

inline std::string Number(const nlohmann::json& v, const char* format) {
  if (!v.is_number()) return "";
  char text[32];
  std::snprintf(text, sizeof text, format, v.get<double>());
  return text;
}

// A table as CSV and as Markdown (an empty cell shown as "-" there).
struct Table {
  explicit Table(const std::vector<std::string>& header) {
    md = "|";
    for (std::size_t i = 0; i < header.size(); ++i) {
      csv += (i ? "," : "") + header[i];
      md += " " + header[i] + " |";
    }
    csv += "\n";
    md += "\n|";
    for (std::size_t i = 0; i < header.size(); ++i) md += "---|";
    md += "\n";
  }
  void Add(const std::vector<std::string>& cells) {
    md += "|";
    for (std::size_t i = 0; i < cells.size(); ++i) {
      csv += (i ? "," : "") + cells[i];
      md += " " + (cells[i].empty() ? std::string("-") : cells[i]) + " |";
    }
    csv += "\n";
    md += "\n";
  }
  void Write(const std::filesystem::path& dir, const std::string& name) const {
    core::WriteFileAtomically((dir / (name + ".csv")).string(), csv);
    core::WriteFileAtomically((dir / (name + ".md")).string(), md);
  }
  std::string csv, md;
};

}  // namespace autoscan::app
