#pragma once
/// Nearest-neighbour queries over a fixed point set (a kd-tree).

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <vector>

namespace autoscan::planner {

/// A kd-tree over a copy of the points. Queries are const and may run from several threads.
/// Throws PlannerInputError for a non-finite point.
class PointIndex {
 public:
  /// `leaf`: the most points per leaf of the tree. Larger leaves build faster and answer each
  /// query a little slower; the answers' distances are the same (which of equally near points
  /// comes first may differ).
  explicit PointIndex(std::vector<Eigen::Vector3f> points, std::size_t leaf = 16);
  ~PointIndex();
  PointIndex(PointIndex&&) noexcept;
  PointIndex& operator=(PointIndex&&) noexcept;

  const std::vector<Eigen::Vector3f>& points() const { return points_; }
  std::size_t size() const { return points_.size(); }

  /// Index of the nearest point, or -1 for an empty set; `distance` gets its distance [m].
  long Nearest(const Eigen::Vector3f& q, float* distance = nullptr) const;
  /// The same distance, the search bounded from the start by point `hint`'s (a good guess, such
  /// as a nearby query's nearest, prunes most of the tree); among points as near as the hint,
  /// the hint is the one returned. A hint out of range (-1) is none: Nearest.
  long NearestFrom(long hint, const Eigen::Vector3f& q, float* distance = nullptr) const;
  /// Whether some point lies nearer than `radius` to q: Nearest's distance below it, without
  /// finding the nearest (the search stops at the first such point and looks no farther out).
  bool AnyNearer(const Eigen::Vector3f& q, float radius) const;
  /// Up to k indices, nearest first.
  std::vector<std::size_t> Knn(const Eigen::Vector3f& q, std::size_t k) const;
  /// Storage for Knn's answers that a loop of queries reuses instead of allocating per query.
  struct KnnScratch {
    std::vector<std::size_t> indices;
    std::vector<float> squared;
  };
  /// The same as Knn, in scratch.indices.
  const std::vector<std::size_t>& Knn(const Eigen::Vector3f& q, std::size_t k,
                                      KnnScratch& scratch) const;
  /// Indices within `radius` of q (inclusive), nearest first.
  std::vector<std::size_t> Radius(const Eigen::Vector3f& q, float radius) const;

  struct Tree;

 private:
  std::vector<Eigen::Vector3f> points_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace autoscan::planner
