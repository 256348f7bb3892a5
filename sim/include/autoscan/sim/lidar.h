#pragma once
/// A spinning LiDAR simulated with ray casts against the World.

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "autoscan/sim/lidar_scan.h"
#include "autoscan/sim/lidar_spec.h"
#include "autoscan/sim/ray_caster.h"
#include "autoscan/sim/robot_model.h"

namespace autoscan::sim {

class World;

/// The sensor's mount in the robot's root frame: the spec's explicit pose, or the pose of its
/// mount link. Throws InputError when the URDF has no such link.
Eigen::Isometry3d LidarMount(const LidarSpec& spec, const RobotModel& robot);

/// Simulates one LiDAR. Two ways to scan:
/// - Sweep(): every column of a revolution from one pose (tools, tests);
/// - Update() after each physics step: the columns that fell due since the last call are cast
///   from the sensor pose of that step and stamped with its time, so a scan taken while moving
///   shows motion distortion. A finished revolution is handed out whole (its rays are cast in
///   one batch when it ends, each from its own step's pose).
/// Noise and dropout draw from a counter-based generator keyed by (seed, revolution, column,
/// channel): the same seed gives the same scan whatever the thread count.
class Lidar {
 public:
  /// `threads` <= 0 uses every core.
  Lidar(const World& world, const LidarSpec& spec, int threads = 0);
  ~Lidar();
  Lidar(const Lidar&) = delete;
  Lidar& operator=(const Lidar&) = delete;

  const LidarSpec& spec() const { return spec_; }
  int threads() const;

  /// All columns from the sensor pose X_WL at `time`. `out` is overwritten (its storage reused).
  void Sweep(const Eigen::Isometry3d& X_WL, double time, LidarScan& out);

  /// Casts the columns due by `time` from X_WL. The first call starts the first revolution.
  /// Returns true when a revolution finished in this call; it is then in revolution().
  bool Update(const Eigen::Isometry3d& X_WL, double time);
  const LidarScan& revolution() const { return finished_; }

 private:
  // Columns [first, last) due at `time`, from the sensor pose X_WL then.
  struct Segment {
    int first = 0, last = 0;
    Eigen::Isometry3d X_WL = Eigen::Isometry3d::Identity();
    double time = 0.0;
  };
  // Casts the segments' columns (contiguous, in order) of revolution `index`, each from its
  // segment's pose, appending the returns to `out` in column order.
  void CastSegments(std::uint64_t index, const std::vector<Segment>& segments, LidarScan& out);

  const World& world_;
  LidarSpec spec_;
  RayCaster caster_;
  std::vector<Eigen::Vector3f> directions_;  // per (column, channel) in the sensor frame, unit
  std::vector<float> azimuths_;              // per (column, channel) [rad]
  struct Return {                            // one ray's point, when it returns
    LidarPoint point;
    bool valid = false;
  };
  std::vector<Return> returns_;          // reused buffer, one per ray of a batch
  std::vector<std::size_t> segment_of_;  // reused buffer: per column, its segment
  std::vector<Segment> pending_;         // this revolution's columns due so far, not yet cast
  LidarScan current_;
  LidarScan finished_;
  bool started_ = false;
  double start_time_ = 0.0;  // when revolution 0 began [s]
  std::uint64_t revolution_ = 0;
  int next_column_ = 0;
  std::uint64_t sweeps_ = 0;
};

}  // namespace autoscan::sim
