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
  bool degenerate = false;  // the scan constrains some direction of translation too little
  double fitness = 0.0;     // mean squared distance of the source to the target [m^2]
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

/// How well a scan's points pin down translation: the smallest over the largest eigenvalue of
/// the sum of n n^T over the points' normals (PCA of each point's `neighbours` nearest). A flat
/// plane gives about 0 (nothing holds it along the plane); a scene with walls in two directions
/// and ground, up to 1.
double TranslationConditioning(const std::vector<Eigen::Vector3f>& points, int neighbours = 10);

}  // namespace autoscan::trial
