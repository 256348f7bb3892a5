#include "autoscan/trial/plan_files.h"

#include <fstream>
#include <limits>
#include <sstream>

#include "autoscan/core/params.h"
#include "autoscan/sim/errors.h"

namespace autoscan::trial {
namespace {

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) {
    const auto begin = cell.find_first_not_of(" \t\r");
    const auto end = cell.find_last_not_of(" \t\r");
    cells.push_back(begin == std::string::npos ? "" : cell.substr(begin, end - begin + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// Rows to keep: all of them, or those whose t equals the largest t.
std::vector<std::size_t> LatestRows(const CsvTable& table) {
  std::vector<std::size_t> keep;
  const int t = table.Column("t");
  double latest = -std::numeric_limits<double>::infinity();
  if (t >= 0) {
    for (std::size_t r = 0; r < table.rows.size(); ++r)
      latest = std::max(latest, table.Number(r, t));
  }
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    if (t < 0 || table.Number(r, t) == latest) keep.push_back(r);
  }
  return keep;
}

void RequirePositions(const CsvTable& table) {
  if (table.Column("x") < 0 || table.Column("y") < 0) {
    throw core::InputError(table.file +
                           ": needs x and y columns (header: t,x,y,z,... with t and z "
                           "optional)");
  }
}

Eigen::Vector3d Position(const CsvTable& table, std::size_t row) {
  const int x = table.Column("x"), y = table.Column("y"), z = table.Column("z");
  return {table.Number(row, x), table.Number(row, y),
          z >= 0 ? table.Number(row, z) : std::numeric_limits<double>::quiet_NaN()};
}

}  // namespace

int CsvTable::Column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  return -1;
}

double CsvTable::Number(std::size_t row, int column) const {
  return core::ParseFiniteNumber(rows[row][static_cast<std::size_t>(column)],
                                 file + ":" + std::to_string(lines[row]) + ": column " +
                                     header[static_cast<std::size_t>(column)]);
}

CsvTable ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::InputError(path + ": file not found");
  CsvTable table;
  table.file = path;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    std::vector<std::string> cells = SplitCells(line);
    if (table.header.empty()) {
      table.header = std::move(cells);
      continue;
    }
    if (cells.size() != table.header.size()) {
      throw core::InputError(path + ":" + std::to_string(number) + ": " +
                             std::to_string(cells.size()) + " cells but the header has " +
                             std::to_string(table.header.size()));
    }
    table.rows.push_back(std::move(cells));
    table.lines.push_back(number);
  }
  if (table.header.empty()) throw core::InputError(path + ": empty file; expected a header row");
  return table;
}

std::vector<Eigen::Vector3d> ReadPathCsv(const std::string& path) {
  const CsvTable table = ReadCsv(path);
  RequirePositions(table);
  std::vector<Eigen::Vector3d> points;
  for (const std::size_t r : LatestRows(table)) points.push_back(Position(table, r));
  return points;
}

std::vector<SiteRecord> ReadSitesCsv(const std::string& path) {
  const CsvTable table = ReadCsv(path);
  RequirePositions(table);
  const int tau = table.Column("tau"), kind = table.Column("kind");
  std::vector<SiteRecord> sites;
  for (const std::size_t r : LatestRows(table)) {
    SiteRecord s;
    s.p = Position(table, r);
    if (tau >= 0) s.tau = table.Number(r, tau);
    if (kind >= 0) s.kind = table.rows[r][static_cast<std::size_t>(kind)];
    sites.push_back(s);
  }
  return sites;
}

std::vector<TumPose> ReadTumTrajectory(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::InputError(path + ": file not found");
  std::vector<TumPose> poses;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(number);
    std::stringstream fields(line);
    std::vector<double> v;
    for (std::string cell; fields >> cell;) v.push_back(core::ParseFiniteNumber(cell, where));
    if (v.size() != 8) {
      throw core::InputError(where + ": " + std::to_string(v.size()) +
                             " numbers; a TUM line is t x y z qx qy qz qw");
    }
    TumPose pose{v[0], {v[1], v[2], v[3]}, Eigen::Quaterniond(v[7], v[4], v[5], v[6])};
    if (pose.q.norm() < 1e-9) throw core::InputError(where + ": the quaternion is zero");
    pose.q.normalize();
    if (!poses.empty() && pose.t <= poses.back().t) {
      throw core::InputError(where + ": time " + core::FormatNumber(pose.t) +
                             " does not increase (the line before has " +
                             core::FormatNumber(poses.back().t) + ")");
    }
    poses.push_back(pose);
  }
  if (poses.empty()) throw core::InputError(path + ": no pose; a TUM line is t x y z qx qy qz qw");
  return poses;
}

}  // namespace autoscan::trial
