#pragma once
/// Writing LiDAR scans: PCD (binary, through PCL), PLY (binary) and KITTI .bin, chosen by
/// extension. Reading them back: ReadCloudFile (field_cloud.h).

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "autoscan/sim/lidar_scan.h"

namespace autoscan::sim {

/// Which coordinates a file carries.
enum class ScanFrame { kSensor, kWorld };

/// Writes `scan` atomically to `path`:
/// - `.pcd`: binary PCD, fields x y z intensity (F4), ring (U2), time (F8, seconds since the
///   scan's start), label (U1, SemanticClass); VIEWPOINT is X_WL for sensor-frame files (the
///   points stay in the sensor frame, as PCL keeps them: ReadOptions::apply_viewpoint places them);
/// - `.ply`: binary little-endian PLY with the same properties;
/// - `.bin`: KITTI velodyne layout, x y z intensity as float32.
/// Throws InputError for another extension.
void WriteScan(const LidarScan& scan, const std::string& path, ScanFrame frame,
               const Eigen::Isometry3d& X_WL);

}  // namespace autoscan::sim
