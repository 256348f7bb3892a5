#pragma once
// Where a file reference of a world or URDF file may point: package:// and model:// URIs as ROS
// and Gazebo write them, file:// URIs and plain paths.

#include <filesystem>
#include <string>
#include <vector>

namespace autoscan::sim::detail {

/// The files `uri` may name, in search order. `package://PKG/rest` and `model://PKG/rest`: in
/// each of `search_dirs` DIR/PKG/rest (and DIR/rest where DIR is itself named PKG), then in a
/// folder named PKG above `base_dir` (a file inside its own package), then base_dir/rest.
/// `file:///abs/path`: that path. Anything else: a path, relative to `base_dir`.
std::vector<std::filesystem::path> ResourceCandidates(const std::string& uri,
                                                      const std::string& base_dir,
                                                      const std::vector<std::string>& search_dirs);

/// Whether `uri` is a package:// or model:// URI.
bool IsPackageUri(const std::string& uri);

/// The folders of a colon-separated search path in the environment (GAZEBO_MODEL_PATH); empty
/// when it is unset.
std::vector<std::string> EnvironmentSearchPath(const char* name);

}  // namespace autoscan::sim::detail
