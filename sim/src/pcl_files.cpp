// The only translation unit that includes PCL: its readers and writer, and the conversion of its
// generic cloud (pcl::PCLPointCloud2) from and to ours.

#include "pcl_files.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/errors.h"

namespace autoscan::sim::detail {
namespace {

// Calls `f` with a value of the C++ type of PCL's `datatype` (FLOAT64 for any other).
template <class F>
auto WithType(std::uint8_t datatype, const F& f) {
  switch (datatype) {
    case pcl::PCLPointField::INT8:
      return f(std::int8_t{});
    case pcl::PCLPointField::UINT8:
      return f(std::uint8_t{});
    case pcl::PCLPointField::INT16:
      return f(std::int16_t{});
    case pcl::PCLPointField::UINT16:
      return f(std::uint16_t{});
    case pcl::PCLPointField::INT32:
      return f(std::int32_t{});
    case pcl::PCLPointField::UINT32:
      return f(std::uint32_t{});
    case pcl::PCLPointField::INT64:
      return f(std::int64_t{});
    case pcl::PCLPointField::UINT64:
      return f(std::uint64_t{});
    case pcl::PCLPointField::FLOAT32:
      return f(float{});
    default:
      return f(double{});
  }
}

double Decode(const std::uint8_t* bytes, std::uint8_t datatype) {
  return WithType(datatype, [bytes](auto v) {
    std::memcpy(&v, bytes, sizeof v);
    return static_cast<double>(v);
  });
}

void Encode(double value, std::uint8_t datatype, std::uint8_t* bytes) {
  WithType(datatype, [value, bytes](auto v) {
    v = static_cast<decltype(v)>(value);
    std::memcpy(bytes, &v, sizeof v);
  });
}

bool Known(std::uint8_t datatype) {
  return datatype >= pcl::PCLPointField::INT8 && datatype <= pcl::PCLPointField::UINT64 &&
         pcl::getFieldSize(datatype) > 0;
}

RawCloud FromPcl(const pcl::PCLPointCloud2& c, const std::string& path) {
  if (c.is_bigendian) {
    throw core::InputError(path + ": big-endian point data is not supported; re-save it");
  }
  RawCloud raw;
  raw.width = c.width;
  raw.height = c.height;
  raw.points = static_cast<std::size_t>(c.width) * c.height;
  if (c.data.size() < raw.points * c.point_step) {
    throw core::InputError(path + ": the point data is shorter than WIDTH x HEIGHT (" +
                           std::to_string(raw.points) + ") points say");
  }
  for (const pcl::PCLPointField& f : c.fields) {
    if (f.name == "_") continue;  // padding PCL adds for alignment: no data
    if (!Known(f.datatype)) {
      throw core::InputError(path + ": field " + f.name + " has a type autoscan cannot read");
    }
    const int size = pcl::getFieldSize(f.datatype);
    const int count = std::max<int>(1, static_cast<int>(f.count));
    if (f.offset + static_cast<std::size_t>(size) * count > c.point_step) {
      throw core::InputError(path + ": field " + f.name + " lies outside the point record");
    }
    CloudField field{f.name, {pcl::getFieldType(f.datatype), size, count}, {}};
    field.values.resize(raw.points * count);
    for (std::size_t i = 0; i < raw.points; ++i) {
      const std::uint8_t* record = c.data.data() + i * c.point_step + f.offset;
      for (int k = 0; k < count; ++k) {
        field.values[i * count + k] = Decode(record + k * size, f.datatype);
      }
    }
    raw.fields.push_back(std::move(field));
  }
  return raw;
}

pcl::PCLPointCloud2 ToPcl(const RawCloud& raw) {
  pcl::PCLPointCloud2 c;
  std::uint32_t offset = 0;
  for (const CloudField& f : raw.fields) {
    pcl::PCLPointField field;
    field.name = f.name;
    field.offset = offset;
    field.datatype = static_cast<std::uint8_t>(pcl::getFieldType(f.type.size, f.type.type));
    field.count = static_cast<std::uint32_t>(f.type.count);
    offset += static_cast<std::uint32_t>(f.type.size * f.type.count);
    c.fields.push_back(field);
  }
  c.point_step = offset;
  const bool organised = raw.height > 1 && std::size_t{raw.width} * raw.height == raw.points;
  c.width = organised ? raw.width : static_cast<std::uint32_t>(raw.points);
  c.height = organised ? raw.height : 1;
  c.row_step = c.point_step * c.width;
  c.is_dense = true;
  c.data.resize(raw.points * c.point_step);
  for (std::size_t k = 0; k < raw.fields.size(); ++k) {
    const CloudField& f = raw.fields[k];
    const pcl::PCLPointField& field = c.fields[k];
    for (std::size_t i = 0; i < raw.points; ++i) {
      std::uint8_t* record = c.data.data() + i * c.point_step + field.offset;
      for (int n = 0; n < f.type.count; ++n) {
        Encode(f.values[i * f.type.count + n], field.datatype, record + n * f.type.size);
      }
    }
  }
  return c;
}

// PCL reports its failures on stderr itself; autoscan says what went wrong in one line instead.
void QuietPcl() { pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); }

template <class Reader>
RawCloud ReadWith(Reader& reader, const std::string& path, const char* what) {
  QuietPcl();
  pcl::PCLPointCloud2 cloud;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  if (reader.read(path, cloud, origin, orientation, version) < 0) {
    throw core::InputError(path + ": PCL's " + what +
                           " reader cannot read it (its header and data do not agree, or the "
                           "data is cut short); re-save the file");
  }
  return FromPcl(cloud, path);
}

// The shortest text that reads back as the same double.
std::string Exact(double v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

// PCL's PCD text with its comment line replaced by "# " + comment (when there is one) and its
// VIEWPOINT line, which PCL prints in float to 6 digits, by the exact pose.
std::string PatchHeader(const std::string& pcd, const std::string& comment,
                        const Eigen::Isometry3d& viewpoint) {
  const std::size_t data = pcd.find("\nDATA ");
  const std::string header = pcd.substr(0, data == std::string::npos ? 0 : data + 1);
  std::istringstream lines(header);
  std::string patched;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("#", 0) == 0 && !comment.empty()) {
      line.assign("# ").append(comment);
    } else if (line.rfind("VIEWPOINT", 0) == 0) {
      const Eigen::Vector3d t = viewpoint.translation();
      const Eigen::Quaterniond q(viewpoint.linear());
      line = "VIEWPOINT";
      for (const double v : {t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()}) {
        line.append(" ").append(Exact(v));
      }
    }
    patched.append(line).append("\n");
  }
  return patched + pcd.substr(header.size());
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

RawCloud ReadPcdWithPcl(const std::string& path) {
  pcl::PCDReader reader;
  return ReadWith(reader, path, "PCD");
}

RawCloud ReadPlyWithPcl(const std::string& path) {
  pcl::PLYReader reader;
  return ReadWith(reader, path, "PLY");
}

void WritePcdWithPcl(const RawCloud& raw, const Eigen::Isometry3d& viewpoint,
                     const std::string& comment, const std::string& path, PcdEncoding encoding) {
  QuietPcl();
  const pcl::PCLPointCloud2 cloud = ToPcl(raw);
  const Eigen::Vector3f t = viewpoint.translation().cast<float>();
  const Eigen::Vector4f origin(t.x(), t.y(), t.z(), 0.0f);
  const Eigen::Quaternionf orientation(Eigen::Quaterniond(viewpoint.linear()).cast<float>());
  pcl::PCDWriter writer;
  if (encoding == PcdEncoding::kBinary) {
    std::string out = writer.generateHeaderBinary(cloud, origin, orientation) + "DATA binary\n";
    out.append(reinterpret_cast<const char*>(cloud.data.data()), cloud.data.size());
    core::WriteFileAtomically(path, PatchHeader(out, comment, viewpoint));
  } else if (encoding == PcdEncoding::kBinaryCompressed) {
    std::ostringstream out;
    if (writer.writeBinaryCompressed(out, cloud, origin, orientation) < 0) {
      throw core::Error(path + ": PCL could not compress the cloud");
    }
    core::WriteFileAtomically(path, PatchHeader(out.str(), comment, viewpoint));
  } else {
    // Enough digits that every float and double value reads back as it was.
    bool doubles = false;
    for (const CloudField& f : raw.fields) doubles = doubles || f.type.size == 8;
    const std::string temp = path + ".tmp." + std::to_string(::getpid());
    if (writer.writeASCII(temp, cloud, origin, orientation, doubles ? 17 : 9) < 0) {
      std::remove(temp.c_str());
      throw core::InputError(path + ": cannot write (" + std::strerror(errno) +
                             "); check that the folder exists and is writable");
    }
    const std::string text = Slurp(temp);
    std::remove(temp.c_str());
    core::WriteFileAtomically(path, PatchHeader(text, comment, viewpoint));
  }
}

}  // namespace autoscan::sim::detail
