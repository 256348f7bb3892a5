#pragma once
// Triangles prepared for ray tests: each keeps its plane and the two planes that give a point's
// barycentric coordinates (Havel and Herout, "Yet faster ray-triangle intersection (using SSE4)",
// IEEE TVCG 16(3), 2010), in double precision, so that a test is four dot products and no cross
// product. Bullet's test (btTriangleRaycastCallback::processTriangle) works the edges' cross
// products out again for every triangle it is handed and is a virtual call away. The accepted
// region is Bullet's: its edge test takes a point whose barycentric coordinates are each at least
// -1e-4 (the edge products against 1e-4 of the squared normal), and so does this one; the
// fraction differs from Bullet's float arithmetic by rounding only.

#include <btBulletCollisionCommon.h>

#include <cstdint>
#include <limits>
#include <vector>

#include "autoscan/sim/mesh.h"
#include "grid_walk.h"

namespace autoscan::sim::detail {

/// The nearest triangle a ray has met so far: its fraction along the segment and its index in
/// the RayTriangles that hold it; `s` starts at the ray's closest hit so far.
struct NearestTriangle {
  static constexpr std::uint32_t kNone = ~std::uint32_t{0};
  explicit NearestTriangle(double closest = 1.0) : s(closest) {}
  double s;
  std::uint32_t triangle = kNone;
  bool found() const { return triangle != kNone; }
};

/// A mesh's triangles as Bullet holds them: 3 corners each, in float, in the mesh's order.
std::vector<btVector3> TriangleCorners(const TriangleMesh& mesh);

class RayTriangles {
 public:
  /// A barycentric coordinate may be this far below 0 for a point to count as inside: Bullet's
  /// edge tolerance.
  static constexpr double kEdgeTolerance = 1e-4;

  RayTriangles() = default;
  /// `corners`: 3 per triangle, in the frame rays are cast in; triangle t is kept as t.
  explicit RayTriangles(const std::vector<btVector3>& corners);

  std::size_t size() const { return tests_.size(); }

  /// Tests triangle t against the segment g: a crossing of its plane at 0 < s < nearest.s over
  /// the triangle becomes the nearest. A ray in the triangle's plane, or through a degenerate
  /// one, meets nothing, as in Bullet's test.
  void Test(std::size_t t, const RaySegment& g, NearestTriangle& nearest) const {
    const Prepared& q = tests_[t];
    const double o_n = q.n[0] * g.p[0] + q.n[1] * g.p[1] + q.n[2] * g.p[2];
    const double d_n = q.n[0] * g.d[0] + q.n[1] * g.d[1] + q.n[2] * g.d[2];
    // s = num / den, compared without the division: den taken positive.
    double num = q.offset - o_n, den = d_n;
    if (den < 0.0) {
      num = -num;
      den = -den;
    }
    if (!(num > 0.0 && num < nearest.s * den)) return;
    // A barycentric coordinate b . x + c at the crossing x = p + s d, times den (s den = num).
    const auto scaled = [&](const double(&b)[3], double c) {
      return den * (b[0] * g.p[0] + b[1] * g.p[1] + b[2] * g.p[2] + c) +
             num * (b[0] * g.d[0] + b[1] * g.d[1] + b[2] * g.d[2]);
    };
    const double slack = kEdgeTolerance * den;
    const double u = scaled(q.u, q.u0);
    if (u < -slack) return;
    const double v = scaled(q.v, q.v0);
    if (v < -slack || u + v > den + slack) return;
    nearest.s = num / den;
    nearest.triangle = static_cast<std::uint32_t>(t);
  }

  /// Reports the nearest triangle, if one was found, to `result` as a hit on `object`, triangle
  /// `index`, when its fraction in float is still below the closest hit of `result`: the normal
  /// unit and facing the segment's start, as Bullet reports it.
  void Report(const NearestTriangle& nearest, const RaySegment& g, int index,
              const btCollisionObject& object, btCollisionWorld::RayResultCallback& result) const;

 private:
  struct Prepared {
    double n[3], offset;  // the plane, unit normal n: n . x = offset on it (n zero: degenerate)
    double u[3], u0;      // u . x + u0: the barycentric coordinate of the second corner
    double v[3], v0;      // v . x + v0: that of the third
  };
  std::vector<Prepared> tests_;
};

}  // namespace autoscan::sim::detail
