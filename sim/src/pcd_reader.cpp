#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/point_cloud_io.h"

namespace autoscan::sim {
namespace {

struct Header {
  std::vector<std::string> fields;
  std::vector<int> sizes;
  std::vector<char> types;
  std::vector<int> counts;
  std::size_t points = 0;
  bool binary = true;
  Eigen::Isometry3d viewpoint = Eigen::Isometry3d::Identity();
};

Header ReadHeader(std::istream& in, const std::string& path) {
  Header h;
  bool have_points = false, have_data = false;
  std::size_t width = 0, height = 1;
  for (std::string line; !have_data && std::getline(in, line);) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key.empty() || key[0] == '#') continue;
    if (key == "FIELDS") {
      for (std::string f; words >> f;) h.fields.push_back(f);
    } else if (key == "SIZE") {
      for (int v; words >> v;) h.sizes.push_back(v);
    } else if (key == "TYPE") {
      for (char v; words >> v;) h.types.push_back(v);
    } else if (key == "COUNT") {
      for (int v; words >> v;) h.counts.push_back(v);
    } else if (key == "WIDTH") {
      words >> width;
    } else if (key == "HEIGHT") {
      words >> height;
    } else if (key == "POINTS") {
      have_points = static_cast<bool>(words >> h.points);
    } else if (key == "VIEWPOINT") {
      double v[7];
      for (double& x : v) words >> x;
      if (!words) throw InputError(path + ": VIEWPOINT needs tx ty tz qw qx qy qz");
      h.viewpoint = Eigen::Translation3d(v[0], v[1], v[2]) *
                    Eigen::Quaterniond(v[3], v[4], v[5], v[6]).normalized();
    } else if (key == "DATA") {
      std::string kind;
      words >> kind;
      if (kind != "binary" && kind != "ascii") {
        throw InputError(path + ": PCD DATA " + kind +
                         " is not supported; save it as binary or ascii");
      }
      h.binary = kind == "binary";
      have_data = true;
    }
  }
  if (!have_data) throw InputError(path + ": not a PCD file (no DATA line)");
  if (!have_points) h.points = width * height;
  if (h.counts.empty()) h.counts.assign(h.fields.size(), 1);
  if (h.sizes.size() != h.fields.size() || h.types.size() != h.fields.size() ||
      h.counts.size() != h.fields.size()) {
    throw InputError(path + ": FIELDS, SIZE, TYPE and COUNT list different numbers of fields");
  }
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    const int s = h.sizes[i];
    const char t = h.types[i];
    const bool ok = h.counts[i] == 1 &&
                    (t == 'F' ? (s == 4 || s == 8)
                              : (t == 'U' || t == 'I') && (s == 1 || s == 2 || s == 4 || s == 8));
    if (!ok) {
      throw InputError(path + ": field " + h.fields[i] + " (TYPE " + t + ", SIZE " +
                       std::to_string(s) + ", COUNT " + std::to_string(h.counts[i]) +
                       ") is not supported; use COUNT 1 of F4/F8 or U/I 1, 2, 4, 8");
    }
  }
  if (h.fields.size() < 3 || h.fields[0] != "x" || h.fields[1] != "y" || h.fields[2] != "z" ||
      h.types[0] != 'F' || h.types[1] != 'F' || h.types[2] != 'F') {
    throw InputError(path + ": a PCD file needs float fields x y z first (FIELDS x y z ...)");
  }
  return h;
}

template <typename T>
double Load(const char* bytes) {
  T v;
  std::memcpy(&v, bytes, sizeof(T));
  return static_cast<double>(v);
}

double Decode(const char* bytes, char type, int size) {
  if (type == 'F') return size == 4 ? Load<float>(bytes) : Load<double>(bytes);
  if (type == 'U') {
    switch (size) {
      case 1:
        return Load<std::uint8_t>(bytes);
      case 2:
        return Load<std::uint16_t>(bytes);
      case 4:
        return Load<std::uint32_t>(bytes);
      default:
        return Load<std::uint64_t>(bytes);
    }
  }
  switch (size) {
    case 1:
      return Load<std::int8_t>(bytes);
    case 2:
      return Load<std::int16_t>(bytes);
    case 4:
      return Load<std::int32_t>(bytes);
    default:
      return Load<std::int64_t>(bytes);
  }
}

// A header's POINTS is checked against the bytes after the header before anything is sized by
// it: binary data holds each point's record (`record_bytes`), ascii data at least a character
// and a separator a point (the last point's may end the file).
void CheckPointsFit(std::istream& in, const Header& h, std::size_t record_bytes,
                    const std::string& path) {
  const std::istream::pos_type data_start = in.tellg();
  in.seekg(0, std::ios::end);
  const auto left = static_cast<std::uintmax_t>(in.tellg() - data_start);
  in.seekg(data_start);
  const std::uintmax_t per_point = h.binary ? record_bytes : 2u;
  const std::uintmax_t last_separator = h.binary ? 0 : 1;
  if (per_point > 0 && h.points > (left + last_separator) / per_point) {
    throw InputError(path + ": PCD data is shorter than its POINTS " + std::to_string(h.points) +
                     " say (" + std::to_string(left) + " bytes after the header, at least " +
                     std::to_string(per_point) + " a point); fix POINTS (and WIDTH x HEIGHT)");
  }
}

}  // namespace

const std::vector<float>& PcdCloud::Field(const std::string& field) const {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (fields[i] == field) return values[i];
  }
  std::string known;
  for (const std::string& f : fields) known += (known.empty() ? "" : ", ") + f;
  throw InputError(file + ": no field '" + field + "' (it has x, y, z" +
                   (known.empty() ? "" : ", " + known) + ")");
}

PcdCloud ReadPcd(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": point cloud file not found");
  const Header h = ReadHeader(in, path);
  const std::size_t n_fields = h.fields.size();
  std::vector<std::size_t> offsets(n_fields, 0);
  std::size_t record_bytes = 0;
  for (std::size_t f = 0; f < n_fields; ++f) {
    offsets[f] = record_bytes;
    record_bytes += static_cast<std::size_t>(h.sizes[f]);
  }
  CheckPointsFit(in, h, record_bytes, path);
  PcdCloud cloud;
  cloud.file = path;
  cloud.viewpoint = h.viewpoint;
  cloud.fields.assign(h.fields.begin() + 3, h.fields.end());
  cloud.values.assign(cloud.fields.size(), std::vector<float>(h.points));
  cloud.points_W.resize(h.points);
  std::vector<double> record(n_fields);
  std::vector<char> data;
  if (h.binary) {
    data.resize(record_bytes * h.points);
    in.read(data.data(), static_cast<std::streamsize>(data.size()));
    if (static_cast<std::size_t>(in.gcount()) != data.size()) {
      throw InputError(path + ": PCD data is shorter than its POINTS " + std::to_string(h.points) +
                       " say");
    }
  }
  const Eigen::Isometry3f X_WV = h.viewpoint.cast<float>();
  for (std::size_t i = 0; i < h.points; ++i) {
    for (std::size_t f = 0; f < n_fields; ++f) {
      if (h.binary) {
        record[f] = Decode(&data[i * record_bytes + offsets[f]], h.types[f], h.sizes[f]);
      } else if (!(in >> record[f])) {
        throw InputError(path + ": ascii PCD point " + std::to_string(i) + " field " + h.fields[f] +
                         " is missing or not a number");
      }
    }
    cloud.points_W[i] =
        X_WV * Eigen::Vector3f(static_cast<float>(record[0]), static_cast<float>(record[1]),
                               static_cast<float>(record[2]));
    for (std::size_t f = 3; f < n_fields; ++f) {
      cloud.values[f - 3][i] = static_cast<float>(record[f]);
    }
  }
  return cloud;
}

}  // namespace autoscan::sim
