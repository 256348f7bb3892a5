#pragma once
/// Spinning LiDAR descriptions: the YAML files under robots/sensors/ (format:
/// robots/sensors/README.md).

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace autoscan::sim {

/// One laser of a spinning LiDAR.
struct LidarChannel {
  double elevation = 0.0;       // above the sensor's x-y plane [rad], in [-pi/2, pi/2]
  double azimuth_offset = 0.0;  // added to the column's azimuth [rad]
};

/// A spinning multi-channel LiDAR.
struct LidarSpec {
  std::string name;
  std::string source;                  // file it came from, for messages
  std::vector<LidarChannel> channels;  // ring i = channels[i], at least one
  double horizontal_resolution = 0.2 * 3.14159265358979323846 / 180.0;  // column spacing [rad], > 0
  double rotation_hz = 10.0;              // revolutions per second, > 0
  double min_range = 0.3;                 // closer returns are dropped [m], >= 0
  double max_range = 200.0;               // farther returns are dropped [m], > min_range
  double range_noise = 0.02;              // Gaussian range sigma [m], >= 0
  double dropout = 0.0;                   // probability a return is lost at zero range, in [0, 1]
  double dropout_at_max_range = 0.0;      // the same at max_range; linear in between, in [0, 1]
  std::string mount_link = "lidar_link";  // URDF link the sensor sits on
  std::optional<Eigen::Isometry3d> mount_pose;  // explicit pose in the robot's root frame instead
  std::uint64_t seed = 1;                       // noise and dropout seed

  /// Columns in one revolution: round(2 pi / horizontal_resolution).
  int ColumnsPerRevolution() const;
  /// Rays per second: columns x channels x rotation_hz.
  double RaysPerSecond() const;
  /// Throws InputError "source: field = value: must be ..." when a field is out of range.
  void Validate() const;
};

/// Loads a sensor spec file. Throws InputError for a missing file, malformed YAML, unknown keys
/// or invalid values, naming the file and field.
LidarSpec LoadLidarSpec(const std::string& path);

/// Resolves a sensor name as a world file gives it: a path to a YAML file (relative to
/// `base_dir`), or a preset name found as robots/sensors/NAME.yaml beside `base_dir` or in the
/// data folder. Throws InputError listing the presets when nothing matches.
std::string ResolveLidarSpec(const std::string& name, const std::string& base_dir);

struct WorldSpec;
/// The world's sensor spec, or `override_name` (a preset or a .yaml file, relative to the
/// current folder) when not empty.
LidarSpec SensorFor(const WorldSpec& world, const std::string& override_name = "");

}  // namespace autoscan::sim
