#include "autoscan/sim/point_cloud_io.h"

#include <cstring>
#include <filesystem>
#include <sstream>

#include "autoscan/core/atomic_file.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/field_cloud.h"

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

// The scan as a cloud of its fields, the frame and the time base in the header's comment.
FieldCloud AsCloud(const LidarScan& scan, ScanFrame frame, const Eigen::Isometry3d& X_WL) {
  FieldCloud cloud;
  const std::size_t n = scan.points.size();
  std::vector<double> intensity(n), ring(n), time(n), label(n);
  for (std::size_t i = 0; i < n; ++i) {
    const LidarPoint& p = scan.points[i];
    cloud.points.push_back(Coordinates(p, frame));
    intensity[i] = p.intensity;
    ring[i] = p.ring;
    time[i] = p.time - scan.start_time;
    label[i] = static_cast<double>(static_cast<std::uint8_t>(p.label));
  }
  cloud.width = static_cast<std::uint32_t>(n);
  cloud.Set("intensity", {'F', 4, 1}, std::move(intensity));
  cloud.Set("ring", {'U', 2, 1}, std::move(ring));
  cloud.Set("time", {'F', 8, 1}, std::move(time));
  cloud.Set("label", {'U', 1, 1}, std::move(label));
  if (frame == ScanFrame::kSensor) cloud.viewpoint = X_WL;
  std::ostringstream comment;
  comment.precision(9);
  comment << ".PCD v0.7 - autoscan LiDAR scan ("
          << (frame == ScanFrame::kSensor ? "sensor frame, VIEWPOINT the sensor pose"
                                          : "world frame")
          << ", time relative to " << scan.start_time << " s)";
  cloud.comment = comment.str();
  return cloud;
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
    WriteCloudPcd(AsCloud(scan, frame, X_WL), path);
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
