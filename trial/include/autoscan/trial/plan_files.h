#pragma once
// Plans and visit sites as CSV files (a trial's plan.csv and sites.csv, or hand-written ones).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace autoscan::trial {

/// A visit site as a sites file carries it.
struct SiteRecord {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // [m]; z NaN when the file has no z column
  double tau = 0.0;                             // reward in [0, 1]; 0 without a tau column
  std::string kind;                             // "OA", "BE", "FR", "visited" or empty
};

/// A comma-separated file with a header row. Throws core::InputError for a missing file, an empty
/// one, or a row with a different number of columns (naming file:line).
struct CsvTable {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  // file line of each row
  /// Column index of `name`, or -1.
  int Column(const std::string& name) const;
  /// Cell as a finite number; throws core::InputError naming file:line and the column.
  double Number(std::size_t row, int column) const;
};
CsvTable ReadCsv(const std::string& path);

/// Reads a path: columns x, y and optionally z [m] in path order. When there is a t column only
/// the rows with the largest t are kept: the latest of the plans a trial's plan.csv holds.
/// Throws core::InputError naming the file when x or y is missing.
std::vector<Eigen::Vector3d> ReadPathCsv(const std::string& path);

/// Reads sites: columns x, y, optional z, tau and kind; with a t column, the latest set only.
std::vector<SiteRecord> ReadSitesCsv(const std::string& path);

/// One pose of a TUM trajectory file.
struct TumPose {
  double t = 0.0;                                         // [s]
  Eigen::Vector3d p = Eigen::Vector3d::Zero();            // [m]
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // normalised
};

/// Reads a TUM trajectory ("t x y z qx qy qz qw" per line, separated by spaces; lines starting
/// with # are comments), as trajectory.tum holds and evo and the TUM tools read. Throws
/// core::InputError naming file:line for a line that is not eight finite numbers, a zero
/// quaternion, a time that does not increase, or a file without a pose.
std::vector<TumPose> ReadTumTrajectory(const std::string& path);

}  // namespace autoscan::trial
