#pragma once
// LiDAR scans registered to a local submap of earlier ones with PCL (GICP or NDT), behind an
// interface without PCL types: PCL's registration headers are compiled in scan_registration.cpp
// alone.

#include <Eigen/Geometry>
#include <deque>
#include <memory>
#include <vector>

#include "autoscan/trial/localization.h"

namespace autoscan::trial {

struct Registration {
  Eigen::Isometry3d X_WL = Eigen::Isometry3d::Identity();  // the scan's registered pose
  bool converged = false;
  /// The scan pins some direction of translation down too little (a corridor, open flat
  /// ground): along those directions X_WL keeps the guess, in the others the registration's.
  bool degenerate = false;
  double fitness = 0.0;  // mean squared distance of the source to the target [m^2]
  int source_points = 0;
};

class ScanRegistration {
 public:
  explicit ScanRegistration(const LocalizationParams& params);
  ~ScanRegistration();
  ScanRegistration(const ScanRegistration&) = delete;
  ScanRegistration& operator=(const ScanRegistration&) = delete;

  /// True once the submap holds a keyframe.
  bool HasSubmap() const;
  /// Registers a scan (points in its sensor frame, deskewed to one instant) to the submap from
  /// `guess`, the scan's predicted pose in the world.
  Registration Register(const std::vector<Eigen::Vector3f>& scan_L, const Eigen::Isometry3d& guess);
  /// Adds the scan at its pose as a keyframe; the oldest leave beyond
  /// localization.submap-keyframes.
  void AddKeyframe(const std::vector<Eigen::Vector3f>& scan_L, const Eigen::Isometry3d& X_WL);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// How a scan's points pin translation down: the sum of n n^T over the points' normals (PCA of
/// each point's `neighbours` nearest), in the points' frame. Nothing holds translation along an
/// eigenvector of small eigenvalue: on a flat plane, both horizontal directions.
Eigen::Matrix3d TranslationInformation(const std::vector<Eigen::Vector3f>& points,
                                       int neighbours = 10);
/// Its smallest over its largest eigenvalue: about 0 for a plane, up to 1 for a scene with
/// surfaces facing every way.
double TranslationConditioning(const std::vector<Eigen::Vector3f>& points, int neighbours = 10);

}  // namespace autoscan::trial
