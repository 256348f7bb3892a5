// The planner's and the tracker's parameters, each declared once: key, unit, valid range,
// meaning and the source of its default. Validate(), the trial's `--param planner.*` and
// `--param tracker.*` keys, the flags of `autoscan cloud`, --help and docs/parameters.md are
// made from these tables. "Paper" is Huang et al., "Autonomous Outdoor Scanning via Online
// Topological and Geometric Path Optimization" (T-ITS 2020); docs/planner.md explains every
// departure from it.

#include "autoscan/core/params.h"
#include "autoscan/planner/planner_error.h"
#include "autoscan/planner/scan_planner.h"
#include "autoscan/planner/stanley.h"
#include "autoscan/planner/tracker.h"

namespace autoscan::planner {
namespace {

using core::Range;

// A params struct's Validate(): the table's checks, thrown as the planner's own input error.
template <class P>
void ValidateAsPlannerInput(const core::ParamTable<P>& table, const P& params) {
  try {
    table.Validate(params);
  } catch (const core::InputError& e) {
    throw PlannerInputError(e.what());
  }
}

}  // namespace

const core::ParamTable<MapParams>& MapParamTable() {
  static const auto table =
      core::ParamTable<MapParams>().Add("voxel", &MapParams::voxel, "m", Range::Positive(),
                                        "scan map voxel: one point kept per voxel",
                                        "paper Sec. IV (points, not a grid); DESIGN: 0.05-0.1 m");
  return table;
}

const core::ParamTable<GroundParams>& GroundParamTable() {
  static const auto table =
      core::ParamTable<GroundParams>()
          .Add("cell", &GroundParams::cell, "m", Range::Positive(), "ground split grid cell",
               "ours: replaces the paper's GP-INSAC (Sec. V), docs/planner.md#ground-split")
          .Add("max-slope", &GroundParams::max_slope_deg, "deg", Range::OpenClosed(0, 89),
               "steepest ground slope the envelope follows", "ours: docs/planner.md#ground-split")
          .Add("window", &GroundParams::window, "m", Range::Positive(), "envelope radius",
               "ours: docs/planner.md#ground-split")
          .Add("wide-window", &GroundParams::wide_window, "m", Range::NonNegative(),
               "coarse envelope reach against roofs wider than 2 x window (0: off)",
               "ours: docs/planner.md#ground-split")
          .Add("tolerance", &GroundParams::tolerance, "m", Range::Positive(),
               "height above the envelope still ground", "ours: docs/planner.md#ground-split")
          .Add("column-cell", &GroundParams::column_cell, "m", Range::NonNegative(),
               "a ground point with returns in its column of this width is obstacle (0: off)",
               "ours: docs/planner.md#ground-split")
          .Add("column-height", &GroundParams::column_height, "m", Range::Positive(),
               "... returns between this and 1 m above it", "ours: docs/planner.md#ground-split")
          .Add("step-radius", &GroundParams::step_radius, "m", Range::Positive(),
               "ground within this of a cell's centre (cells of half this) is fitted with a "
               "plane; a spread of residuals over the robot's max_step there is a step (an "
               "obstacle)",
               "ours: docs/planner.md#steps-and-drop-offs")
          .Add("drop-reach", &GroundParams::drop_reach, "m", Range::Positive(),
               "ground lower than the robot could drive to within this of a point puts the point "
               "on a drop's rim (an obstacle)",
               "ours: a 2 m drop's lower ground is seen within 6 m of its rim from 2 m back "
               "(docs/planner.md#steps-and-drop-offs)");
  return table;
}

const core::ParamTable<VisibilityParams>& VisibilityParamTable() {
  static const auto table =
      core::ParamTable<VisibilityParams>()
          .AddChoice("visibility", &VisibilityParams::method, {"ghpr", "ghpr-exp", "depth", "rays"},
                     "how theta decides what a viewpoint sees: the paper's GHPR, GHPR with the "
                     "exponential kernel, a spherical depth buffer, rays through voxels",
                     "paper Sec. IV-A: GHPR; ours: depth, measured, docs/planner.md#observability")
          .Add("ghpr-alpha", &VisibilityParams::alpha, "", Range::Above(1),
               "GHPR kernel scale: gamma = alpha x the farthest point's distance",
               "paper Eq. (5) uses 1e4; ours 300: measured, docs/planner.md#observability")
          .Add("ghpr-exponent", &VisibilityParams::exponent, "", Range::Open(-1, 0),
               "ghpr-exp's kernel exponent: h(d) = R (d / R)^exponent",
               "Katz and Tal 2015, Sec. 4; ours: measured, docs/planner.md#observability")
          .Add("ghpr-voxel", &VisibilityParams::voxel, "m", Range::NonNegative(),
               "GHPR hull over one point per voxel (0: every point)",
               "ours: docs/planner.md#observability")
          .Add("visibility-voxel", &VisibilityParams::surface_voxel, "m", Range::NonNegative(),
               "depth and rays: one point per voxel, splats and occupied voxels of this size",
               "ours: docs/planner.md#observability")
          .Add("visibility-pixel", &VisibilityParams::pixel_deg, "deg", Range::Open(0, 10),
               "depth: the spherical buffer's pixel", "ours: docs/planner.md#observability")
          .Add("visibility-tolerance", &VisibilityParams::tolerance, "m", Range::Positive(),
               "depth and rays: hidden only behind something nearer by more than this",
               "ours: docs/planner.md#observability");
  return table;
}

const core::ParamTable<GuidanceParams>& GuidanceParamTable() {
  static const auto table =
      core::ParamTable<GuidanceParams>()
          .Add("sigma", &GuidanceParams::sigma, "m", Range::Positive(),
               "Eq. (2) scale and the planning radius", "paper Sec. VI: 12 m")
          .Add("omega", &GuidanceParams::omega, "", Range::Closed(0, 1),
               "Eq. (4) weight of phi_d against phi_m", "paper Sec. IV-A: 0.5")
          .Add("lambda", &GuidanceParams::lambda, "", Range::Closed(0, 1),
               "Eq. (6) weight of phi against rho~", "paper Sec. IV-A: 0.7")
          .Add("smoothing-sigma", &GuidanceParams::smoothing_sigma, "m", Range::Positive(),
               "Gaussian kernel g of the smoothed observability rho~",
               "ours: the paper gives none, docs/planner.md#observability")
          .Nest(&GuidanceParams::visibility, VisibilityParamTable(), "")
          .Add("phi-d", &GuidanceParams::distance_term, "", Range::Closed(0, 1),
               "Eq. (4) with the distance term phi_d (1) or without it (0: phi = phi_m, the "
               "paper's ablation)",
               "paper Sec. VI, ablation study")
          .Add("phi-m", &GuidanceParams::medial_term, "", Range::Closed(0, 1),
               "Eq. (4) with the medial term phi_m (1) or without it (0: phi = phi_d, the "
               "paper's ablation; OA sites are still told by phi_m)",
               "paper Sec. VI, ablation study")
          .Rule([](const GuidanceParams& p) { return p.distance_term || p.medial_term; }, "phi-d",
                "1 (Eq. 4 needs one of its terms) as 0 is", "phi-m");
  return table;
}

const core::ParamTable<SiteParams>& SiteParamTable() {
  static const auto table =
      core::ParamTable<SiteParams>()
          .Add("nms-radius", &SiteParams::nms_radius, "m", Range::Positive(),
               "r_n: non-maximum suppression radius of the visit sites (Eq. 7)",
               "paper Sec. VI: 6 m (5 m in Sec. IV)")
          .Add("site-graph-k", &SiteParams::graph_k, "", Range::AtLeast(1),
               "neighbours in the kNN site graph", "paper Sec. IV-A: k = 8")
          .Add("min-tau", &SiteParams::min_tau, "", Range::Closed(0, 1),
               "sites whose tau falls below are dropped", "paper Sec. IV-B: 0.3")
          .Add("open-area-phi-m", &SiteParams::open_area_phi_m, "", Range::Closed(0, 1),
               "a site is open-area (OA) when phi_m is above (or rho~ = 1)",
               "paper Sec. IV-B: 0.8");
  return table;
}

const core::ParamTable<GeodesicParams>& GeodesicParamTable() {
  static const auto table =
      core::ParamTable<GeodesicParams>()
          .Add("path-graph-k", &GeodesicParams::k, "", Range::AtLeast(1),
               "neighbours per ground point in the path graph",
               "paper Sec. V: a kNN graph of ground points; ours k = 8")
          .Add("max-edge", &GeodesicParams::max_edge, "m", Range::Positive(),
               "longest path graph edge: no jumps over unscanned gaps",
               "ours: docs/planner.md#geodesic-path")
          .Add("clearance", &GeodesicParams::clearance, "m", Range::Positive(),
               "least distance of a path from obstacle points", "paper Sec. V: 1 m");
  return table;
}

const core::ParamTable<TourParams>& TourParamTable() {
  static const auto table =
      core::ParamTable<TourParams>()
          .Add("exact-max-nodes", &TourParams::exact_max_nodes, "", Range::Closed(0, 20),
               "Held-Karp (exact) up to this many TSP nodes, O(2^n n^2) (0: the heuristic always)",
               "ours: the paper's sites are usually < 10 (Sec. V)")
          .Add("max-passes", &TourParams::max_passes, "", Range::AtLeast(1),
               "improvement passes of the heuristic beyond that", "ours: docs/planner.md#tour")
          .Add("time-limit", &TourParams::time_limit_s, "s", Range::Positive(),
               "safety cap on the heuristic: a tour it stops depends on the machine's speed "
               "(counted in "
               "metrics.json compute.time_capped_plans, with a warning)",
               "ours: the paper's TSP takes about 0.1 s (Sec. V)");
  return table;
}

const core::ParamTable<FractalParams>& FractalParamTable() {
  static const auto table =
      core::ParamTable<FractalParams>()
          .Add("radius", &FractalParams::radius, "m", Range::Positive(),
               "half-width of the neighbourhood whose box-counting dimension is taken",
               "ours: docs/planner.md#scan-quality")
          .Add("finest-box", &FractalParams::finest_box, "m", Range::Positive(),
               "smallest box edge eps_0 (levels eps_0 x 2^k)", "paper Sec. V-A: 0.1 m")
          .Rule([](const FractalParams& p) { return p.radius >= p.finest_box; }, "radius",
                ">=", "finest-box");
  return table;
}

const core::ParamTable<RefineParams>& RefineParamTable() {
  static const auto table =
      core::ParamTable<RefineParams>()
          .Add("pull", &RefineParams::pull, "m", Range::NonNegative(),
               "d_c: how far a path sample moves toward an under-scanned point",
               "paper Sec. V-B: 1.5 m")
          .Add("removal-radius", &RefineParams::removal_radius, "m", Range::NonNegative(),
               "r_c: path samples this close to a used one are removed",
               "ours: the paper leaves r_c open; 2 m keeps control points apart")
          .Add("sample-step", &RefineParams::sample_step, "m", Range::Positive(),
               "spacing of the path samples and of the output curve",
               "ours: docs/planner.md#refinement")
          .Add("control-step", &RefineParams::control_step, "m", Range::Positive(),
               "spacing of the B-spline's control points kept from the path (pulled ones besides)",
               "ours: measured, docs/planner.md#refinement")
          .Add("max-dimension", &RefineParams::max_dimension, "", Range::Positive(),
               "points below this box-counting dimension are under-scanned",
               "paper Sec. V-A: a well-scanned surface has dimension 2")
          .Add("search-radius", &RefineParams::search_radius, "m", Range::Positive(),
               "under-scanned points farther than this from the path are ignored",
               "ours: docs/planner.md#refinement")
          .Add("clearance", &RefineParams::clearance, "m", Range::NonNegative(),
               "the refined curve keeps this far from obstacle points",
               "paper Sec. V: 1 m, as the path")
          .Add("ground-reach", &RefineParams::ground_reach, "m", Range::Positive(),
               "... and this close to some ground point", "ours: docs/planner.md#refinement");
  return table;
}

const core::ParamTable<FrontierParams>& FrontierParamTable() {
  static const auto table =
      core::ParamTable<FrontierParams>()
          .Add("frontier-cell", &FrontierParams::cell, "m", Range::Positive(),
               "cell of the scanned-ground grid", "ours: docs/planner.md#frontier-reward")
          .Add("reward-radius", &FrontierParams::reward_radius, "m", Range::Positive(),
               "frontier cells this close to a site are its reward",
               "ours: r_n, docs/planner.md#frontier-reward")
          .Add("min-frontier", &FrontierParams::min_cells, "", Range::NonNegative(),
               "sites with fewer frontier cells retire (0: off, the paper's rule alone)",
               "ours: docs/planner.md#frontier-reward")
          .Add("dismiss-radius", &FrontierParams::dismiss_radius, "m", Range::NonNegative(),
               "frontier this close to a reached site no longer counts",
               "ours: docs/planner.md#frontier-reward")
          .Add("frontier-clearance", &FrontierParams::min_clearance, "m", Range::NonNegative(),
               "nor frontier whose ground cell is closer than this to an obstacle",
               "ours: docs/planner.md#frontier-reward")
          .Add("frontier-overhead", &FrontierParams::overhead, "m", Range::NonNegative(),
               "obstacle returns higher than this above the ground around them leave their cell "
               "unknown: ground under a crown stays frontier until seen (0: every return "
               "marks its cell)",
               "ours: docs/planner.md#frontier-reward")
          .Add("frontier-range", &FrontierParams::range, "m", Range::NonNegative(),
               "a map point marks its frontier cell only once a return of it came from within "
               "this distance of the sensor (0: from any distance)",
               "ours: off; at 30 m (metrics.coverage-range's) the suite misses about as many "
               "cells over 13 seeds, elsewhere; docs/planner.md#frontier-reward");
  return table;
}

const core::ParamTable<PlannerParams>& PlannerParamTable() {
  static const auto table =
      core::ParamTable<PlannerParams>()
          .Nest(&PlannerParams::map, MapParamTable(), "map-")
          .Add("split-voxel", &PlannerParams::split_voxel, "m", Range::NonNegative(),
               "the envelope's ground split runs on one map voxel per voxel of this size (the "
               "first seen) and the others take its split; steps and drops stay voxel by voxel "
               "(0: every map voxel)",
               "ours: docs/planner.md#ground-split")
          .Add("planning-voxel", &PlannerParams::planning_voxel, "m", Range::Positive(),
               "ground points of the field and the path graph, one per voxel",
               "ours: docs/planner.md#planning-area")
          .Add("obstacle-voxel", &PlannerParams::obstacle_voxel, "m", Range::Positive(),
               "obstacle points for phi_m, occlusion and clearance, one per voxel",
               "ours: docs/planner.md#planning-area")
          .Add("graph-voxel", &PlannerParams::graph_voxel, "m", Range::Positive(),
               "ground points of the path graph over the whole map, one per voxel",
               "ours: docs/planner.md#geodesic-path")
          .Add("quality-voxel", &PlannerParams::quality_voxel, "m", Range::Positive(),
               "one box-counting query per voxel along the path",
               "ours: docs/planner.md#scan-quality")
          .Add("blind-radius", &PlannerParams::blind_radius, "m", Range::NonNegative(),
               "ground around the robot the LiDAR cannot see, taken as drivable",
               "ours: the Pandar40P's lowest beam (-25 deg) meets the ground about 2.5 m out")
          .Add("give-up-after", &PlannerParams::give_up_after, "", Range::AtLeast(1),
               "plans in a row with no site reachable, after which those sites are given up "
               "(blacklisted) and the run can end",
               "ours: a site beyond a drop's rim or a step stays unreachable; 5 plans leave the "
               "supervisor's back-offs time to find a way")
          .Add("support-radius", &PlannerParams::support_radius, "m", Range::NonNegative(),
               "a path graph node needs scanned ground all around it out to this, on cells of half "
               "of it (no wheel over ground never seen: a drop's rim whose foot is hidden)",
               "ours: keeps a node at least half of it, the Husky's half length of 0.49 m, from "
               "unseen ground (docs/planner.md#steps-and-drop-offs)")
          .Nest(&PlannerParams::ground, GroundParamTable(), "ground-")
          .Nest(&PlannerParams::guidance, GuidanceParamTable(), "")
          .Nest(&PlannerParams::sites, SiteParamTable(), "")
          .Nest(&PlannerParams::geodesic, GeodesicParamTable(), "")
          .Nest(&PlannerParams::tour, TourParamTable(), "tour-")
          .Nest(&PlannerParams::fractal, FractalParamTable(), "fractal-")
          .Nest(&PlannerParams::refine, RefineParamTable(), "refine-")
          .Nest(&PlannerParams::frontier, FrontierParamTable(), "")
          .Add("refine", &PlannerParams::refine_path, "", Range::Closed(0, 1),
               "B-spline refinement of the path on (1) or off (0, the paper's w/o refinement)",
               "paper Sec. V-B")
          .Add("smooth-paths", &PlannerParams::smooth_paths, "", Range::Closed(0, 1),
               "the geodesic's corners cut where the straight line is drivable and the path "
               "rounded by the B-spline where nothing pulls it (1), or the graph's polyline as "
               "found, reshaped only where the refinement pulls it (0, the paper's paths)",
               "ours: docs/planner.md#refinement")
          .Add("history-k", &PlannerParams::history_k, "", Range::NonNegative(),
               "past viewpoints of the observability rho (k)", "paper Sec. IV-A: k = 2")
          .Add("history-spacing", &PlannerParams::history_spacing, "s", Range::Positive(),
               "time between those viewpoints", "paper Sec. V: 8 s")
          .Add("reach-radius", &PlannerParams::reach_radius, "m", Range::Positive(),
               "a site this close to the robot is visited", "ours: docs/planner.md#sites")
          .Add("tau-floor", &PlannerParams::tau_floor, "", Range::OpenClosed(0, 1),
               "TSP leg cost d / max(tau-floor, tau)",
               "ours: the paper's Eq. (8) reads d / (1 - tau), docs/planner.md#tour");
  return table;
}

const core::ParamTable<TrackerParams>& TrackerParamTable() {
  static const auto table =
      core::ParamTable<TrackerParams>()
          .Add("speed", &TrackerParams::speed, "m/s", Range::Positive(), "desired forward speed",
               "Clearpath Husky datasheet: top speed 1.0 m/s")
          .Add("lookahead-time", &TrackerParams::lookahead_time, "s", Range::Positive(),
               "lookahead = speed x this",
               "nav2 Regulated Pure Pursuit (lookahead_time 1.5 s); "
               "ours 1.2 s, docs/tracker.md")
          .Add("min-lookahead", &TrackerParams::min_lookahead, "m", Range::Positive(),
               "shortest lookahead", "nav2 RPP (min_lookahead_dist 0.3 m); ours, docs/tracker.md")
          .Add("max-lookahead", &TrackerParams::max_lookahead, "m", Range::Positive(),
               "longest lookahead", "nav2 RPP (max_lookahead_dist 0.9 m); ours, docs/tracker.md")
          .Add("slow-radius", &TrackerParams::slow_radius, "m", Range::Positive(),
               "curves tighter than this radius scale the speed by r / slow-radius",
               "nav2 RPP (regulated_linear_scaling_min_radius 0.9 m); ours, docs/tracker.md")
          .Add("min-speed", &TrackerParams::min_speed, "m/s", Range::Positive(),
               "floor of the regulated speed (until the goal)",
               "nav2 RPP (regulated_linear_scaling_min_speed 0.25 m/s); ours")
          .Add("approach", &TrackerParams::approach_distance, "m", Range::Positive(),
               "within this of the goal the speed falls in proportion",
               "nav2 RPP (approach_velocity_scaling_dist); ours")
          .Add("goal-tolerance", &TrackerParams::goal_tolerance, "m", Range::Positive(),
               "arrived within this of the path's end", "ours: docs/tracker.md")
          .Add("rotate-angle", &TrackerParams::rotate_angle, "rad", Range::Positive(),
               "turn in place when the path heads more than this away",
               "nav2 RPP (rotate_to_heading_min_angle 0.785 rad)")
          .Add("rotate-speed", &TrackerParams::rotate_speed, "rad/s", Range::Positive(),
               "yaw rate of that rotation", "nav2 RPP (rotate_to_heading_angular_vel 1.8); ours")
          .Add("rotate-clearance", &TrackerParams::rotate_clearance, "m", Range::NonNegative(),
               "turning in place this near an obstacle ahead or behind, also move away from it",
               "ours: skid steer slides while it turns, docs/tracker.md")
          .Add("escape-speed", &TrackerParams::escape_speed, "m/s", Range::NonNegative(),
               "speed of that move", "ours: docs/tracker.md")
          .Add("rotate-hold-after", &TrackerParams::rotate_hold_after, "s", Range::NonNegative(),
               "turning in place, the robot is held where it is this long after the turn began "
               "...",
               "ours: a robot driving at 1 m/s has braked by then (3 m/s^2), docs/tracker.md")
          .Add("rotate-hold-gain", &TrackerParams::rotate_hold_gain, "1/s", Range::NonNegative(),
               "... with a forward speed of this per metre it is behind that point (ahead: "
               "backwards; 0: not held) ...",
               "ours: skid steer walks along its heading while it turns on a slope, "
               "docs/tracker.md")
          .Add("rotate-hold-speed", &TrackerParams::rotate_hold_speed, "m/s", Range::NonNegative(),
               "... at most this", "ours: above the 0.33 m/s walk measured")
          .Add("max-yaw-rate", &TrackerParams::max_yaw_rate, "rad/s", Range::Positive(),
               "largest commanded yaw rate", "ours, below husky_control's 2.0 rad/s")
          .Add("collision-time", &TrackerParams::collision_time, "s", Range::NonNegative(),
               "forward check: the arc driven in this time ...",
               "nav2 RPP (max_allowed_time_to_collision 1.0 s)")
          .Add("collision-radius", &TrackerParams::collision_radius, "m", Range::NonNegative(),
               "... must keep this far from obstacle points",
               "ours: half the Husky's width (0.67 m over the wheels) less a margin")
          .Rule([](const TrackerParams& p) { return p.min_lookahead <= p.max_lookahead; },
                "min-lookahead", "<=", "max-lookahead");
  return table;
}

const core::ParamTable<StanleyParams>& StanleyParamTable() {
  static const auto table =
      core::ParamTable<StanleyParams>()
          .Add("gain", &StanleyParams::gain, "1/s", Range::Positive(),
               "k: the steering term atan(k e / (softening + v)) for a cross-track error e",
               "Thrun et al. 2006 (Stanley), Sec. 9.2; ours: 1 with heading-gain 4, the best of a "
               "3 x 3 scan over worlds/paths, docs/tracker.md#stanley")
          .Add("softening", &StanleyParams::softening, "m/s", Range::Positive(),
               "k_soft: keeps that term finite at low speed",
               "Hoffmann et al. 2007 (softening constant); ours: 0.5")
          .Add("heading-gain", &StanleyParams::heading_gain, "1/s", Range::Positive(),
               "k_h: yaw rate per radian of the steering angle, beside v x the path's curvature",
               "ours: the skid-steer form of the law, docs/tracker.md#stanley")
          .Nest(&StanleyParams::regulation, TrackerParamTable(), "",
                {"lookahead-time", "min-lookahead", "max-lookahead"});
  return table;
}

void MapParams::Validate() const { ValidateAsPlannerInput(MapParamTable(), *this); }
void StanleyParams::Validate() const { ValidateAsPlannerInput(StanleyParamTable(), *this); }
void GroundParams::Validate() const { ValidateAsPlannerInput(GroundParamTable(), *this); }
void VisibilityParams::Validate() const { ValidateAsPlannerInput(VisibilityParamTable(), *this); }
void GuidanceParams::Validate() const { ValidateAsPlannerInput(GuidanceParamTable(), *this); }
void SiteParams::Validate() const { ValidateAsPlannerInput(SiteParamTable(), *this); }
void GeodesicParams::Validate() const {
  ValidateAsPlannerInput(GeodesicParamTable(), *this);
  if (!(max_step > 0.0f) || !(max_slope_deg > 0.0f && max_slope_deg < 89.0f)) {
    throw PlannerInputError(
        "geodesic: the robot's max_step must be > 0 and max_slope_deg in (0, "
        "89), not " +
        std::to_string(max_step) + " and " + std::to_string(max_slope_deg));
  }
}
void TourParams::Validate() const { ValidateAsPlannerInput(TourParamTable(), *this); }
void FractalParams::Validate() const { ValidateAsPlannerInput(FractalParamTable(), *this); }
void RefineParams::Validate() const { ValidateAsPlannerInput(RefineParamTable(), *this); }
void FrontierParams::Validate() const { ValidateAsPlannerInput(FrontierParamTable(), *this); }
const core::ParamTable<RandomWalkParams>& RandomWalkParamTable() {
  static const auto table =
      core::ParamTable<RandomWalkParams>()
          .Add("radius", &RandomWalkParams::radius, "m", Range::Positive(),
               "the random walk's next goal is drawn among the ground it reaches within this "
               "geodesic distance",
               "ours: inside sigma, so that a leg ends on ground the planning area has split; "
               "docs/planner.md#baselines-and-ablations")
          .Add("min-distance", &RandomWalkParams::min_distance, "m", Range::NonNegative(),
               "... and no nearer than this (when nothing qualifies: anywhere it reaches)",
               "ours: twice the reach radius, so that every leg moves the robot")
          .Rule([](const RandomWalkParams& p) { return p.min_distance < p.radius; }, "min-distance",
                "<", "radius");
  return table;
}

namespace {

// The paper planner's table and a target rule's own keys under `prefix`.
template <class Q>
core::ParamTable<PlannerParams> PlannerTableWith(Q PlannerParams::*member,
                                                 const core::ParamTable<Q>& own,
                                                 const std::string& prefix) {
  core::ParamTable<PlannerParams> t = PlannerParamTable();
  t.Nest(member, own, prefix);
  return t;
}

}  // namespace

const core::ParamTable<PlannerParams>& RandomWalkPlannerParamTable() {
  static const auto table = PlannerTableWith(&PlannerParams::walk, RandomWalkParamTable(), "walk-");
  return table;
}

const core::ParamTable<NextBestViewParams>& NextBestViewParamTable() {
  using P = NextBestViewParams;
  static const auto table =
      core::ParamTable<P>()
          .Add("candidates", &P::candidates, "", Range::AtLeast(1),
               "candidate views per plan: the reachable path-graph nodes within nbv-radius, every "
               "k-th of them",
               "ours: docs/planner.md#baselines-and-ablations")
          .Add("radius", &P::radius, "m", Range::Positive(),
               "candidates within this geodesic distance of the robot",
               "ours: a little beyond sigma, as the paper plans within sigma")
          .Add("range", &P::range, "m", Range::Positive(), "the simulated sweep's reach",
               "ours: within metrics.coverage-range (30 m), where the LiDAR's ground returns "
               "still count")
          .Add("rays", &P::rays, "", Range::AtLeast(8), "rays of the simulated sweep, evenly",
               "ours: 2 deg apart, a cell's width at 14 m")
          .Add("cell", &P::cell, "m", Range::Positive(), "cell of the sweep's grid",
               "ours: the frontier grid's (planner.frontier-cell)")
          .Add("lambda", &P::lambda, "1/m", Range::NonNegative(),
               "gain x exp(-lambda x geodesic): how dear the way there is",
               "Bircher et al. 2016 (gain x exp(-lambda c)); ours: 0.1, a view 7 m farther must "
               "reveal twice as much")
          .Add("min-gain", &P::min_gain, "", Range::AtLeast(1),
               "the run ends when no view reveals this many unknown cells",
               "ours: 5 cells of 0.5 m; with 25 courtyard seed 1 ended at 84 % coverage (pockets "
               "behind walls left), with 5 at 99.9 %")
          .Rule([](const P& p) { return p.range >= p.cell; }, "range", ">=", "cell");
  return table;
}

const core::ParamTable<PlannerParams>& NextBestViewPlannerParamTable() {
  static const auto table = PlannerTableWith(&PlannerParams::nbv, NextBestViewParamTable(), "nbv-");
  return table;
}

const core::ParamTable<FrontierExplorerParams>& FrontierExplorerParamTable() {
  using P = FrontierExplorerParams;
  static const auto table =
      core::ParamTable<P>()
          .Add("resolution", &P::resolution, "m", Range::Positive(), "the octree's voxel",
               "ours: about the planning voxel's scale; 0.05-0.2 m indoors in OctoMap's "
               "examples, coarser outdoors (docs/planner.md#baselines-and-ablations)")
          .Add("max-range", &P::max_range, "m", Range::Positive(),
               "rays are cut here: free up to it, no end voxel beyond",
               "ours: within metrics.coverage-range (30 m)")
          .Add("every", &P::every, "", Range::AtLeast(1),
               "every k-th revolution is inserted (2 Hz at the LiDAR's 10 Hz)",
               "ours: measured in docs/results.md#baselines")
          .Add("potential-scale", &P::potential_scale, "", Range::NonNegative(),
               "cost = potential-scale x geodesic - gain-scale x size", "explore_lite: 3.0")
          .Add("gain-scale", &P::gain_scale, "", Range::NonNegative(), "... the size's weight",
               "explore_lite: 1.0")
          .Add("min-size", &P::min_size, "m", Range::NonNegative(),
               "frontier clusters smaller than this are ignored",
               "explore_lite: min_frontier_size 0.75 m")
          .Add("blacklist-radius", &P::blacklist_radius, "m", Range::NonNegative(),
               "a cluster whose centroid lies this close to a given-up goal is not chosen again",
               "ours: explore_lite blacklists the frontier it failed to reach");
  return table;
}

const core::ParamTable<PlannerParams>& FrontierPlannerParamTable() {
  static const auto table =
      PlannerTableWith(&PlannerParams::explore, FrontierExplorerParamTable(), "explore-");
  return table;
}

const core::ParamTable<FermatSpiralParams>& FermatSpiralParamTable() {
  using P = FermatSpiralParams;
  static const auto table =
      core::ParamTable<P>()
          .Add("range", &P::range, "m", Range::Positive(),
               "the LiDAR's useful range for ground coverage: spacing w = 2 x range x (1 - "
               "overlap)",
               "ours: within planner.nbv-range (20 m); the far ground rings are sparse and "
               "shadowed (docs/planner.md#fermat-spiral)")
          .Add("overlap", &P::overlap, "", Range::Closed(0.0, 0.9),
               "how much two neighbouring passes' swaths overlap",
               "ours: Wu et al. 2019 space the passes one swath apart (0); 0.3 leaves room for "
               "what trees and walls shadow")
          .Add("margin", &P::margin, "m", Range::Positive(),
               "the outermost contour's distance inside the drivable area's edge",
               "ours: the paper's path clearance (planner.clearance, 1 m) and 0.5 m more: at 1 m "
               "the tracker's forward check stopped the robot at corners")
          .Add("clearance", &P::clearance, "m", Range::Positive(),
               "the route keeps the robot's centre at least this far from undrivable ground "
               "(nearer points dropped, links rerouted; about fermat-margin where there is room)",
               "ours: half the Husky's diagonal (0.6 m)")
          .Add("leg", &P::leg, "m", Range::Positive(),
               "the route is driven in legs of this length, each leg's end one target",
               "ours: long enough that the tracker's approach slow-down (tracker.approach) is "
               "rare")
          .Rule([](const P& p) { return p.clearance <= p.margin; }, "clearance", "<=", "margin");
  return table;
}

const core::ParamTable<PlannerParams>& FermatSpiralPlannerParamTable() {
  static const auto table =
      PlannerTableWith(&PlannerParams::fermat, FermatSpiralParamTable(), "fermat-");
  return table;
}

void FermatSpiralParams::Validate() const {
  ValidateAsPlannerInput(FermatSpiralParamTable(), *this);
}
void FrontierExplorerParams::Validate() const {
  ValidateAsPlannerInput(FrontierExplorerParamTable(), *this);
}
void NextBestViewParams::Validate() const {
  ValidateAsPlannerInput(NextBestViewParamTable(), *this);
}
void RandomWalkParams::Validate() const { ValidateAsPlannerInput(RandomWalkParamTable(), *this); }
void PlannerParams::Validate() const {
  ValidateAsPlannerInput(PlannerParamTable(), *this);
  if (rule == TargetRule::kRandomWalk) ValidateAsPlannerInput(RandomWalkPlannerParamTable(), *this);
  if (rule == TargetRule::kNextBestView) {
    ValidateAsPlannerInput(NextBestViewPlannerParamTable(), *this);
  }
  if (rule == TargetRule::kFrontier) ValidateAsPlannerInput(FrontierPlannerParamTable(), *this);
  if (rule == TargetRule::kCoverageRoute) {
    ValidateAsPlannerInput(FermatSpiralPlannerParamTable(), *this);
  }
}
void TrackerParams::Validate() const { ValidateAsPlannerInput(TrackerParamTable(), *this); }

}  // namespace autoscan::planner
