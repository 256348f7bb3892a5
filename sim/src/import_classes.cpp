#include <fnmatch.h>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/world_import.h"
#include "autoscan/sim/world_spec.h"
#include "autoscan/sim/yaml_fields.h"

namespace autoscan::sim {

static std::vector<ClassRule> LoadClassRulesUnguarded(const std::string& path) {
  const YAML::Node root = detail::LoadYamlFile(path);
  const detail::Fields f(root, path, "class table", {"classes"});
  const YAML::Node list = f.Child("classes");
  if (!list.IsSequence()) {
    f.Fail("classes", ": must be a list of {pattern: \"*tree*\", class: vegetation}");
  }
  std::vector<ClassRule> rules;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const detail::Fields r(list[i], path, "classes[" + std::to_string(i) + "]",
                           {"pattern", "class"});
    ClassRule rule{r.RequiredString("pattern"), r.RequiredString("class")};
    const auto& names = SemanticClassNames();
    if (std::find(names.begin(), names.end(), rule.semantic) == names.end()) {
      const std::string guess = core::DidYouMean(rule.semantic, names);
      r.Fail("class", " = '" + rule.semantic + "': unknown class" +
                          (guess.empty() ? "" : "; did you mean '" + guess + "'?"));
    }
    rules.push_back(std::move(rule));
  }
  return rules;
}

std::vector<ClassRule> LoadClassRules(const std::string& path) {
  return detail::ReadingYaml(path, [&] { return LoadClassRulesUnguarded(path); });
}

std::string ClassifyModel(const std::vector<ClassRule>& rules,
                          const std::vector<std::string>& names) {
  for (const ClassRule& rule : rules) {
    for (const std::string& name : names) {
      if (fnmatch(rule.pattern.c_str(), name.c_str(), FNM_CASEFOLD) == 0) return rule.semantic;
    }
  }
  return "other";
}

}  // namespace autoscan::sim
