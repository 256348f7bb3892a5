#include "fuzz_targets.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "autoscan/core/errors.h"
#include "autoscan/sim/field_cloud.h"
#include "autoscan/sim/lidar_spec.h"
#include "autoscan/sim/robot_model.h"
#include "autoscan/sim/world_spec.h"
#include "autoscan/trial/experiment.h"
#include "autoscan/trial/plan_files.h"
#include "autoscan/trial/suite_compare.h"
#include "autoscan/trial/tracker_settings.h"
#include "autoscan/trial/tuning.h"

namespace autoscan::fuzz {
namespace {

namespace fs = std::filesystem;

void ReadCloud(const std::string& path) { sim::ReadCloudFile(path); }

const std::vector<Target> kTargets = {
    {"world", ".yaml", [](const std::string& p) { sim::LoadWorldSpec(p); }},
    {"sensor", ".yaml", [](const std::string& p) { sim::LoadLidarSpec(p); }},
    {"urdf", ".urdf", [](const std::string& p) { sim::LoadUrdf(p); }},
    {"pcd", ".pcd", ReadCloud},
    {"ply", ".ply", ReadCloud},
    {"kitti", ".bin", ReadCloud},
    {"xyz", ".xyz", ReadCloud},
    {"path_csv", ".csv", [](const std::string& p) { trial::ReadPathCsv(p); }},
    {"sites_csv", ".csv", [](const std::string& p) { trial::ReadSitesCsv(p); }},
    {"experiment", ".yaml", [](const std::string& p) { trial::LoadExperiment(p); }},
    {"tune", ".yaml", [](const std::string& p) { trial::LoadTuneSpec(p); }},
    {"tracker_settings", ".yaml", [](const std::string& p) { trial::ReadTrackerSettings(p); }},
    {"trial_metrics", ".json", [](const std::string& p) { trial::ReadTrialFigures(p); }},
};

// One scratch folder per process, removed at exit.
const fs::path& ScratchDir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("autoscan_fuzz_" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(fs::temp_directory_path() / ("autoscan_fuzz_" + std::to_string(::getpid())),
                     ec);
    });
    return d;
  }();
  return dir;
}

}  // namespace

const std::vector<Target>& Targets() { return kTargets; }

const Target& FindTarget(const std::string& name) {
  for (const Target& t : kTargets) {
    if (name == t.name) return t;
  }
  std::fprintf(stderr, "autoscan fuzz: no target '%s'\n", name.c_str());
  std::abort();
}

void RunOne(const Target& target, const std::uint8_t* data, std::size_t size) {
  const std::string path = (ScratchDir() / (std::string("input") + target.extension)).string();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    target.parse(path);
  } catch (const core::InputError&) {
    // the one-line error a bad file gets
  }
}

}  // namespace autoscan::fuzz
