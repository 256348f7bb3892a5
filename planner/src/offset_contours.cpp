#include "offset_contours.h"

#include <algorithm>
#include <clipper.hpp>
#include <cmath>
#include <limits>

namespace autoscan::planner {
namespace {

using ClipperLib::IntPoint;
using ClipperLib::Path;
using ClipperLib::Paths;

constexpr double kScale = 1000.0;       // Clipper's integer units per metre: 1 mm
constexpr double kArcTolerance = 0.02;  // round joins within this of the true arc [m]
constexpr int kMaxLevels = 10000;       // a guard: a 100 km area at 10 m spacing has 5000

Eigen::Vector2d ToMetres(const IntPoint& p) {
  return Eigen::Vector2d(static_cast<double>(p.X), static_cast<double>(p.Y)) / kScale;
}

// The drivable cells as polygons: each row's runs of cells as rectangles, united, and holes
// smaller than (w / 4)^2 filled: an obstacle that small beside the swath (a trunk, a rock) is
// driven round where the route meets it (the links' rerouting), not spiralled round.
Paths AreaPolygons(const DrivableRaster& area, double w) {
  ClipperLib::Clipper clipper;
  clipper.StrictlySimple(true);  // holes apart from their outer edge, not joined by a slit
  // Cell k's low edge, in Clipper's units: one rounding per edge, so that neighbouring cells'
  // rectangles share their edges exactly and unite without slits.
  const auto edge = [&](double origin, long k) {
    return static_cast<ClipperLib::cInt>(
        std::llround((origin + (static_cast<double>(k) - 0.5) * area.cell) * kScale));
  };
  for (long iy = 0; iy < area.ny; ++iy) {
    for (long ix = 0; ix < area.nx;) {
      if (!area.At(ix, iy)) {
        ++ix;
        continue;
      }
      long end = ix;
      while (area.At(end + 1, iy)) ++end;
      const ClipperLib::cInt x0 = edge(area.origin.x(), ix), x1 = edge(area.origin.x(), end + 1);
      const ClipperLib::cInt y0 = edge(area.origin.y(), iy), y1 = edge(area.origin.y(), iy + 1);
      clipper.AddPath(Path{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, ClipperLib::ptSubject, true);
      ix = end + 1;
    }
  }
  Paths united;
  clipper.Execute(ClipperLib::ctUnion, united, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  ClipperLib::CleanPolygons(united);  // the runs' collinear corners
  const double small = std::pow(0.25 * w * kScale, 2);
  std::erase_if(united, [&](const Path& p) {
    return !ClipperLib::Orientation(p) && -ClipperLib::Area(p) < small;
  });
  return united;
}

// One connected region: its outer edge first, then its holes.
using Region = Paths;

std::vector<Region> Offset(const Paths& paths, double delta) {
  ClipperLib::ClipperOffset offset(2.0, kArcTolerance * kScale);
  offset.AddPaths(paths, ClipperLib::jtRound, ClipperLib::etClosedPolygon);
  ClipperLib::PolyTree tree;
  offset.Execute(tree, delta * kScale);
  std::vector<Region> regions;
  for (ClipperLib::PolyNode* node = tree.GetFirst(); node; node = node->GetNext()) {
    if (node->IsHole()) continue;
    Region region = {node->Contour};
    for (const ClipperLib::PolyNode* hole : node->Childs) region.push_back(hole->Contour);
    regions.push_back(std::move(region));
  }
  return regions;
}

Paths Flatten(const std::vector<Region>& regions) {
  Paths all;
  for (const Region& r : regions) all.insert(all.end(), r.begin(), r.end());
  return all;
}

bool Holds(const Region& region, const IntPoint& p) {
  if (ClipperLib::PointInPolygon(p, region.front()) == 0) return false;
  return std::none_of(region.begin() + 1, region.end(),
                      [&](const Path& hole) { return ClipperLib::PointInPolygon(p, hole) == 1; });
}

std::vector<Eigen::Vector2d> Corners(const Path& path) {
  std::vector<Eigen::Vector2d> corners;
  corners.reserve(path.size());
  for (const IntPoint& p : path) corners.push_back(ToMetres(p));
  return corners;
}

// The region's outer edge with every hole spliced in where the contour so far comes nearest it
// (a hole may join one spliced before it), holes in the order of their distance from the outer
// edge: the contour walks out along the shortest segment between the two, round the hole and
// back. The shortest segment between two curves crosses neither.
ClosedPolyline Keyhole(const Region& region) {
  ClosedPolyline ring(Corners(region.front()));
  std::vector<std::pair<double, ClosedPolyline>> holes;  // (distance from the outer edge, hole)
  for (std::size_t h = 1; h < region.size(); ++h) {
    ClosedPolyline hole(Corners(region[h]));
    const double d = Nearest(ring, hole).distance;
    holes.emplace_back(d, std::move(hole));
  }
  std::stable_sort(holes.begin(), holes.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [distance, hole] : holes) {
    if (hole.corners().size() < 3) continue;
    const NearestPair pair = Nearest(ring, hole);
    std::vector<Eigen::Vector2d> spliced;
    ring.Walk(pair.on_a, ring.length(), spliced);
    hole.Walk(pair.on_b, hole.length(), spliced);
    ring = ClosedPolyline(std::move(spliced));
  }
  return ring;
}

struct Level {
  double depth = 0.0;
  std::vector<Region> regions;
  std::vector<int> index;  // each region's contour
};

int Add(std::vector<OffsetContour>& contours, const Region& region, double depth, int parent) {
  OffsetContour c{Keyhole(region), depth, parent, {}};
  contours.push_back(std::move(c));
  const int id = static_cast<int>(contours.size()) - 1;
  if (parent >= 0) contours[static_cast<std::size_t>(parent)].children.push_back(id);
  return id;
}

// The pockets of one region: ground more than w / 2 inside it and more than w / 2 from its
// children's regions; slivers smaller than (w / 4)^2 are rounding, not ground left out.
std::vector<Region> Pockets(const Region& region, const std::vector<Region>& children, double w) {
  const Paths deep = Flatten(Offset(region, -0.5 * w));
  if (deep.empty()) return {};
  ClipperLib::Clipper difference;
  difference.StrictlySimple(true);
  difference.AddPaths(deep, ClipperLib::ptSubject, true);
  if (!children.empty()) {
    difference.AddPaths(Flatten(Offset(Flatten(children), 0.5 * w)), ClipperLib::ptClip, true);
  }
  ClipperLib::PolyTree tree;
  difference.Execute(ClipperLib::ctDifference, tree, ClipperLib::pftNonZero,
                     ClipperLib::pftNonZero);
  std::vector<Region> pockets;
  const double min_area = std::pow(0.25 * w * kScale, 2);
  for (ClipperLib::PolyNode* node = tree.GetFirst(); node; node = node->GetNext()) {
    if (node->IsHole() || ClipperLib::Area(node->Contour) < min_area) continue;
    Region pocket = {node->Contour};
    for (const ClipperLib::PolyNode* hole : node->Childs) pocket.push_back(hole->Contour);
    pockets.push_back(std::move(pocket));
  }
  return pockets;
}

}  // namespace

std::vector<OffsetContour> OffsetContours(const DrivableRaster& area, double margin, double w,
                                          int& levels) {
  const Paths polygons = AreaPolygons(area, w);

  std::vector<Level> found;
  for (int k = 0; k < kMaxLevels; ++k) {
    Level level;
    level.depth = margin + k * w;
    level.regions = Offset(polygons, -level.depth);
    if (level.regions.empty()) break;
    found.push_back(std::move(level));
  }
  levels = static_cast<int>(found.size());
  std::vector<OffsetContour> contours;
  for (std::size_t k = 0; k < found.size(); ++k) {
    Level& level = found[k];
    for (const Region& region : level.regions) {
      int parent = -1;
      if (k > 0) {
        const Level& out = found[k - 1];
        for (std::size_t r = 0; r < out.regions.size() && parent < 0; ++r) {
          if (Holds(out.regions[r], region.front().front())) parent = out.index[r];
        }
      }
      level.index.push_back(Add(contours, region, level.depth, parent));
    }
  }
  // Pockets after the levels, so that a region's children are all known.
  for (std::size_t k = 0; k < found.size(); ++k) {
    for (std::size_t r = 0; r < found[k].regions.size(); ++r) {
      std::vector<Region> children;
      if (k + 1 < found.size()) {
        for (std::size_t c = 0; c < found[k + 1].regions.size(); ++c) {
          const int child = found[k + 1].index[c];
          if (contours[static_cast<std::size_t>(child)].parent == found[k].index[r]) {
            children.push_back(found[k + 1].regions[c]);
          }
        }
      }
      for (const Region& pocket : Pockets(found[k].regions[r], children, w)) {
        Add(contours, pocket, found[k].depth + 0.5 * w, found[k].index[r]);
      }
    }
  }
  return contours;
}

}  // namespace autoscan::planner
