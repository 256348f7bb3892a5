#pragma once
// Draws a drive or a trial on the simulation clock: MP4 frames and PNG snapshots.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "autoscan/core/atomic_file.h"
#include "autoscan/render/display_cloud.h"
#include "autoscan/render/renderer.h"
#include "autoscan/render/video_writer.h"
#include "autoscan/sim/simulation.h"
#include "autoscan/trial/recording.h"
#include "autoscan/trial/scanning_planner.h"

namespace autoscan::trial {

/// Opens EGL (and the video file) at construction, so that a missing display or a bad size
/// stops a run before it starts; then Update() after each physics step renders what falls due.
/// Scanned points go into a display cloud (voxel-thinned under `display_points`), coloured by
/// height over the world's height range, so frames cost the same however long the run.
class TrialRecorder {
 public:
  /// Throws render::RenderInputError for an unknown camera or a bad size, render::RenderError
  /// when no EGL display opens, render::VideoWriter's errors for the video file.
  explicit TrialRecorder(const RecorderOptions& options);
  ~TrialRecorder();
  /// Adds scanned world points to the display cloud; colours run from the terrain's lowest point
  /// (blue) to 4 m above its highest (red).
  void AddPoints(const sim::World& world, const std::vector<Eigen::Vector3f>& points_W);
  /// The planned path and the visit sites (kind "BE", "OA", "visited") drawn from now on.
  void SetPlan(std::vector<Eigen::Vector3f> path_W,
               std::vector<std::pair<Eigen::Vector3f, std::string>> sites_W);
  /// The planner's extra layers (its frontier, say), drawn as larger points in their colours.
  void SetLayers(std::vector<DisplayLayer> layers) { layers_ = std::move(layers); }
  /// Records the robot path; renders a video frame and/or a snapshot when one falls due.
  /// `overlay` lines (coverage, say) are added under the recorder's own.
  void Update(const sim::Simulation& simulation, const std::vector<std::string>& overlay = {});
  /// Where snapshots go (set before the first Update when snapshots are on).
  void SetSnapshotDir(const std::string& dir) { options_.snapshot_dir = dir; }
  /// Finishes the video file.
  void Close();
  int frames() const;
  int snapshots() const { return snapshots_; }
  std::size_t points_added() const { return points_added_; }
  const render::DisplayCloud& display_cloud() const { return cloud_; }

 private:
  render::Image Draw(const sim::Simulation& simulation, const std::vector<std::string>& overlay);

  RecorderOptions options_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::VideoWriter> video_;
  render::DisplayCloud cloud_;
  std::size_t points_added_ = 0;
  float color_lo_ = 0.0f, color_hi_ = -1.0f;  // height colour scale, from the world
  std::vector<Eigen::Vector3f> path_W_;       // driven so far
  std::vector<Eigen::Vector3f> plan_W_;
  std::vector<std::pair<Eigen::Vector3f, std::string>> sites_W_;
  std::vector<DisplayLayer> layers_;
  std::vector<render::MeshItem> world_items_;  // the static world, converted on the first frame
  double start_ = -1.0;
  long next_frame_ = 0;
  long next_snapshot_ = 0;
  int snapshots_ = 0;
  Eigen::Vector3f smoothed_eye_ = Eigen::Vector3f::Zero();
  bool have_eye_ = false;
};

/// Where to write a video asked for at `video`: a path inside the output folder `final_dir` is
/// taken inside its staged folder (it moves into place with it); any other path as it is.
std::string VideoInStaging(const std::string& video, const std::string& final_dir,
                           const core::StagedDir& staged);

}  // namespace autoscan::trial
