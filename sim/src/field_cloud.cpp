#include "autoscan/sim/field_cloud.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "autoscan/core/errors.h"
#include "pcd_header.h"
#include "pcl_files.h"
#include "ply_header.h"

namespace autoscan::sim {
namespace {

using detail::RawCloud;

constexpr FieldType kF4{'F', 4, 1};

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(path + ": point cloud file not found");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// x y z and then `others`, as KITTI and XYZ text files lay them out.
RawCloud RawOf(std::vector<double> x, std::vector<double> y, std::vector<double> z,
               std::vector<CloudField> others = {}) {
  RawCloud raw;
  raw.points = x.size();
  raw.width = static_cast<std::uint32_t>(raw.points);
  raw.fields = {{"x", kF4, std::move(x)}, {"y", kF4, std::move(y)}, {"z", kF4, std::move(z)}};
  for (CloudField& f : others) raw.fields.push_back(std::move(f));
  return raw;
}

RawCloud ReadKitti(const std::string& path) {
  const std::string data = Slurp(path);
  if (data.size() % 16 != 0) {
    throw core::InputError(path + ": KITTI .bin size " + std::to_string(data.size()) +
                           " is not a multiple of 16 bytes (float32 x y z intensity)");
  }
  std::vector<double> xyzi[4];
  for (std::size_t i = 0; i < data.size(); i += 16) {
    float v[4];
    std::memcpy(v, data.data() + i, 16);
    for (int k = 0; k < 4; ++k) xyzi[k].push_back(v[k]);
  }
  return RawOf(std::move(xyzi[0]), std::move(xyzi[1]), std::move(xyzi[2]),
               {{"intensity", kF4, std::move(xyzi[3])}});
}

RawCloud ReadXyz(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::InputError(path + ": point cloud file not found");
  std::vector<double> xyz[3];
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    // strtod, not >>: "nan" placeholders read (and are dropped with the others).
    const char* at = line.c_str();
    double v[3];
    for (double& value : v) {
      char* end = nullptr;
      value = std::strtod(at, &end);
      if (end == at || (*end != '\0' && !std::isspace(static_cast<unsigned char>(*end)))) {
        throw core::InputError(path + ":" + std::to_string(number) + ": expected x y z numbers");
      }
      at = end;
    }
    for (int k = 0; k < 3; ++k) xyz[k].push_back(v[k]);
  }
  return RawOf(std::move(xyz[0]), std::move(xyz[1]), std::move(xyz[2]));
}

std::size_t CoordinateField(const RawCloud& raw, const char* name, const std::string& path) {
  for (std::size_t k = 0; k < raw.fields.size(); ++k) {
    if (raw.fields[k].name != name) continue;
    if (raw.fields[k].type.count != 1) {
      throw core::InputError(path + ": field " + name + " has COUNT " +
                             std::to_string(raw.fields[k].type.count) + "; x y z need COUNT 1");
    }
    return k;
  }
  throw core::InputError(path + ": the cloud has no field " + name + "; it needs x, y and z");
}

// The centre of the points' bounds rounded to whole metres, or zero for a cloud near zero.
Eigen::Vector3d AutoOrigin(const std::vector<Eigen::Vector3d>& xyz) {
  if (xyz.empty()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d lo = xyz.front(), hi = xyz.front();
  for (const Eigen::Vector3d& p : xyz) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff()) <= kAutoOriginBeyond) {
    return Eigen::Vector3d::Zero();
  }
  return (0.5 * (lo + hi)).array().round().matrix();
}

FieldCloud FromRaw(RawCloud raw, const std::string& path, const ReadOptions& options,
                   const Eigen::Isometry3d& viewpoint) {
  const std::size_t ix = CoordinateField(raw, "x", path), iy = CoordinateField(raw, "y", path),
                    iz = CoordinateField(raw, "z", path);
  FieldCloud cloud;
  cloud.file = path;
  cloud.double_xyz = raw.fields[ix].type.size == 8 || raw.fields[iy].type.size == 8 ||
                     raw.fields[iz].type.size == 8;
  cloud.viewpoint = options.apply_viewpoint ? Eigen::Isometry3d::Identity() : viewpoint;
  std::vector<Eigen::Vector3d> xyz;
  std::vector<std::size_t> kept;
  xyz.reserve(raw.points);
  for (std::size_t i = 0; i < raw.points; ++i) {
    Eigen::Vector3d p(raw.fields[ix].values[i], raw.fields[iy].values[i], raw.fields[iz].values[i]);
    if (options.apply_viewpoint) p = viewpoint * p;
    if (!p.allFinite()) continue;
    xyz.push_back(p);
    kept.push_back(i);
  }
  cloud.dropped = raw.points - kept.size();
  cloud.origin = options.origin ? *options.origin : AutoOrigin(xyz);
  cloud.points.reserve(xyz.size());
  for (const Eigen::Vector3d& p : xyz) cloud.points.push_back((p - cloud.origin).cast<float>());
  cloud.width = cloud.dropped == 0 ? raw.width : static_cast<std::uint32_t>(kept.size());
  cloud.height = cloud.dropped == 0 ? raw.height : 1;
  for (std::size_t k = 0; k < raw.fields.size(); ++k) {
    if (k == ix || k == iy || k == iz) continue;
    CloudField& f = raw.fields[k];
    if (cloud.dropped > 0) {
      const auto count = static_cast<std::size_t>(f.type.count);
      std::vector<double> values;
      values.reserve(kept.size() * count);
      for (const std::size_t i : kept) {
        values.insert(values.end(), f.values.begin() + i * count,
                      f.values.begin() + (i + 1) * count);
      }
      f.values = std::move(values);
    }
    cloud.fields.push_back(std::move(f));
  }
  return cloud;
}

}  // namespace

const CloudField* FieldCloud::Find(const std::string& name) const {
  for (const CloudField& f : fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::vector<float> FieldCloud::Floats(const std::string& name) const {
  const CloudField* f = Find(name);
  if (f == nullptr || f->type.count != 1) {
    std::string known = "x, y, z";
    for (const CloudField& g : fields) {
      if (g.type.count == 1) known += ", " + g.name;
    }
    throw core::InputError(file + ": no field '" + name + "' with one value per point (it has " +
                           known + ")");
  }
  return std::vector<float>(f->values.begin(), f->values.end());
}

void FieldCloud::Set(const std::string& name, const std::vector<float>& values) {
  Set(name, kF4, std::vector<double>(values.begin(), values.end()));
}

void FieldCloud::Set(const std::string& name, FieldType type, std::vector<double> values) {
  for (CloudField& f : fields) {
    if (f.name == name) {
      f.type = type;
      f.values = std::move(values);
      return;
    }
  }
  fields.push_back({name, type, std::move(values)});
}

FieldCloud ReadCloudFile(const std::string& path, const ReadOptions& options) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (options.apply_viewpoint && ext != ".pcd") {
    throw core::InputError(path + ": only PCD files carry a VIEWPOINT to place the points by");
  }
  if (ext == ".pcd") {
    const Eigen::Isometry3d viewpoint = detail::CheckPcdFile(path);
    return FromRaw(detail::ReadPcdWithPcl(path), path, options, viewpoint);
  }
  const Eigen::Isometry3d none = Eigen::Isometry3d::Identity();
  if (ext == ".ply") {
    detail::CheckPlyFile(path);
    return FromRaw(detail::ReadPlyWithPcl(path), path, options, none);
  }
  if (ext == ".bin") return FromRaw(ReadKitti(path), path, options, none);
  if (ext == ".xyz" || ext == ".txt") return FromRaw(ReadXyz(path), path, options, none);
  throw core::InputError(path + ": unknown point cloud type '" + ext +
                         "'; use .pcd, .ply, .bin (KITTI) or .xyz");
}

void WriteCloudPcd(const FieldCloud& cloud, const std::string& path, PcdEncoding encoding) {
  const std::size_t n = cloud.points.size();
  RawCloud raw;
  raw.points = n;
  raw.width = cloud.width;
  raw.height = cloud.height;
  const bool doubles = cloud.double_xyz || !cloud.origin.isZero();
  const FieldType xyz_type{'F', doubles ? 8 : 4, 1};
  std::vector<double> xyz[3];
  for (auto& axis : xyz) axis.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p = cloud.Stored(i);
    for (int k = 0; k < 3; ++k) xyz[k][i] = p[k];
  }
  raw.fields = {{"x", xyz_type, std::move(xyz[0])},
                {"y", xyz_type, std::move(xyz[1])},
                {"z", xyz_type, std::move(xyz[2])}};
  for (const CloudField& f : cloud.fields) {
    if (f.values.size() != n * static_cast<std::size_t>(f.type.count)) {
      throw core::Error(path + ": field " + f.name + " holds " + std::to_string(f.values.size()) +
                        " values for " + std::to_string(n) + " points");
    }
    raw.fields.push_back(f);
  }
  detail::WritePcdWithPcl(raw, cloud.viewpoint, cloud.comment, path, encoding);
}

}  // namespace autoscan::sim
