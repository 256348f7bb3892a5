#include "trial_recorder.h"

#include <cstdio>
#include <filesystem>

#include "scene_builder.h"

namespace autoscan::app {

TrialRecorder::TrialRecorder(const RecorderOptions& options) : options_(options) {
  CheckCameraName(options_.camera);  // before any work
  renderer_ = std::make_unique<render::Renderer>(options_.width, options_.height);
  if (!options_.video.empty()) {
    video_ = std::make_unique<render::VideoWriter>(options_.video, options_.width, options_.height,
                                                   options_.fps);
  }
}

TrialRecorder::~TrialRecorder() = default;

int TrialRecorder::frames() const { return video_ ? video_->frames() : 0; }

render::Image TrialRecorder::Draw(const sim::Simulation& simulation,
                                  const std::vector<Eigen::Vector3f>& cloud_W) {
  // The world is static: convert its meshes once, then add what moves.
  if (world_items_.empty()) world_items_ = WorldItems(simulation.world());
  render::Scene scene;
  scene.meshes = world_items_;
  AppendRobot(simulation.vehicle(), scene);
  if (!cloud_W.empty()) scene.points.push_back(HeightColoredCloud(cloud_W));
  if (path_W_.size() >= 2) scene.lines.push_back({path_W_, {1.0f, 0.35f, 0.1f}});
  render::Camera camera =
      MakeCamera(options_.camera, simulation.world().spec(), simulation.vehicle().state().X_WR,
                 options_.width, options_.height);
  if (options_.camera == "chase") {
    // Smooth the chase camera over about a second of frames so turns do not whip the view.
    if (!have_eye_) smoothed_eye_ = camera.eye;
    smoothed_eye_ += 0.15f * (camera.eye - smoothed_eye_);
    have_eye_ = true;
    camera.eye = smoothed_eye_;
  }
  return renderer_->Render(scene, camera);
}

void TrialRecorder::Update(const sim::Simulation& simulation,
                           const std::vector<Eigen::Vector3f>& cloud_W) {
  const double t = simulation.time();
  if (start_ < 0) start_ = t;
  const Eigen::Vector3f p =
      simulation.vehicle().state().X_WR.translation().cast<float>() + Eigen::Vector3f(0, 0, 0.05f);
  if (path_W_.empty() || (path_W_.back() - p).norm() > 0.1f) path_W_.push_back(p);
  const double elapsed = t - start_;
  // Frames fall due on the simulation clock: frame k at start + k / fps.
  const bool frame_due =
      video_ && elapsed + 1e-9 >= static_cast<double>(next_frame_) / options_.fps;
  const bool snapshot_due =
      options_.snapshot_every > 0 &&
      elapsed + 1e-9 >= static_cast<double>(next_snapshot_) * options_.snapshot_every;
  if (!frame_due && !snapshot_due) return;
  const render::Image image = Draw(simulation, cloud_W);
  if (frame_due) {
    video_->Write(image);
    ++next_frame_;
  }
  if (snapshot_due) {
    char name[32];
    std::snprintf(name, sizeof name, "%06d.png", snapshots_);
    render::WritePng(image, (std::filesystem::path(options_.snapshot_dir) / name).string(),
                     {{"sim_time", std::to_string(t)}, {"camera", options_.camera}});
    ++snapshots_;
    ++next_snapshot_;
  }
}

void TrialRecorder::Close() {
  if (video_) video_->Close();
}

}  // namespace autoscan::app
