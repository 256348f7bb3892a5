#include <cmath>
#include <cstdio>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "visibility_methods.h"

namespace autoscan::planner::detail {
namespace {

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

std::vector<bool> GhprVisible(const ThinnedCloud& cloud, const Eigen::Vector3f& viewpoint,
                              const VisibilityParams& params, bool& degenerate) {
  const std::vector<Eigen::Vector3f>& points = cloud.points;
  double largest = 0.0;
  for (const Eigen::Vector3f& p : points) {
    largest = std::max(largest, (p - viewpoint).cast<double>().norm());
  }
  const Eigen::Vector3d v = viewpoint.cast<double>();
  largest = std::max(largest, 1e-6);
  // Eq. (5)'s linear kernel h(d) = gamma - d, gamma = alpha x the largest distance; or the
  // exponential h(d) = largest (d / largest)^exponent (Katz and Tal 2015).
  const double gamma = params.alpha * largest;
  const bool linear = params.method == VisibilityMethod::kGhpr;
  // The images of the points, then the viewpoint itself (the last hull input).
  std::vector<double> coords;
  coords.reserve(3 * (points.size() + 1));
  for (const Eigen::Vector3f& p : points) {
    const Eigen::Vector3d d = p.cast<double>() - v;
    const double r = d.norm();
    const double h = linear ? gamma - r : largest * std::pow(r / largest, params.exponent);
    const Eigen::Vector3d image = r > 0.0 ? Eigen::Vector3d(v + d / r * h) : v;
    coords.insert(coords.end(), {image.x(), image.y(), image.z()});
  }
  coords.insert(coords.end(), {v.x(), v.y(), v.z()});
  std::vector<bool> on_hull;
  degenerate = points.size() < 4 || !HullVertices(coords, on_hull);
  if (degenerate) on_hull.assign(points.size() + 1, true);
  on_hull.pop_back();  // the viewpoint
  return on_hull;
}

}  // namespace autoscan::planner::detail
