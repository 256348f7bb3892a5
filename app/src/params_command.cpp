// `autoscan params`: every parameter key of a trial with its default, unit, range, meaning and
// source; --markdown prints the table docs/parameters.md holds.

#include <cstdio>
#include <memory>

#include "autoscan/core/params.h"
#include "autoscan/trial/trial.h"
#include "command.h"

namespace autoscan::app {
namespace {

struct ParamsOptions {
  std::string planner = "paper";
  std::string tracker = "pure-pursuit";
  bool markdown = false;
};

int Run(const ParamsOptions& o) {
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
  Flag(*cmd, "--markdown", o->markdown, "A Markdown table (what docs/parameters.md holds)");
  commands.push_back({cmd, [o](Interrupts&) { return Run(*o); }});
}

}  // namespace autoscan::app
