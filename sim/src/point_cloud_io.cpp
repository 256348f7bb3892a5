#include "autoscan/sim/point_cloud_io.h"

#include <cstring>
#include <filesystem>
#include <sstream>

#include "autoscan/core/atomic_file.h"
#include "autoscan/sim/errors.h"

namespace autoscan::sim {
namespace {

template <typename T>
void Put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

Eigen::Vector3f Coordinates(const LidarPoint& p, ScanFrame frame) {
  return frame == ScanFrame::kSensor ? p.p_L : p.p_W;
}

// x y z intensity ring time label, packed, little-endian (the machine's order on x86 and ARM).
void PutRecord(std::string& out, const LidarPoint& p, ScanFrame frame, double start) {
  const Eigen::Vector3f xyz = Coordinates(p, frame);
  Put(out, xyz.x());
  Put(out, xyz.y());
  Put(out, xyz.z());
  Put(out, p.intensity);
  Put(out, p.ring);
  Put(out, p.time - start);
  Put(out, static_cast<std::uint8_t>(p.label));
}

std::string Pcd(const LidarScan& scan, ScanFrame frame, const Eigen::Isometry3d& X_WL) {
  std::ostringstream header;
  const Eigen::Quaterniond q(X_WL.linear());
  const Eigen::Vector3d t =
      frame == ScanFrame::kSensor ? Eigen::Vector3d(X_WL.translation()) : Eigen::Vector3d::Zero();
  const Eigen::Quaterniond r = frame == ScanFrame::kSensor ? q : Eigen::Quaterniond::Identity();
  header.precision(9);
  header << "# .PCD v0.7 - autoscan LiDAR scan ("
         << (frame == ScanFrame::kSensor ? "sensor" : "world") << " frame, time relative to "
         << scan.start_time << " s)\n"
         << "VERSION 0.7\nFIELDS x y z intensity ring time label\nSIZE 4 4 4 4 2 8 1\nTYPE F F F F "
            "U F U\n"
         << "COUNT 1 1 1 1 1 1 1\nWIDTH " << scan.points.size() << "\nHEIGHT 1\nVIEWPOINT " << t.x()
         << ' ' << t.y() << ' ' << t.z() << ' ' << r.w() << ' ' << r.x() << ' ' << r.y() << ' '
         << r.z() << "\nPOINTS " << scan.points.size() << "\nDATA binary\n";
  std::string out = header.str();
  for (const LidarPoint& p : scan.points) PutRecord(out, p, frame, scan.start_time);
  return out;
}

std::string Ply(const LidarScan& scan, ScanFrame frame) {
  std::ostringstream header;
  header << "ply\nformat binary_little_endian 1.0\ncomment autoscan LiDAR scan, "
         << (frame == ScanFrame::kSensor ? "sensor" : "world") << " frame\nelement vertex "
         << scan.points.size()
         << "\nproperty float x\nproperty float y\nproperty float z\nproperty float intensity\n"
         << "property ushort ring\nproperty double time\nproperty uchar label\nend_header\n";
  std::string out = header.str();
  for (const LidarPoint& p : scan.points) PutRecord(out, p, frame, scan.start_time);
  return out;
}

std::string KittiBin(const LidarScan& scan, ScanFrame frame) {
  std::string out;
  out.reserve(scan.points.size() * 16);
  for (const LidarPoint& p : scan.points) {
    const Eigen::Vector3f xyz = Coordinates(p, frame);
    Put(out, xyz.x());
    Put(out, xyz.y());
    Put(out, xyz.z());
    Put(out, p.intensity);
  }
  return out;
}

}  // namespace

void WriteScan(const LidarScan& scan, const std::string& path, ScanFrame frame,
               const Eigen::Isometry3d& X_WL) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".pcd") {
    core::WriteFileAtomically(path, Pcd(scan, frame, X_WL));
  } else if (ext == ".ply") {
    core::WriteFileAtomically(path, Ply(scan, frame));
  } else if (ext == ".bin") {
    core::WriteFileAtomically(path, KittiBin(scan, frame));
  } else {
    throw InputError(path + ": unknown point cloud extension '" + ext +
                     "'; use .pcd, .ply or .bin (KITTI)");
  }
}

}  // namespace autoscan::sim
