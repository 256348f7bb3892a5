#pragma once
/// Writing LiDAR scans: PCD (binary), PLY (binary) and KITTI .bin, chosen by extension.

#include <Eigen/Geometry>
#include <string>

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

}  // namespace autoscan::sim
