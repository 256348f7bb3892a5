#include "autoscan/planner/point_index.h"

#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>
#include <string>

#include "autoscan/planner/planner_error.h"

namespace autoscan::planner {
namespace {

// nanoflann's view of the point vector.
struct Adaptor {
  const std::vector<Eigen::Vector3f>* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*points)[i][dim]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Adaptor>,
                                                   Adaptor, 3, std::size_t>;

}  // namespace

struct PointIndex::Tree {
  Adaptor adaptor;
  KdTree tree;
  Tree(const std::vector<Eigen::Vector3f>* points, std::size_t leaf)
      : adaptor{points}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(leaf)) {
    tree.buildIndex();
  }
};

PointIndex::PointIndex(std::vector<Eigen::Vector3f> points, std::size_t leaf)
    : points_(std::move(points)) {
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!points_[i].allFinite()) {
      throw PlannerInputError("point " + std::to_string(i) +
                              " is not finite; drop NaN and infinite points before indexing");
    }
  }
  tree_ = std::make_unique<Tree>(&points_, std::max<std::size_t>(1, leaf));
}

PointIndex::~PointIndex() = default;

// The tree reads the points through its adaptor, which must follow them to their new owner (the
// moved vector keeps its buffer, so the tree's indices stay valid).
PointIndex::PointIndex(PointIndex&& other) noexcept
    : points_(std::move(other.points_)), tree_(std::move(other.tree_)) {
  if (tree_) tree_->adaptor.points = &points_;
}

PointIndex& PointIndex::operator=(PointIndex&& other) noexcept {
  points_ = std::move(other.points_);
  tree_ = std::move(other.tree_);
  if (tree_) tree_->adaptor.points = &points_;
  return *this;
}

long PointIndex::Nearest(const Eigen::Vector3f& q, float* distance) const {
  return NearestFrom(-1, q, distance);
}

long PointIndex::NearestFrom(long hint, const Eigen::Vector3f& q, float* distance) const {
  if (points_.empty()) return -1;
  std::size_t index = 0;
  float d2 = 0.0f;
  nanoflann::KNNResultSet<float> result(1);
  result.init(&index, &d2);
  // A hint starts the search at its squared distance, by the tree's own metric: only a point
  // strictly nearer replaces it, and the least is the same as an unbounded search's.
  if (hint >= 0 && static_cast<std::size_t>(hint) < points_.size()) {
    index = static_cast<std::size_t>(hint);
    d2 = tree_->tree.distance.evalMetric(q.data(), index, 3);
  }
  tree_->tree.findNeighbors(result, q.data(), nanoflann::SearchParams());
  if (distance != nullptr) *distance = std::sqrt(d2);
  return static_cast<long>(index);
}

bool PointIndex::AnyNearer(const Eigen::Vector3f& q, float radius) const {
  if (points_.empty() || !(radius > 0.0f)) return false;
  // The tree offers every point whose squared distance is below worstDist(): a hair above the
  // radius's square, so that rounding cannot keep one out; each offered point is then judged as
  // Nearest would judge it (the root of its squared distance against the radius).
  struct FirstNearer {
    float radius, bound;
    bool found = false;
    float worstDist() const { return bound; }
    bool full() const { return found; }
    bool addPoint(float d2, std::size_t) {
      found = std::sqrt(d2) < radius;
      return !found;
    }
  };
  const float margin = radius * (1.0f + 1e-4f);
  FirstNearer nearer{radius, margin * margin};
  tree_->tree.findNeighbors(nearer, q.data(), nanoflann::SearchParams());
  return nearer.found;
}

std::vector<std::size_t> PointIndex::Knn(const Eigen::Vector3f& q, std::size_t k) const {
  KnnScratch scratch;
  Knn(q, k, scratch);
  return std::move(scratch.indices);
}

const std::vector<std::size_t>& PointIndex::Knn(const Eigen::Vector3f& q, std::size_t k,
                                                KnnScratch& scratch) const {
  k = std::min(k, points_.size());
  scratch.indices.resize(k);
  scratch.squared.resize(k);
  if (k == 0) return scratch.indices;
  const std::size_t found =
      tree_->tree.knnSearch(q.data(), k, scratch.indices.data(), scratch.squared.data());
  scratch.indices.resize(found);
  return scratch.indices;
}

std::vector<std::size_t> PointIndex::Radius(const Eigen::Vector3f& q, float radius) const {
  std::vector<std::pair<std::size_t, float>> matches;
  if (!points_.empty()) {
    tree_->tree.radiusSearch(q.data(), radius * radius, matches,
                             nanoflann::SearchParams(32, 0, true));
  }
  std::vector<std::size_t> indices;
  indices.reserve(matches.size());
  for (const auto& m : matches) indices.push_back(m.first);
  return indices;
}

}  // namespace autoscan::planner
