#include "resource_uri.h"

#include <cstdlib>
#include <sstream>

namespace autoscan::sim::detail {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPackagePrefixes[] = {"package://", "model://"};

// The part after "package://" or "model://"; empty for any other reference.
std::string PackageReference(const std::string& uri) {
  for (const char* prefix : kPackagePrefixes) {
    const std::string p(prefix);
    if (uri.rfind(p, 0) == 0) return uri.substr(p.size());
  }
  return {};
}

}  // namespace

bool IsPackageUri(const std::string& uri) { return !PackageReference(uri).empty(); }

std::vector<fs::path> ResourceCandidates(const std::string& uri, const std::string& base_dir,
                                         const std::vector<std::string>& search_dirs) {
  std::vector<fs::path> out;
  const std::string file_prefix = "file://";
  if (const std::string rest = PackageReference(uri); !rest.empty()) {
    const std::size_t slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    for (const std::string& dir : search_dirs) {
      out.push_back(fs::path(dir) / package / inside);
      if (fs::path(dir).filename() == package) out.push_back(fs::path(dir) / inside);
    }
    for (fs::path d = fs::absolute(base_dir); !d.empty() && d != d.root_path();
         d = d.parent_path()) {
      if (d.filename() == package) out.push_back(d / inside);
    }
    out.push_back(fs::path(base_dir) / inside);
    return out;
  }
  if (uri.rfind(file_prefix, 0) == 0) {
    out.emplace_back(uri.substr(file_prefix.size()));
    return out;
  }
  const fs::path p(uri);
  out.push_back(p.is_absolute() ? p : fs::path(base_dir) / p);
  return out;
}

std::vector<std::string> EnvironmentSearchPath(const char* name) {
  std::vector<std::string> dirs;
  const char* value = std::getenv(name);
  if (value == nullptr) return dirs;
  std::stringstream in(value);
  for (std::string dir; std::getline(in, dir, ':');) {
    if (!dir.empty()) dirs.push_back(dir);
  }
  return dirs;
}

}  // namespace autoscan::sim::detail
