#include "autoscan/sim/field_cloud.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "autoscan/core/atomic_file.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/point_cloud_io.h"

namespace autoscan::sim {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(path + ": point cloud file not found");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

FieldCloud ReadKitti(const std::string& path) {
  const std::string data = Slurp(path);
  if (data.size() % 16 != 0) {
    throw core::InputError(path + ": KITTI .bin size " + std::to_string(data.size()) +
                           " is not a multiple of 16 bytes (float32 x y z intensity)");
  }
  FieldCloud c;
  c.fields = {"intensity"};
  c.values.resize(1);
  for (std::size_t i = 0; i < data.size(); i += 16) {
    float v[4];
    std::memcpy(v, data.data() + i, 16);
    c.points.emplace_back(v[0], v[1], v[2]);
    c.values[0].push_back(v[3]);
  }
  return c;
}

FieldCloud ReadXyz(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::InputError(path + ": point cloud file not found");
  FieldCloud c;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    std::istringstream words(line);
    float x, y, z;
    if (!(words >> x >> y >> z)) {
      throw core::InputError(path + ":" + std::to_string(number) + ": expected x y z numbers");
    }
    c.points.emplace_back(x, y, z);
  }
  return c;
}

int PlySize(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
      type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

double PlyValue(const char* p, const std::string& type) {
  auto load = [p](auto v) {
    std::memcpy(&v, p, sizeof v);
    return static_cast<double>(v);
  };
  if (type == "char" || type == "int8") return load(std::int8_t{});
  if (type == "uchar" || type == "uint8") return load(std::uint8_t{});
  if (type == "short" || type == "int16") return load(std::int16_t{});
  if (type == "ushort" || type == "uint16") return load(std::uint16_t{});
  if (type == "int" || type == "int32") return load(std::int32_t{});
  if (type == "uint" || type == "uint32") return load(std::uint32_t{});
  if (type == "float" || type == "float32") return load(float{});
  return load(double{});
}

FieldCloud ReadPly(const std::string& path) {
  const std::string data = Slurp(path);
  const std::size_t end = data.find("end_header\n");
  if (data.rfind("ply", 0) != 0 || end == std::string::npos)
    throw core::InputError(path + ": not a PLY file (no 'ply' ... 'end_header')");
  std::istringstream header(data.substr(0, end));
  std::string line, format;
  std::size_t count = 0;
  std::vector<std::pair<std::string, std::string>> properties;  // (type, name) of vertex
  bool in_vertex = false;
  while (std::getline(header, line)) {
    std::istringstream w(line);
    std::string key;
    w >> key;
    if (key == "format") {
      w >> format;
    } else if (key == "element") {
      std::string name;
      w >> name;
      in_vertex = name == "vertex";
      if (in_vertex) w >> count;
    } else if (key == "property" && in_vertex) {
      std::string type, name;
      w >> type >> name;
      if (type == "list" || PlySize(type) == 0)
        throw core::InputError(path + ": vertex property '" + line + "' is not a scalar type");
      properties.emplace_back(type, name);
    }
  }
  if (properties.size() < 3 || properties[0].second != "x" || properties[1].second != "y" ||
      properties[2].second != "z")
    throw core::InputError(path + ": PLY vertices need x y z as their first properties");
  if (format != "binary_little_endian" && format != "ascii")
    throw core::InputError(path + ": PLY format " + format +
                           " is not supported; use binary_little_endian or ascii");
  FieldCloud c;
  for (std::size_t k = 3; k < properties.size(); ++k) c.fields.push_back(properties[k].second);
  c.values.resize(c.fields.size());
  std::vector<double> v(properties.size());
  std::size_t offset = end + std::strlen("end_header\n");
  std::istringstream text(format == "ascii" ? data.substr(offset) : std::string());
  for (std::size_t i = 0; i < count; ++i) {
    for (std::size_t k = 0; k < properties.size(); ++k) {
      if (format == "ascii") {
        if (!(text >> v[k]))
          throw core::InputError(path + ": PLY vertex " + std::to_string(i) + " is short");
        continue;
      }
      const int size = PlySize(properties[k].first);
      if (offset + static_cast<std::size_t>(size) > data.size())
        throw core::InputError(path + ": PLY data ends before its " + std::to_string(count) +
                               " vertices");
      v[k] = PlyValue(data.data() + offset, properties[k].first);
      offset += static_cast<std::size_t>(size);
    }
    c.points.emplace_back(static_cast<float>(v[0]), static_cast<float>(v[1]),
                          static_cast<float>(v[2]));
    for (std::size_t k = 3; k < properties.size(); ++k)
      c.values[k - 3].push_back(static_cast<float>(v[k]));
  }
  return c;
}

}  // namespace

const std::vector<float>* FieldCloud::Find(const std::string& name) const {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (fields[i] == name) return &values[i];
  }
  return nullptr;
}

void FieldCloud::Set(const std::string& name, std::vector<float> v) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (fields[i] == name) {
      values[i] = std::move(v);
      return;
    }
  }
  fields.push_back(name);
  values.push_back(std::move(v));
}

FieldCloud ReadCloudFile(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".pcd") {
    sim::PcdCloud pcd = sim::ReadPcd(path);
    FieldCloud c;
    c.points = std::move(pcd.points_W);
    c.fields = std::move(pcd.fields);
    c.values = std::move(pcd.values);
    return c;
  }
  if (ext == ".ply") return ReadPly(path);
  if (ext == ".bin") return ReadKitti(path);
  if (ext == ".xyz" || ext == ".txt") return ReadXyz(path);
  throw core::InputError(path + ": unknown point cloud type '" + ext +
                         "'; use .pcd, .ply, .bin (KITTI) or .xyz");
}

void WriteFieldPcd(const FieldCloud& c, const std::string& path) {
  std::ostringstream h;
  h << "# .PCD v0.7 - autoscan cloud\nVERSION 0.7\nFIELDS x y z";
  for (const std::string& f : c.fields) h << ' ' << f;
  h << "\nSIZE 4 4 4";
  for (std::size_t i = 0; i < c.fields.size(); ++i) h << " 4";
  h << "\nTYPE F F F";
  for (std::size_t i = 0; i < c.fields.size(); ++i) h << " F";
  h << "\nCOUNT 1 1 1";
  for (std::size_t i = 0; i < c.fields.size(); ++i) h << " 1";
  h << "\nWIDTH " << c.points.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS "
    << c.points.size() << "\nDATA binary\n";
  std::string out = h.str();
  out.reserve(out.size() + c.points.size() * 4 * (3 + c.fields.size()));
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    out.append(reinterpret_cast<const char*>(c.points[i].data()), 12);
    for (const auto& v : c.values) out.append(reinterpret_cast<const char*>(&v[i]), 4);
  }
  core::WriteFileAtomically(path, out);
}

}  // namespace autoscan::sim
