#include "autoscan/trial/tuning.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "autoscan/core/did_you_mean.h"
#include "autoscan/core/errors.h"
#include "autoscan/core/thread_pool.h"
#include "autoscan/sim/world_spec.h"
#include "autoscan/sim/yaml_fields.h"
#include "autoscan/trial/path_tracker.h"
#include "autoscan/trial/plan_files.h"
#include "spec_paths.h"
#include "tracker_keys.h"

namespace autoscan::trial {
namespace {

namespace fs = std::filesystem;
using sim::detail::Fields;

const std::vector<std::string> kKeys = {"name",  "tracker",   "training",  "held_out",    "params",
                                        "fixed", "objective", "algorithm", "evaluations", "seed",
                                        "rate",  "timeout",   "tolerance"};

std::vector<TuneCourse> ReadCourses(const Fields& f, const std::string& key, bool required) {
  std::vector<TuneCourse> courses;
  if (!f.Has(key)) {
    if (required) f.Fail("", ": no " + key + ": give " + key + ": [{world: W.yaml, path: P.csv}]");
    return courses;
  }
  const YAML::Node list = f.Child(key);
  if (!list.IsSequence() || (required && list.size() == 0)) {
    f.Fail(key, ": must be a list of {world: W.yaml, path: P.csv}");
  }
  const fs::path dir = fs::path(f.file()).parent_path();
  std::set<std::string> seen;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Fields c(list[i], f.file(), key + "[" + std::to_string(i) + "]", {"world", "path"});
    TuneCourse course;
    course.world = ResolveSpecPath(c.RequiredString("world"), dir);
    course.path_file = ResolveSpecPath(c.RequiredString("path"), dir);
    try {
      sim::LoadWorldSpec(course.world);
      for (const Eigen::Vector3d& p : ReadPathCsv(course.path_file)) {
        course.path.push_back(p.head<2>());
      }
      if (course.path.size() < 2) {
        throw core::InputError(course.path_file + ": a path needs at least 2 points");
      }
    } catch (const core::InputError& e) {
      c.Fail("", std::string(": ") + e.what());
    }
    course.name =
        fs::path(course.world).stem().string() + "-" + fs::path(course.path_file).stem().string();
    if (!seen.insert(course.name).second) c.Fail("", ": " + course.name + " is listed twice");
    courses.push_back(std::move(course));
  }
  return courses;
}

std::vector<TuneBound> ReadBounds(const Fields& f, const std::vector<core::ParamDoc>& docs,
                                  const std::string& tracker) {
  if (!f.Has("params")) f.Fail("", ": no params: give params: {KEY: {min: A, max: B}, ...}");
  const YAML::Node map = f.Child("params");
  if (!map.IsMap() || map.size() == 0) {
    f.Fail("params", ": must map tracker keys to {min: A, max: B}");
  }
  std::vector<std::string> keys;
  for (const auto& item : map) keys.push_back(item.first.as<std::string>());
  const Fields params(map, f.file(), "params", keys);
  std::vector<TuneBound> bounds;
  for (const std::string& key : keys) {
    const core::ParamDoc& doc = TrackerKeyDoc(params, key, docs, tracker);
    if (doc.type == core::ParamType::kChoice || doc.type == core::ParamType::kSwitch) {
      params.Fail(key, ": a choice or a switch cannot be searched; give it under fixed:");
    }
    const Fields b(params.Child(key), f.file(), "params." + key, {"min", "max"});
    TuneBound bound{key, b.RequiredNumber("min", doc.range), b.RequiredNumber("max", doc.range)};
    if (!(bound.upper > bound.lower)) b.Fail("max", ": must be above min (an empty range)");
    bounds.push_back(bound);
  }
  return bounds;
}

ParamOverrides ReadFixed(const Fields& f, const std::vector<core::ParamDoc>& docs,
                         const std::string& tracker, const std::vector<TuneBound>& bounds) {
  ParamOverrides fixed;
  if (!f.Has("fixed")) return fixed;
  const YAML::Node map = f.Child("fixed");
  if (!map.IsMap()) f.Fail("fixed", ": must map tracker keys to values");
  std::vector<std::string> keys;
  for (const auto& item : map) keys.push_back(item.first.as<std::string>());
  const Fields given(map, f.file(), "fixed", keys);
  for (const std::string& key : keys) {
    const core::ParamDoc& doc = TrackerKeyDoc(given, key, docs, tracker);
    for (const TuneBound& b : bounds) {
      if (b.key == key) given.Fail(key, ": is searched under params: as well; give it once");
    }
    const double v = TrackerKeyValue(given, key, doc);
    fixed.emplace_back(key, v);
  }
  return fixed;
}

TuneObjective ReadObjective(const Fields& f) {
  TuneObjective o;
  if (!f.Has("objective")) return o;
  const Fields w(f.Child("objective"), f.file(), "objective",
                 {"rms", "max", "time", "energy", "unfinished"});
  const core::Range weight = core::Range::NonNegative();
  o.rms = w.Number("rms", o.rms, weight);
  o.max = w.Number("max", o.max, weight);
  o.time = w.Number("time", o.time, weight);
  o.energy = w.Number("energy", o.energy, weight);
  o.unfinished = w.Number("unfinished", o.unfinished, weight);
  if (o.rms + o.max + o.time + o.energy == 0.0) {
    w.Fail("", ": every weight is 0: give rms, max, time or energy a weight");
  }
  return o;
}

nlopt_algorithm AlgorithmOf(const std::string& name) {
  if (name == "sbplx") return NLOPT_LN_SBPLX;
  if (name == "bobyqa") return NLOPT_LN_BOBYQA;
  if (name == "crs2") return NLOPT_GN_CRS2_LM;
  return NLOPT_LN_NELDERMEAD;
}

std::string StopReason(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS:
      return "converged";
    case NLOPT_STOPVAL_REACHED:
      return "objective reached its target";
    case NLOPT_FTOL_REACHED:
      return "objective stopped improving (ftol)";
    case NLOPT_XTOL_REACHED:
      return "parameters stopped moving (xtol)";
    case NLOPT_MAXEVAL_REACHED:
      return "evaluations used up";
    case NLOPT_FORCED_STOP:
      return "interrupted";
    default:
      return std::string("NLopt stopped: code ") + std::to_string(static_cast<int>(r));
  }
}

// The searched values of x (unit cube coordinates) with the fixed ones.
ParamOverrides ParamsAt(const TuneSpec& spec, const std::vector<double>& x) {
  ParamOverrides p = spec.fixed;
  for (std::size_t i = 0; i < spec.bounds.size(); ++i) p.emplace_back(spec.bounds[i].key, x[i]);
  return p;
}

// Every course under `params`, on the pool; summaries in the courses' order.
std::vector<TrackingSummary> Score(const TuneSpec& spec, const std::vector<TuneCourse>& courses,
                                   const ParamOverrides& params, core::ThreadPool& pool) {
  std::vector<TrackingSummary> out(courses.size());
  core::ParallelFor(&pool, static_cast<int>(courses.size()), [&](int k) {
    const auto i = static_cast<std::size_t>(k);
    out[i] = RunTracking(CourseTrackingSpec(spec, courses[i], params));
  });
  return out;
}

struct Search {
  const TuneSpec& spec;
  core::ThreadPool& pool;
  const TuneProgress& progress;
  std::stop_token stop;
  nlopt_opt opt = nullptr;
  TuneResult& result;
};

double Objective(unsigned n, const double* u, double* /*grad*/, void* data) {
  Search& s = *static_cast<Search*>(data);
  TuneEvaluation e;
  e.index = static_cast<int>(s.result.history.size());
  for (unsigned i = 0; i < n; ++i) {
    const TuneBound& b = s.spec.bounds[i];
    e.x.push_back(b.lower + std::clamp(u[i], 0.0, 1.0) * (b.upper - b.lower));
  }
  // The defaults were scored already (evaluation 0): a start on them is not driven twice.
  const TuneEvaluation& defaults = s.result.history.front();
  e.courses = e.x == defaults.x ? defaults.courses
                                : Score(s.spec, s.spec.training, ParamsAt(s.spec, e.x), s.pool);
  e.objective = s.spec.objective.Cost(e.courses);
  s.result.history.push_back(e);
  if (e.objective < s.result.history[s.result.best].objective)
    s.result.best = s.result.history.size() - 1;
  if (s.progress) s.progress(e, s.result.history[s.result.best]);
  if (s.stop.stop_requested()) {
    s.result.interrupted = true;
    nlopt_force_stop(s.opt);
  }
  return e.objective;
}

}  // namespace

double TuneObjective::Cost(const TrackingSummary& s) const {
  return rms * s.cross_track_rms_m + max * s.cross_track_max_m + time * s.time_s +
         energy * s.energy_j / 1000.0 + (s.status == "arrived" ? 0.0 : unfinished);
}

double TuneObjective::Cost(const std::vector<TrackingSummary>& courses) const {
  double total = 0.0;
  for (const TrackingSummary& s : courses) total += Cost(s);
  return total;
}

const std::vector<std::string>& TuneAlgorithms() {
  static const std::vector<std::string> names = {"neldermead", "sbplx", "bobyqa", "crs2"};
  return names;
}

static TuneSpec LoadTuneSpecUnguarded(const std::string& file) {
  const YAML::Node root = sim::detail::LoadYamlFile(file);
  const Fields f(root, file, "tune", kKeys);
  TuneSpec spec;
  spec.file = file;
  spec.name = f.String("name", fs::path(file).stem().string());
  spec.tracker = f.String("tracker", spec.tracker);
  std::vector<std::string> names;
  const TrackerEntry* entry = nullptr;
  for (const TrackerEntry* t : Trackers()) {
    if (t->name == spec.tracker) entry = t;
    names.push_back(t->name);
  }
  if (entry == nullptr) {
    f.Fail("tracker", " = '" + spec.tracker + "': unknown tracker" +
                          core::DidYouMeanSuffix(spec.tracker, names));
  }
  const std::vector<core::ParamDoc> docs = entry->docs();
  spec.bounds = ReadBounds(f, docs, spec.tracker);
  spec.fixed = ReadFixed(f, docs, spec.tracker, spec.bounds);
  spec.objective = ReadObjective(f);
  spec.algorithm = f.String("algorithm", spec.algorithm);
  const std::vector<std::string>& algorithms = TuneAlgorithms();
  if (std::find(algorithms.begin(), algorithms.end(), spec.algorithm) == algorithms.end()) {
    f.Fail("algorithm", " = '" + spec.algorithm + "': unknown" +
                            core::DidYouMeanSuffix(spec.algorithm, algorithms) +
                            " (neldermead, sbplx, bobyqa or crs2)");
  }
  spec.evaluations = f.Integer("evaluations", spec.evaluations, core::Range::Closed(1, 100000));
  if (spec.algorithm == "bobyqa" && spec.evaluations < static_cast<int>(spec.bounds.size()) + 3) {
    f.Fail("evaluations",
           ": bobyqa needs at least params + 3 (" + std::to_string(spec.bounds.size() + 3) + ")");
  }
  spec.tolerance = f.Number("tolerance", spec.tolerance, core::Range::Closed(0.0, 0.5));
  spec.seed = static_cast<std::uint64_t>(f.Integer("seed", 1, core::Range::AtLeast(0)));
  spec.rate = f.Number("rate", spec.rate, core::Range::Positive());
  spec.timeout = f.Number("timeout", spec.timeout, core::Range::Positive());
  spec.training = ReadCourses(f, "training", true);
  spec.held_out = ReadCourses(f, "held_out", false);
  // The defaults and the bounds' corners must make a tracker (rules between keys).
  for (const bool upper : {false, true}) {
    ParamOverrides corner = spec.fixed;
    for (const TuneBound& b : spec.bounds) corner.emplace_back(b.key, upper ? b.upper : b.lower);
    try {
      ValidateTrackingSpec(CourseTrackingSpec(spec, spec.training.front(), corner));
    } catch (const core::InputError& e) {
      f.Fail("params", std::string(": at the bounds' ") + (upper ? "upper" : "lower") +
                           " corner: " + e.what());
    }
  }
  return spec;
}

TuneSpec LoadTuneSpec(const std::string& file) {
  return sim::detail::ReadingYaml(file, [&] { return LoadTuneSpecUnguarded(file); });
}

TrackingSpec CourseTrackingSpec(const TuneSpec& spec, const TuneCourse& course,
                                const ParamOverrides& params) {
  TrackingSpec t;
  t.world = course.world;
  t.path_file = course.path_file;
  t.path = course.path;
  t.tracker = spec.tracker;
  t.params = params;
  t.rate = spec.rate;
  t.timeout = spec.timeout;
  return t;
}

TuneResult Tune(const TuneSpec& spec, int jobs, const TuneProgress& progress,
                std::stop_token stop) {
  core::ThreadPool pool(jobs);
  TuneResult result;
  const TrackerEntry& entry = FindTracker(spec.tracker);
  const ParamValues defaults = entry.resolve(spec.fixed);
  const auto value_of = [&](const std::string& key) {
    for (const auto& [k, v] : defaults) {
      if (k == key) return v;
    }
    return 0.0;
  };
  result.default_params = spec.fixed;
  std::vector<double> start;  // unit cube coordinates of the defaults, clamped
  for (const TuneBound& b : spec.bounds) {
    result.default_params.emplace_back(b.key, value_of(b.key));
    start.push_back(std::clamp((value_of(b.key) - b.lower) / (b.upper - b.lower), 0.0, 1.0));
  }
  // Evaluation 0: the defaults, a candidate like the optimiser's points (some optimisers, BOBYQA
  // among them, start away from a point on a bound, so never try it).
  TuneEvaluation zero;
  for (std::size_t i = spec.fixed.size(); i < result.default_params.size(); ++i) {
    zero.x.push_back(result.default_params[i].second);
  }
  zero.courses = Score(spec, spec.training, result.default_params, pool);
  zero.objective = spec.objective.Cost(zero.courses);
  result.default_training = zero.courses;
  result.history.push_back(zero);
  if (progress) progress(zero, zero);
  result.default_held_out = Score(spec, spec.held_out, result.default_params, pool);

  const auto n = static_cast<unsigned>(spec.bounds.size());
  nlopt_opt opt = nlopt_create(AlgorithmOf(spec.algorithm), n);
  const std::vector<double> lower(n, 0.0), upper(n, 1.0), step(n, 0.25);
  nlopt_set_lower_bounds(opt, lower.data());
  nlopt_set_upper_bounds(opt, upper.data());
  nlopt_set_initial_step(opt, step.data());
  nlopt_set_maxeval(opt, spec.evaluations);
  nlopt_set_xtol_abs1(opt, spec.tolerance);  // 0: no such stop
  nlopt_srand(static_cast<unsigned long>(spec.seed));
  Search search{spec, pool, progress, stop, opt, result};
  nlopt_set_min_objective(opt, &Objective, &search);
  std::vector<double> u = start;
  double best = 0.0;
  const nlopt_result r = nlopt_optimize(opt, u.data(), &best);
  nlopt_destroy(opt);
  if (r < 0 && r != NLOPT_FORCED_STOP) {
    throw core::Error("tune: NLopt failed (" + StopReason(r) + ")");
  }
  result.stop_reason = result.interrupted ? "interrupted" : StopReason(r);
  result.best_params = ParamsAt(spec, result.history[result.best].x);
  if (!result.interrupted) {
    result.best_held_out = Score(spec, spec.held_out, result.best_params, pool);
  }
  return result;
}

}  // namespace autoscan::trial
