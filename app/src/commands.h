#pragma once
// The autoscan subcommands. Each returns the process exit code and throws sim::InputError for
// bad input (the caller prints it and exits with 2).

#include <string>

namespace autoscan::app {

struct DriveOptions {
  std::string world;       // world YAML file
  std::string course;      // "v,w,seconds;..."
  std::string out;         // output folder
  double log_hz = 50.0;    // timeline rows per simulated second, (0, physics rate]
  bool overwrite = false;  // replace a non-empty output folder
  bool quiet = false;      // no progress on stderr
};
int RunDrive(const DriveOptions& options);

struct WorldCheckOptions {
  std::string world;
  bool spawn = true;  // also spawn and settle the robot
};
int RunWorldCheck(const WorldCheckOptions& options);

struct BenchPhysicsOptions {
  std::string world;      // default: worlds/hills.yaml in the data folder
  int runs = 5;           // repetitions, the median is reported
  double seconds = 30.0;  // simulated seconds per run
  std::string json;       // optional JSON report file
};
int RunBenchPhysics(const BenchPhysicsOptions& options);

struct CalibrateOptions {
  std::string world;
  double wheel_speed = 1.0;  // wheel surface speed during the turn [m/s]
  double seconds = 6.0;      // measured turning time [s]
};
int RunCalibrate(const CalibrateOptions& options);

int RunMeshTerrain(const std::string& world, const std::string& out);
int RunMeshHusky(const std::string& out_dir);

/// "autoscan 0.1.0".
std::string VersionString();

}  // namespace autoscan::app
