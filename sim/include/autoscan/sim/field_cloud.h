#pragma once
// Point clouds for `autoscan cloud`: read from PCD, PLY, KITTI .bin or XYZ text, written back as
// PCD with every input field kept and the computed ones added.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace autoscan::sim {

struct FieldCloud {
  std::vector<Eigen::Vector3f> points;  // x y z as stored (PCD: through VIEWPOINT)
  std::vector<std::string> fields;      // other fields, in file order
  std::vector<std::vector<float>> values;
  /// Values of `name`, or nullptr.
  const std::vector<float>* Find(const std::string& name) const;
  /// Adds (or replaces) a field.
  void Set(const std::string& name, std::vector<float> v);
};

/// By extension: .pcd (binary or ascii), .ply (binary little-endian or ascii, vertex x y z first
/// then any scalar properties), .bin (KITTI float32 x y z intensity), .xyz or .txt (x y z per
/// line, further columns ignored). Throws core::InputError naming the file and the problem.
FieldCloud ReadCloudFile(const std::string& path);

/// Binary PCD, every field as F4, written atomically.
void WriteFieldPcd(const FieldCloud& cloud, const std::string& path);

}  // namespace autoscan::sim
