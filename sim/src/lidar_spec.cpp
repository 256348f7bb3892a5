#include "autoscan/sim/lidar_spec.h"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "autoscan/core/paths.h"
#include "autoscan/core/pose.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/world_spec.h"
#include "autoscan/sim/yaml_fields.h"

namespace autoscan::sim {
namespace {

namespace fs = std::filesystem;
using detail::Fields;

constexpr double kDegToRad = std::numbers::pi / 180.0;

void Require(bool ok, const LidarSpec& s, const std::string& field, double value,
             const std::string& rule) {
  if (ok) return;
  std::ostringstream msg;
  msg << s.source << ": " << field << " = " << value << ": must be " << rule;
  throw InputError(msg.str());
}

}  // namespace

int LidarSpec::ColumnsPerRevolution() const {
  return std::max(1, static_cast<int>(std::lround(2.0 * std::numbers::pi / horizontal_resolution)));
}

double LidarSpec::RaysPerSecond() const {
  return static_cast<double>(ColumnsPerRevolution()) * static_cast<double>(channels.size()) *
         rotation_hz;
}

void LidarSpec::Validate() const {
  if (channels.empty()) {
    throw InputError(source +
                     ": channels: the sensor has no channels; list channels.elevation_deg");
  }
  for (std::size_t i = 0; i < channels.size(); ++i) {
    Require(std::abs(channels[i].elevation) <= std::numbers::pi / 2 + 1e-12, *this,
            "channels.elevation_deg[" + std::to_string(i) + "]", channels[i].elevation / kDegToRad,
            "in [-90, 90]");
  }
  Require(std::isfinite(horizontal_resolution) && horizontal_resolution > 0 &&
              horizontal_resolution <= std::numbers::pi,
          *this, "horizontal_resolution_deg", horizontal_resolution / kDegToRad, "in (0, 180]");
  Require(std::isfinite(rotation_hz) && rotation_hz > 0, *this, "rotation_hz", rotation_hz, "> 0");
  Require(std::isfinite(min_range) && min_range >= 0, *this, "min_range", min_range, ">= 0");
  Require(std::isfinite(max_range) && max_range > min_range, *this, "max_range", max_range,
          "> min_range (" + std::to_string(min_range) + " m)");
  Require(std::isfinite(range_noise) && range_noise >= 0, *this, "range_noise", range_noise,
          ">= 0");
  Require(dropout >= 0 && dropout <= 1, *this, "dropout.probability", dropout, "in [0, 1]");
  Require(dropout_at_max_range >= 0 && dropout_at_max_range <= 1, *this, "dropout.at_max_range",
          dropout_at_max_range, "in [0, 1]");
}

static LidarSpec LoadLidarSpecUnguarded(const std::string& path) {
  const YAML::Node root = detail::LoadYamlFile(path);
  const Fields f(root, path, "sensor",
                 {"name", "channels", "horizontal_resolution_deg", "rotation_hz", "min_range",
                  "max_range", "range_noise", "dropout", "mount", "seed"});
  LidarSpec s;
  s.source = path;
  s.name = f.String("name", fs::path(path).stem().string());
  if (!f.Has("channels")) f.Fail("channels", " is missing: add channels: {elevation_deg: [...]}");
  const Fields c(f.Child("channels"), path, "channels", {"elevation_deg", "azimuth_offset_deg"});
  if (!c.Has("elevation_deg"))
    c.Fail("elevation_deg", " is missing: list one elevation per channel [deg]");
  const std::vector<double> elevation = c.NumberList("elevation_deg");
  std::vector<double> azimuth(elevation.size(), 0.0);
  if (c.Has("azimuth_offset_deg")) {
    azimuth = c.NumberList("azimuth_offset_deg");
    if (azimuth.size() != elevation.size()) {
      c.Fail("azimuth_offset_deg", ": has " + std::to_string(azimuth.size()) + " entries for " +
                                       std::to_string(elevation.size()) +
                                       " channels; give one per channel");
    }
  }
  for (std::size_t i = 0; i < elevation.size(); ++i) {
    s.channels.push_back({elevation[i] * kDegToRad, azimuth[i] * kDegToRad});
  }
  s.horizontal_resolution = f.Number("horizontal_resolution_deg", 0.2) * kDegToRad;
  s.rotation_hz = f.Number("rotation_hz", s.rotation_hz);
  s.min_range = f.Number("min_range", s.min_range);
  s.max_range = f.Number("max_range", s.max_range);
  s.range_noise = f.Number("range_noise", s.range_noise);
  if (f.Has("dropout")) {
    const Fields d(f.Child("dropout"), path, "dropout", {"probability", "at_max_range"});
    s.dropout = d.Number("probability", 0.0, core::Range::Closed(0, 1));
    s.dropout_at_max_range = d.Number("at_max_range", s.dropout, core::Range::Closed(0, 1));
  }
  if (f.Has("mount")) {
    const Fields m(f.Child("mount"), path, "mount", {"link", "position", "rpy_deg"});
    if (m.Has("link") && (m.Has("position") || m.Has("rpy_deg"))) {
      m.Fail("", ": give either link or position/rpy_deg, not both");
    }
    if (m.Has("link")) s.mount_link = m.RequiredString("link");
    if (m.Has("position") || m.Has("rpy_deg")) {
      const std::vector<double> p = m.Numbers("position", 3, {0, 0, 0});
      const std::vector<double> r = m.Numbers("rpy_deg", 3, {0, 0, 0});
      s.mount_pose =
          core::MakePose({p[0], p[1], p[2]}, Eigen::Vector3d(r[0], r[1], r[2]) * kDegToRad);
      s.mount_link.clear();
    }
  }
  s.seed = static_cast<std::uint64_t>(f.Integer("seed", 1, core::Range::NonNegative()));
  s.Validate();
  return s;
}

LidarSpec LoadLidarSpec(const std::string& path) {
  return detail::ReadingYaml(path, [&] { return LoadLidarSpecUnguarded(path); });
}

std::string ResolveLidarSpec(const std::string& name, const std::string& base_dir) {
  const fs::path as_path(name);
  if (as_path.extension() == ".yaml" || as_path.extension() == ".yml") {
    const fs::path full = as_path.is_absolute() ? as_path : fs::path(base_dir) / as_path;
    return core::TidyPath(full);
  }
  for (const fs::path& dir :
       {fs::path(base_dir) / "../robots/sensors", fs::path(DataDir()) / "robots/sensors"}) {
    const fs::path candidate = dir / (name + ".yaml");
    if (fs::is_regular_file(candidate)) return core::TidyPath(candidate);
  }
  throw InputError("sensor '" + name +
                   "': no such preset (pandar40p, vlp16, paper) and not a .yaml file");
}

LidarSpec SensorFor(const WorldSpec& world, const std::string& override_name) {
  if (override_name.empty()) {
    // LoadWorldSpec resolved it to a file; a spec built in code may still hold a preset name.
    if (fs::is_regular_file(world.sensor)) return LoadLidarSpec(world.sensor);
    return LoadLidarSpec(
        ResolveLidarSpec(world.sensor, fs::path(world.file).parent_path().string()));
  }
  return LoadLidarSpec(ResolveLidarSpec(override_name, "."));
}

}  // namespace autoscan::sim
