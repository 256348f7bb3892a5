#pragma once
/// Gazebo worlds into autoscan world files: `autoscan world import` (format: docs/worlds.md).

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace autoscan::sim {

/// Model-name patterns to semantic classes, first match wins (worlds/import_classes.yaml).
struct ClassRule {
  std::string pattern;   // shell wildcard (* and ?), matched without regard to case
  std::string semantic;  // a class name of SemanticClassNames()
};

/// Reads a class table file: `classes: [{pattern: "*tree*", class: vegetation}, ...]`. Throws
/// InputError naming the file, line and fix.
std::vector<ClassRule> LoadClassRules(const std::string& path);

/// The class of a model by its name and the names of the models around it (innermost first):
/// the first rule matching any of them, else "other".
std::string ClassifyModel(const std::vector<ClassRule>& rules,
                          const std::vector<std::string>& names);

struct WorldImportOptions {
  std::vector<std::string> model_path;  // where model:// URIs resolve, before GAZEBO_MODEL_PATH
  std::vector<ClassRule> classes;       // model-name patterns to classes
  std::string out;                      // the world file to be written: references are relative
                                        // to its folder
};

/// What an import made of the SDF file, and what it left out.
struct WorldImport {
  std::string yaml;                     // the world file's text
  std::map<std::string, int> imported;  // bodies by kind ("box", "mesh", ...)
  std::map<std::string, int> by_class;  // objects by class
  std::map<std::string, int> skipped;   // what was left out, by reason, with counts
  std::string terrain;                  // one line: what the terrain became
};

/// Reads a Gazebo world (.world or .sdf) through libsdformat, `<include>`s resolved against
/// options.model_path then GAZEBO_MODEL_PATH, and turns the collision geometry of its static
/// models into a world file: a heightmap, a ground mesh (a model of class ground) or a plane as
/// the terrain, every other box, cylinder, sphere and mesh as an object at its world pose (the
/// `<state>` block's model poses where present). A body whose model names match no class rule
/// is classed by its mesh's URI (model://pine_tree/... included as "tree_12"). Writes nothing: the
/// caller writes report.yaml to options.out. Throws InputError "file:line: problem" for what
/// libsdformat refuses, and for an SDF file without a world.
WorldImport ImportSdfWorld(const std::string& path, const WorldImportOptions& options);

}  // namespace autoscan::sim
