#pragma once
/// Writing LiDAR scans and reading PCD files back: PCD (binary), PLY (binary) and KITTI .bin,
/// chosen by extension.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "autoscan/sim/lidar_scan.h"

namespace autoscan::sim {

/// Which coordinates a file carries.
enum class ScanFrame { kSensor, kWorld };

/// Writes `scan` atomically to `path`:
/// - `.pcd`: PCL binary PCD, fields x y z intensity (F4), ring (U2), time (F8, seconds since the
///   scan's start), label (U1, SemanticClass); VIEWPOINT is X_WL for sensor-frame files;
/// - `.ply`: binary little-endian PLY with the same properties;
/// - `.bin`: KITTI velodyne layout, x y z intensity as float32.
/// Throws InputError for another extension.
void WriteScan(const LidarScan& scan, const std::string& path, ScanFrame frame,
               const Eigen::Isometry3d& X_WL);

/// A PCD file as read back: points in the world frame and every other field as floats.
struct PcdCloud {
  std::vector<Eigen::Vector3f> points_W;                        // x y z through VIEWPOINT
  Eigen::Isometry3d viewpoint = Eigen::Isometry3d::Identity();  // the file's VIEWPOINT
  std::vector<std::string> fields;                              // every field but x y z
  std::vector<std::vector<float>> values;                       // one list per field

  /// The values of `field`; throws InputError naming the file's fields when there is none.
  const std::vector<float>& Field(const std::string& field) const;
  std::string file;
};

/// Reads a PCD file (DATA binary or ascii; TYPE F, U or I of sizes 1, 2, 4 or 8; COUNT 1) with
/// float x y z. Points are mapped through VIEWPOINT, so sensor-frame files land in the world.
/// Throws InputError naming the file and what is wrong.
PcdCloud ReadPcd(const std::string& path);

}  // namespace autoscan::sim
