#pragma once
// What autoscan checks in a PCD file before PCL reads it: PCL's reader reports little (a short
// ascii line reads as zeros), so the header, the data's length and ascii values are checked
// here, each failure one line naming the file and the fix; and VIEWPOINT in double, which PCL
// reads in float.

#include <Eigen/Geometry>
#include <string>

namespace autoscan::sim::detail {

// Throws core::InputError naming the file and what is wrong; returns the file's VIEWPOINT.
Eigen::Isometry3d CheckPcdFile(const std::string& path);

}  // namespace autoscan::sim::detail
