#pragma once
// Raw moments of points about a reference point, which the step test sums cell by cell and
// moves to each neighbourhood's centre (steps.cpp).

#include <Eigen/Core>

namespace autoscan::planner::detail {

// Raw moments of points about a reference point: their count, sums and sums of products.
struct Moments {
  Eigen::Vector3d ref = Eigen::Vector3d::Zero();
  double n = 0, x = 0, y = 0, z = 0, xx = 0, yy = 0, xy = 0, xz = 0, yz = 0;
  void Add(const Eigen::Vector3f& q) {
    const double dx = q.x() - ref.x(), dy = q.y() - ref.y(), dz = q.z() - ref.z();
    n += 1;
    x += dx;
    y += dy;
    z += dz;
    xx += dx * dx;
    yy += dy * dy;
    xy += dx * dy;
    xz += dx * dz;
    yz += dy * dz;
  }
  // Another's moments, moved from its reference point to this one's and added.
  void AddMoved(const Moments& m) {
    const double dx = m.ref.x() - ref.x(), dy = m.ref.y() - ref.y(), dz = m.ref.z() - ref.z();
    n += m.n;
    x += m.x + m.n * dx;
    y += m.y + m.n * dy;
    z += m.z + m.n * dz;
    xx += m.xx + 2.0 * dx * m.x + m.n * dx * dx;
    yy += m.yy + 2.0 * dy * m.y + m.n * dy * dy;
    xy += m.xy + dx * m.y + dy * m.x + m.n * dx * dy;
    xz += m.xz + dx * m.z + dz * m.x + m.n * dx * dz;
    yz += m.yz + dy * m.z + dz * m.y + m.n * dy * dz;
  }
};

}  // namespace autoscan::planner::detail
