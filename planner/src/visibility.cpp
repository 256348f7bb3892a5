#include "autoscan/planner/visibility.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <cmath>
#include <cstdio>
#include <string>

#include "autoscan/core/voxel_key.h"
#include "autoscan/planner/planner_error.h"

namespace autoscan::planner {
namespace {

using core::VoxelKey;

// Indices (into coords / 3) of the hull's vertices; false when qhull fails. 'Q5' skips the check
// of the outer planes once the hull is built (a search for each point's best facet, a seventh of
// the time on GHPR's nearly cospherical images): it sets the facets' outer offsets, never which
// points are vertices. 'Q0' first: no merging of nearly coplanar facets, about a tenth faster
// again; qhull stops with a precision error where that would matter, and the merging and then
// the joggled runs follow. Over 2579 hulls of the bench scenes' and the valley's trials, 'Q0'
// never stopped and gave the vertices of the merged hull each time.
bool HullVertices(std::vector<double>& coords, std::vector<bool>& on_hull) {
  const int n = static_cast<int>(coords.size() / 3);
  for (const char* options : {"qhull Q0 Q5", "qhull Qt Q5", "qhull Qt QJ Q5"}) {
    qhT qh_storage;
    qhT* qh = &qh_storage;
    FILE* sink = std::fopen("/dev/null", "w");
    qh_zero(qh, sink);
    char flags[32];
    std::snprintf(flags, sizeof flags, "%s", options);
    const int code = qh_new_qhull(qh, 3, n, coords.data(), False, flags, nullptr, sink);
    bool ok = code == 0;
    if (ok) {
      on_hull.assign(static_cast<std::size_t>(n), false);
      vertexT* vertex;
      FORALLvertices {
        const int id = qh_pointid(qh, vertex->point);
        if (id >= 0 && id < n) on_hull[static_cast<std::size_t>(id)] = true;
      }
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(qh, &curlong, &totlong);
    if (sink != nullptr) std::fclose(sink);
    if (ok) return true;
  }
  return false;
}

}  // namespace

Visibility VisibleFrom(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& viewpoint,
                       const VisibilityParams& params) {
  if (!viewpoint.allFinite()) throw PlannerInputError("visibility: the viewpoint is not finite");
  params.Validate();
  Visibility out;
  out.visible.assign(points.size(), false);
  // One representative per voxel (the first point in it), or every finite point.
  std::vector<std::size_t> representative(points.size(), SIZE_MAX);
  std::vector<std::size_t> hull_points;
  core::VoxelIndex voxels;  // open addressing: no allocation per voxel
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) continue;
    if (params.voxel > 0.0f) {
      bool added = false;
      representative[i] = voxels.FindOrAdd(VoxelKey(points[i], params.voxel),
                                           static_cast<std::uint32_t>(hull_points.size()), added);
      if (added) hull_points.push_back(i);
    } else {
      representative[i] = hull_points.size();
      hull_points.push_back(i);
    }
  }
  out.hull_input = hull_points.size();
  if (hull_points.empty()) return out;
  double largest = 0.0;
  for (const std::size_t i : hull_points) {
    largest = std::max(largest, (points[i] - viewpoint).cast<double>().norm());
  }
  const double gamma = params.alpha * std::max(largest, 1e-6);
  // Eq. (5): images of the points, then the viewpoint itself (the last hull input).
  std::vector<double> coords;
  coords.reserve(3 * (hull_points.size() + 1));
  const Eigen::Vector3d v = viewpoint.cast<double>();
  for (const std::size_t i : hull_points) {
    const Eigen::Vector3d d = points[i].cast<double>() - v;
    const double r = d.norm();
    const Eigen::Vector3d image = r > 0.0 ? Eigen::Vector3d(v + d / r * (gamma - r)) : v;
    coords.insert(coords.end(), {image.x(), image.y(), image.z()});
  }
  coords.insert(coords.end(), {v.x(), v.y(), v.z()});
  std::vector<bool> on_hull;
  if (hull_points.size() < 4 || !HullVertices(coords, on_hull)) {
    out.degenerate = true;
    on_hull.assign(hull_points.size() + 1, true);
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (representative[i] != SIZE_MAX) out.visible[i] = on_hull[representative[i]];
  }
  return out;
}

}  // namespace autoscan::planner
