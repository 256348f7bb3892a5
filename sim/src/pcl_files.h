#pragma once
// PCL's PCD and PLY readers and its PCD writer behind an interface without PCL types, so that
// PCL's headers are compiled in one translation unit (pcl_files.cpp) only.

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "autoscan/sim/field_cloud.h"

namespace autoscan::sim::detail {

// A cloud as a file lays it out: every field (x y z among them, wherever they are; padding
// fields named "_" left out), values in double.
struct RawCloud {
  std::vector<CloudField> fields;
  std::size_t points = 0;
  std::uint32_t width = 0, height = 1;
};

// Throw core::InputError naming the file when PCL cannot read it.
RawCloud ReadPcdWithPcl(const std::string& path);
RawCloud ReadPlyWithPcl(const std::string& path);

// Writes atomically (a temporary sibling renamed into place). VIEWPOINT: `viewpoint`, in float
// as PCL writes it; `comment` (when not empty) replaces PCL's comment line in binary encodings.
void WritePcdWithPcl(const RawCloud& cloud, const Eigen::Isometry3d& viewpoint,
                     const std::string& comment, const std::string& path, PcdEncoding encoding);

}  // namespace autoscan::sim::detail
