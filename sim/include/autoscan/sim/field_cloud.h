#pragma once
/// Point clouds as files hold them: read from PCD (every encoding and field layout PCL writes),
/// PLY, KITTI .bin or XYZ text, and written back as PCD with every field kept.
///
/// Coordinates are read in double and kept as float offsets from `origin`, so that a
/// georeferenced survey (UTM-sized coordinates) keeps millimetres; they are written back as
/// origin + offset, in double where the input had double x y z.

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace autoscan::sim {

/// How a field is stored, as PCD declares it: TYPE (F float, U unsigned, I signed), SIZE in
/// bytes and COUNT values per point.
struct FieldType {
  char type = 'F';
  int size = 4;
  int count = 1;
  bool operator==(const FieldType&) const = default;
};

/// One field besides x y z: `count` values per point, point after point.
struct CloudField {
  std::string name;
  FieldType type;
  std::vector<double> values;
};

struct FieldCloud {
  std::vector<Eigen::Vector3f> points;               // x y z as stored, less `origin`
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // added back when written
  bool double_xyz = false;                           // x y z were F8 in the file: written so again
  /// An organised cloud's layout (height > 1, width x height = points); height 1 otherwise.
  std::uint32_t width = 0, height = 1;
  /// The acquisition pose (PCD VIEWPOINT), kept as PCL keeps it: the points are not moved by it
  /// unless ReadOptions::apply_viewpoint.
  Eigen::Isometry3d viewpoint = Eigen::Isometry3d::Identity();
  std::vector<CloudField> fields;  // in file order
  std::size_t dropped = 0;         // points left out on reading because x, y or z was not finite
  std::string file;                // where it was read from, for messages
  std::string comment;             // written as the PCD header's comment line (binary encodings)

  /// The field called `name`, or nullptr.
  const CloudField* Find(const std::string& name) const;
  /// The values of a one-value-per-point field as floats; throws InputError naming the file's
  /// fields when there is no such field (or it has COUNT > 1).
  std::vector<float> Floats(const std::string& name) const;
  /// Adds (or replaces) a field stored as F4.
  void Set(const std::string& name, const std::vector<float>& values);
  /// Adds (or replaces) a field of any type; `values` holds type.count values per point.
  void Set(const std::string& name, FieldType type, std::vector<double> values);
  /// The cloud as stored in the file (origin added back), in double.
  Eigen::Vector3d Stored(std::size_t i) const { return origin + points[i].cast<double>(); }
};

struct ReadOptions {
  /// Where the points' float offsets start; unset: zero for clouds within kAutoOriginBeyond of
  /// zero, otherwise the centre of the cloud's bounds rounded to whole metres.
  std::optional<Eigen::Vector3d> origin;
  /// Places a sensor-frame cloud in the world by its VIEWPOINT (the files `autoscan scan --frame
  /// sensor` and `autoscan drive --scans` write). PCD only.
  bool apply_viewpoint = false;
};

/// Coordinates up to this far from zero [m] are kept as they are (float resolution 0.1 mm at
/// 1 km); a cloud reaching farther gets an origin of its own unless one is given.
constexpr double kAutoOriginBeyond = 1000.0;

/// By extension: .pcd (PCL's reader: ascii, binary, binary_compressed; any field layout, COUNT,
/// padding, organised or not), .ply (PCL's reader: ascii, binary little- or big-endian), .bin
/// (KITTI float32 x y z intensity), .xyz or .txt (x y z per line, further columns ignored).
/// Points whose x, y or z is not finite (NaN placeholders) are left out and counted in `dropped`;
/// an organised cloud that loses points is unorganised from then on. Throws core::InputError
/// naming the file and the problem.
FieldCloud ReadCloudFile(const std::string& path, const ReadOptions& options = {});

/// PCD encodings PCL writes.
enum class PcdEncoding { kBinary, kBinaryCompressed, kAscii };

/// Writes `cloud` as PCD through PCL, atomically: x y z (F8 when cloud.double_xyz or the origin
/// is not zero, F4 otherwise), then every field with its type; the organised layout when
/// width x height covers the points; VIEWPOINT from cloud.viewpoint (in float, as PCL writes it).
void WriteCloudPcd(const FieldCloud& cloud, const std::string& path,
                   PcdEncoding encoding = PcdEncoding::kBinary);

}  // namespace autoscan::sim
