#pragma once
// Draws a drive on the simulation clock: MP4 frames and PNG snapshots.

#include <memory>
#include <string>
#include <vector>

#include "autoscan/render/renderer.h"
#include "autoscan/render/video_writer.h"
#include "autoscan/sim/simulation.h"

namespace autoscan::app {

struct RecorderOptions {
  std::string video;               // MP4 path; empty: no video
  int fps = 10;                    // video frames per simulated second
  std::string camera = "chase";    // chase, top or orbit
  int width = 1280, height = 720;  // [px]
  double snapshot_every = 0.0;     // PNG every so many simulated seconds; 0: none
  std::string snapshot_dir;        // where snapshots go
};

/// Opens EGL (and the video file) at construction, so that a missing display or a bad size
/// stops a run before it starts; then Update() after each physics step renders what falls due.
class TrialRecorder {
 public:
  explicit TrialRecorder(const RecorderOptions& options);
  ~TrialRecorder();
  /// Records the robot path; renders a video frame and/or a snapshot when one falls due.
  void Update(const sim::Simulation& simulation, const std::vector<Eigen::Vector3f>& cloud_W);
  /// Where snapshots go (set before the first Update when snapshots are on).
  void SetSnapshotDir(const std::string& dir) { options_.snapshot_dir = dir; }
  /// Finishes the video file.
  void Close();
  int frames() const;
  int snapshots() const { return snapshots_; }

 private:
  render::Image Draw(const sim::Simulation& simulation,
                     const std::vector<Eigen::Vector3f>& cloud_W);

  RecorderOptions options_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::VideoWriter> video_;
  std::vector<Eigen::Vector3f> path_W_;
  std::vector<render::MeshItem> world_items_;  // the static world, converted on the first frame
  double start_ = -1.0;
  long next_frame_ = 0;
  long next_snapshot_ = 0;
  int snapshots_ = 0;
  Eigen::Vector3f smoothed_eye_ = Eigen::Vector3f::Zero();
  bool have_eye_ = false;
};

}  // namespace autoscan::app
