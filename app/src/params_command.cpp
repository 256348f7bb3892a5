// `autoscan params`: every parameter key of a trial with its default, unit, range, meaning and
// source; --markdown as a table; --doc the whole of docs/parameters.md, which is made by it.

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <memory>

#include "autoscan/core/params.h"
#include "autoscan/sim/heightfield.h"
#include "autoscan/sim/vehicle_params.h"
#include "autoscan/trial/path_tracker.h"
#include "autoscan/trial/trial.h"
#include "command.h"

namespace autoscan::app {
namespace {

struct ParamsOptions {
  std::string planner = "paper";
  std::string tracker = "pure-pursuit";
  bool markdown = false;
  bool doc = false;
};

// "The ...": a registry's one-line description as a sentence.
std::string Sentence(std::string text) {
  if (!text.empty()) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  return text + ".";
}

// Whether `docs` holds `d` with the same default.
bool Holds(const std::vector<core::ParamDoc>& docs, const core::ParamDoc& d) {
  return std::any_of(docs.begin(), docs.end(), [&](const core::ParamDoc& e) {
    return e.key == d.key && e.default_value == d.default_value;
  });
}

// A planner's keys for the page: the table, or, for a planner that has every key of one listed
// before it (the baselines that run the paper's cycle), that planner's name and its own others.
std::string PlannerKeys(const trial::PlannerEntry& p,
                        const std::vector<const trial::PlannerEntry*>& listed) {
  const std::vector<core::ParamDoc> docs = p.docs();
  for (const trial::PlannerEntry* earlier : listed) {
    const std::vector<core::ParamDoc> shared = earlier->docs();
    if (!std::all_of(shared.begin(), shared.end(),
                     [&](const core::ParamDoc& d) { return Holds(docs, d); })) {
      continue;
    }
    std::vector<core::ParamDoc> own;
    for (const core::ParamDoc& d : docs) {
      if (!Holds(shared, d)) own.push_back(d);
    }
    const std::string keys = "Every key of planner `" + earlier->name + "`, with its defaults";
    if (own.empty()) return keys + ".\n\n";
    return keys + "; and its own:\n\n" + core::MarkdownTable(own) + "\n";
  }
  return core::MarkdownTable(docs) + "\n";
}

// The page docs/parameters.md: every registered component's table, then the world file's.
std::string ParametersPage() {
  std::string page =
      "# Parameters\n\n"
      "Every parameter, declared once in its component's table (key, unit, valid values, "
      "meaning, source); this page is made from those tables by `autoscan params --doc` (a test "
      "checks that it is current). Trials take them as `--param key=value` (run, bench trials; "
      "`track` also as `--tracker.KEY VALUE`); each planner's and tracker's keys carry its "
      "prefix. \"Paper\" is Huang et al. 2020 ([planner.md](planner.md)); \"ours\" names the "
      "page that explains the choice; measured figures are in [results.md](results.md).\n\n";
  page += "## The trial loop (`trial.*`, `energy.*`, `sensor.*`, `metrics.*`)\n\n" +
          core::MarkdownTable(trial::LoopParamTable().Docs()) + "\n";
  std::vector<const trial::PlannerEntry*> listed;
  for (const trial::PlannerEntry* p : trial::Planners()) {
    page += "## Planner `" + p->name + "` (`" + p->prefix + "*`)\n\n" + Sentence(p->description) +
            "\n\n" + PlannerKeys(*p, listed);
    listed.push_back(p);
  }
  for (const trial::TrackerEntry* t : trial::Trackers()) {
    page += "## Tracker `" + t->name + "` (`" + t->prefix + "*`)\n\n" + Sentence(t->description) +
            "\n\n" + core::MarkdownTable(t->docs()) + "\n";
  }
  page += "## World files: `robot.drive`\n\n" +
          core::MarkdownTable(sim::VehicleParamTable().Docs()) +
          "\n## World files: `terrain.heightfield`\n\n`size: [x, y]` gives `size_x` and "
          "`size_y`.\n\n" +
          core::MarkdownTable(sim::HeightfieldParamTable().Docs());
  return page;
}

int Run(const ParamsOptions& o) {
  if (o.doc) {
    std::fputs(ParametersPage().c_str(), stdout);
    return kExitDone;
  }
  const std::vector<core::ParamDoc> docs = trial::ParamDocsFor(o.planner, o.tracker);
  std::fputs((o.markdown ? core::MarkdownTable(docs) : core::HelpLines(docs)).c_str(), stdout);
  return kExitDone;
}

}  // namespace

void AddParamsCommand(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<ParamsOptions>();
  CLI::App* cmd = Subcommand(
      app, "params",
      "List the --param keys of a trial: the loop's, the planner's and the tracker's, with "
      "default, unit, valid values, meaning and source");
  WithDefault(*cmd, "--planner", o->planner, "Whose keys to list");
  WithDefault(*cmd, "--tracker", o->tracker, "Whose keys to list");
  Flag(*cmd, "--markdown", o->markdown, "A Markdown table");
  Flag(*cmd, "--doc", o->doc,
       "The whole page docs/parameters.md: every planner's and tracker's keys, and the world "
       "file's drive and heightfield fields");
  commands.push_back({cmd, [o](Interrupts&) { return Run(*o); }});
}

}  // namespace autoscan::app
