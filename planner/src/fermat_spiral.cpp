#include "autoscan/planner/fermat_spiral.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "autoscan/planner/planner_error.h"
#include "clearance_map.h"
#include "offset_contours.h"

namespace autoscan::planner {
namespace {

constexpr double kSample = 0.5;  // the route's points at most this far apart [m]
// A region of two contours or more leaves this much of each contour unwalked, where the arms
// step between contours (at most a quarter of the contour) [m]: enough for a link to cross the
// contour between at a steep angle, small beside the LiDAR's reach.
constexpr double kGap = 3.0;
// Corners are cut this far along each edge at most [m]: the route's corners rounded to about the
// tracker's slow-down radius (tracker.slow-radius, 1.5 m), so that it drives them without
// swinging wide toward a wall.
constexpr double kCornerCut = 2.0;

// Builds the route region by region.
class SpiralBuilder {
 public:
  SpiralBuilder(const std::vector<OffsetContour>& contours, const ClearanceMap& map, double w)
      : contours_(contours), map_(map), w_(w), placed_(contours.size(), false) {}

  // Every region reachable from `start`, the nearest contour's first.
  void Build(const Eigen::Vector2d& start) {
    route_.push_back(start);
    for (;;) {
      int best = -1;
      double best_distance = std::numeric_limits<double>::infinity(), entry = 0.0;
      for (std::size_t c = 0; c < contours_.size(); ++c) {
        if (contours_[c].parent >= 0 || placed_[c] || !Reachable(static_cast<int>(c))) continue;
        double d = 0.0;
        const double s = contours_[c].ring.Nearest(route_.back(), &d);
        if (d < best_distance) {
          best_distance = d;
          best = static_cast<int>(c);
          entry = s;
        }
      }
      if (best < 0) break;
      Cover(best, entry);
    }
  }

  std::vector<Eigen::Vector2d>& route() { return route_; }
  int regions() const { return regions_; }
  int left_out() const {
    return static_cast<int>(std::count(placed_.begin(), placed_.end(), false));
  }

 private:
  const ClosedPolyline& Ring(int c) const { return contours_[static_cast<std::size_t>(c)].ring; }
  bool Reachable(int c) const { return map_.Reached(Ring(c).At(0.0)); }

  // The spiralable region from `head`: it and, while a contour has exactly one child, that child.
  std::vector<int> Chain(int head) const {
    std::vector<int> chain = {head};
    while (contours_[static_cast<std::size_t>(chain.back())].children.size() == 1) {
      chain.push_back(contours_[static_cast<std::size_t>(chain.back())].children.front());
    }
    return chain;
  }

  // The region's Fermat spiral from arc length `entry` on its outer contour, and every region
  // below it, entered from its innermost contour. Contour i is entered at s_i, the point nearest
  // where contour i - 1 was entered, and walked round but for a gap g_i: the inward arm walks
  // the even contours forward from s_i to s_i - g_i, stepping in two contours across the gap of
  // the odd one between; the outward arm walks the odd contours backward from s_i - g_i to s_i,
  // stepping out two contours across the even ones' gaps. It ends on contour 1 at s_1, beside
  // where it began (Zhao et al. 2016, Sec. 4). A region of one contour walks it whole, back to
  // where it began.
  void Cover(int head, double entry) {
    const std::vector<int> chain = Chain(head);
    for (int c : chain) placed_[static_cast<std::size_t>(c)] = true;
    ++regions_;
    const int m = static_cast<int>(chain.size()) - 1;
    std::vector<double> s(chain.size()), gap(chain.size());
    s[0] = entry;
    for (int i = 0; i <= m; ++i) {
      if (i > 0) s[i] = Ring(chain[i]).Nearest(Ring(chain[i - 1]).At(s[i - 1]));
      gap[i] = m == 0 ? 0.0 : std::min(kGap, 0.25 * Ring(chain[i]).length());
    }
    const auto walk = [&](int i, bool forward) {
      const double along = Ring(chain[i]).length() - gap[i];
      const double from = forward ? s[i] : s[i] - gap[i];
      Walk(chain[i], from, forward ? along : -along, i == m);
    };
    for (int i = 0; i <= m; i += 2) walk(i, true);
    for (int i = m % 2 == 0 ? m - 1 : m; i >= 1; i -= 2) walk(i, false);
  }

  // Walks contour c from arc length `from` over `along` metres (backward when negative); on the
  // innermost contour of a region, with a detour into each child region where it comes nearest.
  void Walk(int c, double from, double along, bool innermost) {
    const ClosedPolyline& ring = Ring(c);
    struct Detour {
      double at;  // metres along the walk
      int child;
      double entry;  // on the child's outer contour
    };
    std::vector<Detour> detours;
    if (innermost) {
      for (int child : contours_[static_cast<std::size_t>(c)].children) {
        if (placed_[static_cast<std::size_t>(child)] || !Reachable(child)) continue;
        const NearestPair pair = Nearest(ring, Ring(child));
        const double offset = along > 0 ? pair.on_a - from : from - pair.on_a;
        detours.push_back({std::min(ring.Wrap(offset), std::abs(along)), child, pair.on_b});
      }
      std::sort(detours.begin(), detours.end(), [](const Detour& a, const Detour& b) {
        return a.at < b.at || (a.at == b.at && a.child < b.child);
      });
    }
    const double sign = along > 0 ? 1.0 : -1.0;
    double done = 0.0;
    for (const Detour& d : detours) {
      ring.Walk(from + sign * done, sign * (d.at - done), route_);
      Cover(d.child, d.entry);
      done = d.at;
    }
    ring.Walk(from + sign * done, sign * (std::abs(along) - done), route_);
  }

  const std::vector<OffsetContour>& contours_;
  const ClearanceMap& map_;
  double w_;
  std::vector<bool> placed_;
  std::vector<Eigen::Vector2d> route_;
  int regions_ = 0;
};

// How far from undrivable ground the route's pieces keep: at best about the margin (the
// contours' own depth, less the chamfer distance's error and a cell), at least the clearance.
struct Keep {
  double wide, narrow;
};

// The route's points nearer undrivable ground than keep.narrow dropped (a contour over a filled
// hole, a trunk), but for the start; then each straight piece that comes nearer than keep.wide
// replaced by the raster's path between its ends, where there is one.
int Reroute(const ClearanceMap& map, const Keep& keep, std::vector<Eigen::Vector2d>& route) {
  std::vector<Eigen::Vector2d> kept;
  for (std::size_t i = 0; i < route.size(); ++i) {
    if (i == 0 || map.Free(route[i], keep.narrow)) kept.push_back(route[i]);
  }
  std::vector<Eigen::Vector2d> out;
  int rerouted = 0;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    if (i > 0 && !map.SegmentFree(kept[i - 1], kept[i], keep.wide)) {
      const std::vector<Eigen::Vector2d> around =
          map.Path(kept[i - 1], kept[i], keep.narrow, keep.wide);
      if (!around.empty()) {
        out.insert(out.end(), around.begin() + 1, around.end() - 1);
        ++rerouted;
      }
    }
    out.push_back(kept[i]);
  }
  route = std::move(out);
  return rerouted;
}

// Corner cutting (after Chaikin 1974), three rounds: each inner point replaced by two, a quarter
// of each of its edges from it (at most kCornerCut), where the cut between them is free; a
// route that keeps the clearance still keeps it.
std::vector<Eigen::Vector2d> RoundCorners(const ClearanceMap& map, double keep,
                                          std::vector<Eigen::Vector2d> route) {
  const auto toward = [](const Eigen::Vector2d& corner, const Eigen::Vector2d& side) {
    const Eigen::Vector2d edge = side - corner;
    const double n = edge.norm();
    return n > 0.0 ? Eigen::Vector2d(corner + edge * (std::min(0.25 * n, kCornerCut) / n)) : corner;
  };
  for (int round = 0; round < 3 && route.size() > 2; ++round) {
    std::vector<Eigen::Vector2d> out = {route.front()};
    for (std::size_t i = 1; i + 1 < route.size(); ++i) {
      const Eigen::Vector2d in = toward(route[i], route[i - 1]);
      const Eigen::Vector2d on = toward(route[i], route[i + 1]);
      if (map.SegmentFree(in, on, keep)) {
        out.push_back(in);
        out.push_back(on);
      } else {
        out.push_back(route[i]);
      }
    }
    out.push_back(route.back());
    route = std::move(out);
  }
  return route;
}

// Drops repeated points and puts points at most kSample apart on every piece.
std::vector<Eigen::Vector2d> Resample(const std::vector<Eigen::Vector2d>& route) {
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector2d& p : route) {
    if (out.empty()) {
      out.push_back(p);
      continue;
    }
    const Eigen::Vector2d a = out.back();
    const double d = (p - a).norm();
    if (d < 1e-6) continue;
    const int pieces = static_cast<int>(std::ceil(d / kSample));
    for (int k = 1; k <= pieces; ++k)
      out.push_back(a + (p - a) * (static_cast<double>(k) / pieces));
  }
  return out;
}

}  // namespace

CoverageRoute FermatSpiralRoute(const DrivableRaster& area, const Eigen::Vector2d& start,
                                const FermatSpiralParams& params) {
  params.Validate();
  if (!area.AnyDrivable()) {
    throw PlannerInputError("fermat-spiral: the known area has no drivable cell");
  }
  CoverageRoute route;
  route.spacing = params.Spacing();
  const std::vector<OffsetContour> contours =
      OffsetContours(area, params.margin, route.spacing, route.levels);
  route.contours = static_cast<int>(contours.size());
  ClearanceMap map(area);
  map.FloodFrom(start, params.clearance);
  SpiralBuilder builder(contours, map, route.spacing);
  builder.Build(start);
  route.regions = builder.regions();
  route.left_out = builder.left_out();
  const Keep keep{std::max<double>(params.clearance, 0.92 * params.margin - area.cell),
                  params.clearance};
  route.rerouted = Reroute(map, keep, builder.route());
  route.points = Resample(RoundCorners(map, keep.wide, std::move(builder.route())));
  for (std::size_t i = 1; i < route.points.size(); ++i) {
    route.length += (route.points[i] - route.points[i - 1]).norm();
  }
  return route;
}

}  // namespace autoscan::planner
