// The only translation unit that includes PCL's registration: GICP and NDT against a submap of
// keyframes, and the voxel filter that thins scans and the submap for them.

#include "scan_registration.h"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>
#include <pcl/registration/ndt.h>
#include <pcl/search/kdtree.h>

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace autoscan::trial {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

constexpr int kCovarianceNeighbours = 20;    // GICP's default
constexpr double kPlaneEpsilon = 1e-3;       // GICP's default
constexpr int kConditioningNeighbours = 10;  // TranslationInformation's default

Cloud::Ptr ToCloud(const std::vector<Eigen::Vector3f>& points, const Eigen::Isometry3f& X) {
  auto cloud = std::make_shared<Cloud>();
  cloud->reserve(points.size());
  for (const Eigen::Vector3f& p : points) {
    const Eigen::Vector3f q = X * p;
    cloud->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  }
  return cloud;
}

Cloud::Ptr Thinned(const Cloud::ConstPtr& cloud, float voxel) {
  auto out = std::make_shared<Cloud>();
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(cloud);
  grid.setLeafSize(voxel, voxel, voxel);
  grid.filter(*out);
  return out;
}

using Covariances =
    pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>::MatricesVector;

// Each point's principal axes: of the scatter of its `k` nearest neighbours in `cloud`,
// ascending (the first is the normal of a surface). Fewer than 3 neighbours: the identity.
std::vector<Eigen::Matrix3d> LocalAxes(const Cloud::ConstPtr& cloud, int k) {
  std::vector<Eigen::Matrix3d> axes(cloud->size(), Eigen::Matrix3d::Identity());
  if (cloud->size() < static_cast<std::size_t>(k)) return axes;
  pcl::search::KdTree<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  pcl::Indices index;
  std::vector<float> squared;
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    if (tree.nearestKSearch((*cloud)[i], k, index, squared) < 3) continue;
    const auto at = [&](pcl::index_t j) {
      return (*cloud)[static_cast<std::size_t>(j)].getVector3fMap().cast<double>();
    };
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const pcl::index_t j : index) mean += at(j);
    mean /= static_cast<double>(index.size());
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const pcl::index_t j : index) scatter += (at(j) - mean) * (at(j) - mean).transpose();
    axes[i] = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors();
  }
  return axes;
}

// GICP's model of a surface point: its neighbours' spread with the two largest principal
// variances set to 1 and the smallest to `epsilon` (a plane's thin disc), computed once per
// keyframe here instead of at every change of the submap inside PCL.
Covariances PlaneCovariances(const Cloud::ConstPtr& cloud, int k, double epsilon) {
  Covariances covariances;
  for (const Eigen::Matrix3d& a : LocalAxes(cloud, k)) {
    covariances.push_back(epsilon * a.col(0) * a.col(0).transpose() +
                          a.col(1) * a.col(1).transpose() + a.col(2) * a.col(2).transpose());
  }
  return covariances;
}

// TranslationInformation of a cloud: the sum of its points' normals' n n^T.
Eigen::Matrix3d InformationOf(const Cloud::ConstPtr& cloud, int neighbours) {
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  if (cloud->size() < static_cast<std::size_t>(neighbours)) return information;
  for (const Eigen::Matrix3d& a : LocalAxes(cloud, neighbours)) {
    information += a.col(0) * a.col(0).transpose();  // the normal
  }
  return information;
}

struct Keyframe {
  Cloud::Ptr points;  // in the world, thinned
  Covariances covariances;
};

}  // namespace

struct ScanRegistration::Impl {
  LocalizationParams p;
  std::deque<Keyframe> keyframes;
  Cloud::Ptr target;  // their union; null until the first
  pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> gicp;
  pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ> ndt;

  pcl::Registration<pcl::PointXYZ, pcl::PointXYZ>& Method() {
    if (p.registration == RegistrationMethod::kNdt) return ndt;
    return gicp;
  }

  void RebuildTarget() {
    target = std::make_shared<Cloud>();
    auto covariances = std::make_shared<Covariances>();
    for (const Keyframe& k : keyframes) {
      *target += *k.points;
      covariances->insert(covariances->end(), k.covariances.begin(), k.covariances.end());
    }
    Method().setInputTarget(target);  // NDT's cells, GICP's search tree
    if (p.registration == RegistrationMethod::kGicp) gicp.setTargetCovariances(covariances);
  }
};

ScanRegistration::ScanRegistration(const LocalizationParams& params)
    : impl_(std::make_unique<Impl>()) {
  impl_->p = params;
  impl_->gicp.setMaxCorrespondenceDistance(params.max_correspondence);
  impl_->gicp.setMaximumIterations(params.iterations);
  impl_->gicp.setTransformationEpsilon(params.step_epsilon);
  impl_->ndt.setResolution(static_cast<float>(params.ndt_resolution));
  impl_->ndt.setStepSize(0.1);
  impl_->ndt.setMaximumIterations(params.iterations);
  impl_->ndt.setTransformationEpsilon(params.step_epsilon);
}

ScanRegistration::~ScanRegistration() = default;

bool ScanRegistration::HasSubmap() const { return impl_->target != nullptr; }

Registration ScanRegistration::Register(const std::vector<Eigen::Vector3f>& scan_L,
                                        const Eigen::Isometry3d& guess) {
  Registration r;
  r.X_WL = guess;
  if (!impl_->target) return r;
  Cloud::Ptr source = Thinned(ToCloud(scan_L, Eigen::Isometry3f::Identity()),
                              static_cast<float>(impl_->p.scan_voxel));
  const auto cap = static_cast<std::size_t>(impl_->p.max_source_points);
  if (source->size() > cap) {  // every k-th of the voxel filter's order
    const std::size_t stride = (source->size() + cap - 1) / cap;
    auto cut = std::make_shared<Cloud>();
    for (std::size_t i = 0; i < source->size(); i += stride) cut->push_back((*source)[i]);
    source = cut;
  }
  r.source_points = static_cast<int>(source->size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> information(
      InformationOf(source, kConditioningNeighbours));
  pcl::Registration<pcl::PointXYZ, pcl::PointXYZ>& method = impl_->Method();
  method.setInputSource(source);
  Cloud aligned;
  method.align(aligned, guess.matrix().cast<float>());
  r.converged = method.hasConverged();
  r.fitness = method.getFitnessScore(impl_->p.max_correspondence);
  r.X_WL.matrix() = method.getFinalTransformation().cast<double>();
  // Keep the rotation a rotation after the float round trip.
  r.X_WL.linear() = Eigen::Quaterniond(r.X_WL.linear()).normalized().toRotationMatrix();
  // Along weakly held directions (in the scan's frame, seen in the world by the guess) the
  // registration's shift is left out: the guess stands there, nothing is invented.
  const Eigen::Vector3d& eigen = information.eigenvalues();
  Eigen::Vector3d shift = r.X_WL.translation() - guess.translation();
  for (int k = 0; k < 3; ++k) {
    if (eigen(2) > 0.0 && eigen(k) / eigen(2) >= impl_->p.min_conditioning) continue;
    const Eigen::Vector3d weak = guess.linear() * information.eigenvectors().col(k);
    shift -= weak.dot(shift) * weak;
    r.degenerate = true;
  }
  r.X_WL.translation() = guess.translation() + shift;
  return r;
}

void ScanRegistration::AddKeyframe(const std::vector<Eigen::Vector3f>& scan_L,
                                   const Eigen::Isometry3d& X_WL) {
  Keyframe k;
  k.points =
      Thinned(ToCloud(scan_L, X_WL.cast<float>()), static_cast<float>(impl_->p.submap_voxel));
  if (impl_->p.registration == RegistrationMethod::kGicp) {
    k.covariances = PlaneCovariances(k.points, kCovarianceNeighbours, kPlaneEpsilon);
  }
  impl_->keyframes.push_back(std::move(k));
  while (static_cast<int>(impl_->keyframes.size()) > impl_->p.submap_keyframes) {
    impl_->keyframes.pop_front();
  }
  impl_->RebuildTarget();
}

Eigen::Matrix3d TranslationInformation(const std::vector<Eigen::Vector3f>& points, int neighbours) {
  return InformationOf(ToCloud(points, Eigen::Isometry3f::Identity()), neighbours);
}

double TranslationConditioning(const std::vector<Eigen::Vector3f>& points, int neighbours) {
  const Eigen::Vector3d eigen =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(TranslationInformation(points, neighbours))
          .eigenvalues();
  return eigen(2) > 0.0 ? std::max(0.0, eigen(0)) / eigen(2) : 0.0;
}

}  // namespace autoscan::trial
