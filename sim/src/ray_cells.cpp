#include "ray_cells.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

namespace autoscan::sim::detail {
namespace {

// A triangle is listed in a cell when its outline reaches this share of the cell's size into it:
// what it leaves out is a sliver far below the triangle test's own edge tolerance, on which a
// watertight mesh's neighbouring triangle is listed. A regular grid rounded to float then lists
// two triangles per cell, not its neighbours' too.
constexpr double kInset = 1e-5;

struct Outline {
  std::array<double, 3> x, y;
};

// Whether the triangle's outline meets the rectangle [x0, x1] x [y0, y1] (separating axes: the
// rectangle's two and the triangle's three edge normals).
bool Meets(const Outline& t, double x0, double y0, double x1, double y1) {
  if (*std::max_element(t.x.begin(), t.x.end()) < x0 ||
      *std::min_element(t.x.begin(), t.x.end()) > x1 ||
      *std::max_element(t.y.begin(), t.y.end()) < y0 ||
      *std::min_element(t.y.begin(), t.y.end()) > y1) {
    return false;
  }
  for (int e = 0; e < 3; ++e) {
    const int f = (e + 1) % 3, g = (e + 2) % 3;
    const double mx = t.y[e] - t.y[f], my = t.x[f] - t.x[e];  // normal to edge e -> f
    const double edge = mx * t.x[e] + my * t.y[e], apex = mx * t.x[g] + my * t.y[g];
    const double lo = std::min(edge, apex), hi = std::max(edge, apex);
    const std::array<double, 4> corners = {mx * x0 + my * y0, mx * x1 + my * y0, mx * x0 + my * y1,
                                           mx * x1 + my * y1};
    if (*std::max_element(corners.begin(), corners.end()) < lo ||
        *std::min_element(corners.begin(), corners.end()) > hi) {
      return false;
    }
  }
  return true;
}

// The height range of the triangle's part over the rectangle [x0, x1] x [y0, y1] (the triangle
// clipped against the four sides of the rectangle's column, Sutherland and Hodgman); false when
// no part of it is over the rectangle.
bool HeightsOver(const btVector3* corners, double x0, double y0, double x1, double y1, float& lo,
                 float& hi) {
  std::vector<Eigen::Vector3d> polygon, clipped;
  for (int k = 0; k < 3; ++k) polygon.emplace_back(corners[k].x(), corners[k].y(), corners[k].z());
  // Keeps the part where sign * (p[axis] - bound) <= 0.
  const auto clip = [&](int axis, double bound, double sign) {
    clipped.clear();
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const Eigen::Vector3d& a = polygon[k];
      const Eigen::Vector3d& b = polygon[(k + 1) % polygon.size()];
      const double da = sign * (a[axis] - bound), db = sign * (b[axis] - bound);
      if (da <= 0.0) clipped.push_back(a);
      if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
        clipped.push_back(a + (b - a) * (da / (da - db)));
      }
    }
    polygon.swap(clipped);
  };
  clip(0, x0, -1.0);
  clip(0, x1, 1.0);
  clip(1, y0, -1.0);
  clip(1, y1, 1.0);
  if (polygon.empty()) return false;
  for (const Eigen::Vector3d& p : polygon) {
    lo = std::min(lo, static_cast<float>(p.z()));
    hi = std::max(hi, static_cast<float>(p.z()));
  }
  return true;
}

}  // namespace

struct RayCells::Dense {
  explicit Dense(const std::vector<btVector3>& corners) : bvh(corners) {}
  TriangleBvh bvh;
  std::vector<std::uint32_t> triangles;  // the BVH's input triangle k is the mesh's triangles[k]
};

RayCells::~RayCells() = default;

namespace {

// The triangles' outlines from above and what the cells are sized and grown by.
struct Footprints {
  std::vector<Outline> outlines;
  std::vector<double> longest;  // each triangle's longest edge [m]
  std::vector<double> extents;  // each outline's larger side [m]
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  double area = 0.0;  // of all outlines [m^2]
};

Footprints Measure(const std::vector<btVector3>& corners) {
  Footprints f;
  const std::size_t n = corners.size() / 3;
  f.outlines.resize(n);
  f.longest.resize(n);
  f.extents.resize(n);
  for (std::size_t t = 0; t < n; ++t) {
    const btVector3* c = &corners[3 * t];
    Outline& o = f.outlines[t];
    for (std::size_t k = 0; k < 3; ++k) {
      o.x[k] = c[k].x();
      o.y[k] = c[k].y();
      f.longest[t] = std::max(f.longest[t], static_cast<double>((c[k] - c[(k + 1) % 3]).length()));
    }
    const auto [xa, xb] = std::minmax_element(o.x.begin(), o.x.end());
    const auto [ya, yb] = std::minmax_element(o.y.begin(), o.y.end());
    f.extents[t] = std::max(*xb - *xa, *yb - *ya);
    f.area += 0.5 * std::abs((o.x[1] - o.x[0]) * (o.y[2] - o.y[0]) -
                             (o.x[2] - o.x[0]) * (o.y[1] - o.y[0]));
    f.x0 = std::min(f.x0, *xa);
    f.x1 = std::max(f.x1, *xb);
    f.y0 = std::min(f.y0, *ya);
    f.y1 = std::max(f.y1, *yb);
  }
  return f;
}

// Cells of two triangles' outlines each on average: sized by where most of the area (and so most
// rays) is; a patch of far smaller triangles crowds a few cells, cast through their own BVHs.
double SizeCells(const Footprints& f, long max_cells) {
  const std::size_t n = f.extents.size();
  double size = std::sqrt(2.0 * f.area / static_cast<double>(n));
  // Most outlines of one size near that (a grid, up to rounding, or its last narrower cells):
  // that size, so that the cells fall on the grid's and each lists its own two triangles.
  std::vector<double> extents = f.extents;
  std::nth_element(extents.begin(), extents.begin() + static_cast<long>(n / 2), extents.end());
  const double median = extents[n / 2];
  const auto alike = std::count_if(extents.begin(), extents.end(),
                                   [&](double e) { return std::abs(e - median) <= 1e-4 * median; });
  if (2 * static_cast<std::size_t>(alike) > n && median > 0.5 * size && median < 2.0 * size) {
    size = median;
  }
  // Vertical triangles only: cells of a sixty-fourth of the extent.
  const double span = std::max(f.x1 - f.x0, f.y1 - f.y0);
  if (!(size > 0.0)) size = span > 0.0 ? span / 64.0 : 1.0;
  const double fewest = std::sqrt(std::max(f.x1 - f.x0, size) * std::max(f.y1 - f.y0, size) /
                                  static_cast<double>(max_cells));
  return std::max(size, fewest);
}

// The (cell, triangle) pairs of the triangles' outlines reaching into the cells by the inset, in
// the order of the cells; an outline that does so nowhere (a vertical triangle standing on a
// cell's edge) is paired with every cell it touches.
std::vector<std::pair<std::uint32_t, std::uint32_t>> Overlaps(const Footprints& f,
                                                              const CellGrid& grid) {
  const double size = grid.size_x, inset = kInset * size;
  const auto index = [&](double v, double origin, long cells) {
    return std::clamp(static_cast<long>(std::floor((v - origin) / size)), 0L, cells - 1);
  };
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  pairs.reserve(3 * f.outlines.size());
  for (std::size_t t = 0; t < f.outlines.size(); ++t) {
    const Outline& o = f.outlines[t];
    const auto [xa, xb] = std::minmax_element(o.x.begin(), o.x.end());
    const auto [ya, yb] = std::minmax_element(o.y.begin(), o.y.end());
    const long i0 = index(*xa - inset, grid.x0, grid.cells_x);
    const long i1 = index(*xb + inset, grid.x0, grid.cells_x);
    const long j0 = index(*ya - inset, grid.y0, grid.cells_y);
    const long j1 = index(*yb + inset, grid.y0, grid.cells_y);
    for (const double reach : {inset, -inset}) {
      const std::size_t before = pairs.size();
      for (long j = j0; j <= j1; ++j) {
        for (long i = i0; i <= i1; ++i) {
          const double cx = grid.x0 + static_cast<double>(i) * size;
          const double cy = grid.y0 + static_cast<double>(j) * size;
          if (Meets(o, cx + reach, cy + reach, cx + size - reach, cy + size - reach)) {
            pairs.emplace_back(static_cast<std::uint32_t>(j * grid.cells_x + i),
                               static_cast<std::uint32_t>(t));
          }
        }
      }
      if (pairs.size() > before) break;
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace

RayCells::RayCells(const TriangleMesh& mesh_W) {
  const std::vector<btVector3> corners = TriangleCorners(mesh_W);
  tests_ = RayTriangles(corners);
  if (mesh_W.triangles.empty()) return;
  const Footprints f = Measure(corners);
  const double size = SizeCells(f, kMaxCells);
  grid_ = {f.x0,
           f.y0,
           size,
           size,
           1.0 / size,
           1.0 / size,
           std::max(1L, static_cast<long>(std::ceil((f.x1 - f.x0) / size))),
           std::max(1L, static_cast<long>(std::ceil((f.y1 - f.y0) / size)))};
  cells_.assign(static_cast<std::size_t>(grid_.cells_x * grid_.cells_y), Cell{});
  const auto pairs = Overlaps(f, grid_);
  listed_.reserve(pairs.size());
  for (std::size_t k = 0; k < pairs.size();) {
    const std::uint32_t c = pairs[k].first;
    Cell& cell = cells_[c];
    cell.first = static_cast<std::uint32_t>(listed_.size());
    const double cx = f.x0 + static_cast<double>(c % grid_.cells_x) * size;
    const double cy = f.y0 + static_cast<double>(c / grid_.cells_x) * size;
    for (; k < pairs.size() && pairs[k].first == c; ++k) {
      listed_.push_back(
          Entry(corners, pairs[k].second, cx, cy, size,
                kInset * size + 2.0 * RayTriangles::kEdgeTolerance * f.longest[pairs[k].second]));
      cell.z_lo = std::min(cell.z_lo, listed_.back().z_lo);
      cell.z_hi = std::max(cell.z_hi, listed_.back().z_hi);
    }
    cell.count = static_cast<std::uint32_t>(listed_.size()) - cell.first;
    most_listed_ = std::max(most_listed_, cell.count);
    if (cell.count > kDense) MakeDense(corners, cell);
  }
}

RayCells::Listed RayCells::Entry(const std::vector<btVector3>& corners, std::uint32_t t, double cx,
                                 double cy, double size, double grow) {
  // Over the cell grown by what the triangle test and the listing may reach past it; rounded
  // outwards to float.
  Listed entry{t, std::numeric_limits<float>::max(), -std::numeric_limits<float>::max()};
  if (!HeightsOver(&corners[3 * t], cx - grow, cy - grow, cx + size + grow, cy + size + grow,
                   entry.z_lo, entry.z_hi)) {
    // Listed as touching the cell (a vertical triangle on its edge): all of it.
    for (std::size_t c = 0; c < 3; ++c) {
      const auto z = static_cast<float>(corners[3 * t + c].z());
      entry.z_lo = std::min(entry.z_lo, z);
      entry.z_hi = std::max(entry.z_hi, z);
    }
  }
  entry.z_lo = std::nextafter(entry.z_lo, -std::numeric_limits<float>::infinity());
  entry.z_hi = std::nextafter(entry.z_hi, std::numeric_limits<float>::infinity());
  return entry;
}

void RayCells::MakeDense(const std::vector<btVector3>& corners, Cell& cell) {
  std::vector<btVector3> dense_corners;
  for (std::uint32_t l = cell.first; l < cell.first + cell.count; ++l) {
    dense_corners.insert(dense_corners.end(), corners.begin() + 3L * listed_[l].triangle,
                         corners.begin() + 3L * listed_[l].triangle + 3);
  }
  auto dense = std::make_unique<Dense>(dense_corners);
  for (std::uint32_t l = cell.first; l < cell.first + cell.count; ++l) {
    dense->triangles.push_back(listed_[l].triangle);
  }
  listed_.resize(cell.first);
  cell.first = static_cast<std::uint32_t>(dense_.size());
  dense_.push_back(std::move(dense));
}

void RayCells::CastPiece(const RaySegment& g, double s0, double s1, const btCollisionObject& object,
                         btCollisionWorld::RayResultCallback& result, double band_lo,
                         double band_hi) const {
  s0 = std::max(0.0, s0);
  s1 = std::min(1.0, s1);
  if (s1 <= s0 || s0 >= result.m_closestHitFraction || cells_.empty()) return;
  if (!NarrowToBand(g, band_lo, band_hi, kHeightSlack, s0, s1)) return;
  NearestTriangle nearest(result.m_closestHitFraction);
  WalkCells(
      g, s0, s1, grid_,
      [&](long i, long j, double s_in, double s_out) {
        const Cell& cell = cells_[static_cast<std::size_t>(j * grid_.cells_x + i)];
        const double za = g.p[2] + g.d[2] * s_in, zb = g.p[2] + g.d[2] * s_out;
        const double ray_lo = std::min(za, zb) - kHeightSlack,
                     ray_hi = std::max(za, zb) + kHeightSlack;
        if (ray_hi < cell.z_lo || ray_lo > cell.z_hi) return;
        if (cell.count <= kDense) {
          for (std::uint32_t l = cell.first; l < cell.first + cell.count; ++l) {
            const Listed& entry = listed_[l];
            if (ray_hi >= entry.z_lo && ray_lo <= entry.z_hi) {
              tests_.Test(entry.triangle, g, nearest);
            }
          }
          return;
        }
        const Dense& dense = *dense_[cell.first];
        NearestTriangle local(nearest.s);
        // The piece over the cell, reaching past its sides by the same slack, as a fraction.
        const double reach =
            kHeightSlack / std::sqrt(g.d[0] * g.d[0] + g.d[1] * g.d[1] + g.d[2] * g.d[2]);
        dense.bvh.Cast(g, FloatSlabs(g), s_in - reach, s_out + reach, local);
        if (local.found()) {
          nearest.s = local.s;
          nearest.triangle =
              dense.triangles[static_cast<std::size_t>(dense.bvh.Index(local.triangle))];
        }
      },
      // Everything in later cells lies beyond this one's exit.
      [&](double s_out) { return nearest.s <= s_out; });
  tests_.Report(nearest, g, static_cast<int>(nearest.triangle), object, result);
}

}  // namespace autoscan::sim::detail
