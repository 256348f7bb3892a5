// `autoscan world import`: a Gazebo world (SDF) into an autoscan world file.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "autoscan/core/atomic_file.h"
#include "autoscan/sim/world_import.h"
#include "autoscan/sim/world_spec.h"
#include "command.h"

namespace autoscan::app {
namespace {

struct ImportOptions {
  std::string sdf;
  std::string out;
  std::vector<std::string> model_path;
  std::string classes;
};

void PrintCounts(const char* label, const std::map<std::string, int>& counts) {
  std::printf("%s", label);
  const char* sep = " ";
  int total = 0;
  for (const auto& [what, n] : counts) {
    if (n == 0) continue;
    std::printf("%s%d %s", sep, n, what.c_str());
    sep = ", ";
    total += n;
  }
  std::printf("%s\n", total == 0 ? " none" : "");
}

int Import(const ImportOptions& o) {
  sim::WorldImportOptions options;
  options.model_path = o.model_path;
  options.classes = sim::LoadClassRules(
      o.classes.empty() ? sim::DataDir() + "/worlds/import_classes.yaml" : o.classes);
  options.out = o.out;
  const sim::WorldImport report = sim::ImportSdfWorld(o.sdf, options);
  const std::filesystem::path folder = std::filesystem::path(o.out).parent_path();
  if (!folder.empty()) std::filesystem::create_directories(folder);
  core::WriteFileAtomically(o.out, report.yaml);
  std::printf("imported %s -> %s\n", o.sdf.c_str(), o.out.c_str());
  std::printf("terrain: %s\n", report.terrain.c_str());
  PrintCounts("objects:", report.imported);
  PrintCounts("classes:", report.by_class);
  PrintCounts("left out:", report.skipped);
  std::printf("next: autoscan world check %s (edit its region: and robot: spawn to taste)\n",
              o.out.c_str());
  return kExitDone;
}

}  // namespace

void AddWorldImportCommand(CLI::App& world, Commands& commands) {
  auto o = std::make_shared<ImportOptions>();
  CLI::App* cmd = Subcommand(world, "import",
                             "Turn a Gazebo world (.world or .sdf) into an autoscan world file");
  Required(*cmd, "sdf", o->sdf, "Gazebo world file (SDF)");
  Required(*cmd, "--out", o->out, "World YAML file to write");
  Repeated(*cmd, "--model-path", o->model_path,
           "Folder where model:// URIs resolve (repeatable; then GAZEBO_MODEL_PATH)");
  Optional(*cmd, "--classes", o->classes,
           "Class table of model-name patterns (default: the shipped worlds/import_classes.yaml)");
  commands.push_back({cmd, [o](Interrupts&) { return Import(*o); }});
}

}  // namespace autoscan::app
