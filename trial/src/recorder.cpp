#include "recorder.h"

#include <cstdio>
#include <filesystem>

#include "autoscan/render/colormap.h"
#include "autoscan/trial/scene.h"

namespace autoscan::trial {

TrialRecorder::TrialRecorder(const RecorderOptions& options)
    : options_(options), cloud_({.budget = options.display_points}) {
  CheckCameraName(options_.camera);  // before any work
  renderer_ = std::make_unique<render::Renderer>(options_.width, options_.height);
  if (!options_.video.empty()) {
    video_ = std::make_unique<render::VideoWriter>(options_.video, options_.width, options_.height,
                                                   options_.fps, options_.encoding);
  }
}

TrialRecorder::~TrialRecorder() = default;

std::string VideoInStaging(const std::string& video, const std::string& final_dir,
                           const core::StagedDir& staged) {
  namespace fs = std::filesystem;
  if (video.empty()) return video;
  const fs::path inside = fs::absolute(video).lexically_normal().lexically_relative(
      fs::absolute(final_dir).lexically_normal());
  if (inside.empty() || *inside.begin() == "..") return video;
  return staged.File(inside.string());
}

int TrialRecorder::frames() const { return video_ ? video_->frames() : 0; }

void TrialRecorder::AddPoints(const sim::World& world,
                              const std::vector<Eigen::Vector3f>& points_W) {
  if (color_hi_ < color_lo_) {
    const sim::Bounds3 terrain = world.TerrainBounds();
    color_lo_ = static_cast<float>(terrain.min.z());
    color_hi_ = static_cast<float>(terrain.max.z()) + 4.0f;
  }
  const float span = color_hi_ - color_lo_;
  for (const Eigen::Vector3f& p : points_W) {
    cloud_.Add(p, render::Colormap((p.z() - color_lo_) / span));
  }
  points_added_ += points_W.size();
}

void TrialRecorder::SetPlan(std::vector<Eigen::Vector3f> path_W,
                            std::vector<std::pair<Eigen::Vector3f, std::string>> sites_W) {
  plan_W_ = std::move(path_W);
  sites_W_ = std::move(sites_W);
}

render::Image TrialRecorder::Draw(const sim::Simulation& simulation,
                                  const std::vector<std::string>& overlay) {
  // The world is static: convert its meshes once, then add what moves.
  if (world_items_.empty()) world_items_ = WorldItems(simulation.world());
  render::Scene scene;
  scene.meshes = world_items_;
  AppendRobot(simulation.vehicle(), scene);
  if (cloud_.size() > 0) scene.points.push_back(cloud_.item());
  AppendTrail(path_W_, scene);
  AppendPlan(plan_W_, sites_W_, scene);
  for (const DisplayLayer& layer : layers_) {
    scene.points.push_back(
        {layer.points_W, std::vector<Eigen::Vector3f>(layer.points_W.size(), layer.rgb), 5.0f});
  }
  if (options_.overlay) {
    const sim::VehicleState& s = simulation.vehicle().state();
    char line[160];
    std::snprintf(line, sizeof line, "T %7.1f S   DIST %7.1f M   V %4.2f M/S", simulation.time(),
                  s.distance, s.forward_speed);
    scene.overlay.emplace_back(line);
    if (points_added_ > 0) {
      std::snprintf(line, sizeof line, "POINTS %zu   DRAWN %zu", points_added_, cloud_.size());
      scene.overlay.emplace_back(line);
    }
    scene.overlay.insert(scene.overlay.end(), overlay.begin(), overlay.end());
  }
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
                           const std::vector<std::string>& overlay) {
  const double t = simulation.time();
  if (start_ < 0) start_ = t;
  const Eigen::Vector3f p = simulation.vehicle().state().X_WR.translation().cast<float>();
  if (path_W_.empty() || (path_W_.back() - p).norm() > 0.1f) path_W_.push_back(p);
  const double elapsed = t - start_;
  // Frames fall due on the simulation clock: frame k at start + k / fps.
  const bool frame_due =
      video_ && elapsed + 1e-9 >= static_cast<double>(next_frame_) / options_.fps;
  const bool snapshot_due =
      options_.snapshot_every > 0 &&
      elapsed + 1e-9 >= static_cast<double>(next_snapshot_) * options_.snapshot_every;
  if (!frame_due && !snapshot_due) return;
  const render::Image image = Draw(simulation, overlay);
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

}  // namespace autoscan::trial
