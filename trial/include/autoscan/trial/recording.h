#pragma once
/// What a trial or a drive records besides its data files: an MP4 video and PNG snapshots,
/// drawn off-screen with EGL.

#include <cstddef>
#include <string>

#include "autoscan/core/errors.h"
#include "autoscan/render/display_cloud.h"
#include "autoscan/render/video_writer.h"

namespace autoscan::trial {

struct RecorderOptions {
  std::string video;               // MP4 path; empty: no video
  int fps = 10;                    // video frames per simulated second
  render::VideoEncoding encoding;  // the stream's rate factor and keyframe spacing
  std::string camera = "chase";    // chase, top, orbit or fixed
  int width = 1280, height = 720;  // [px]
  double snapshot_every = 0.0;     // PNG every so many simulated seconds; 0: none
  std::string snapshot_dir;        // where snapshots go
  std::size_t display_points = render::DisplayCloudParams{}.budget;  // points drawn, at most
  bool overlay = true;  // text panel with sim time, distance, speed, points
};

/// Throws core::InputError for options no recording can take (a negative snapshot interval).
inline void CheckRecorderOptions(const RecorderOptions& o) {
  if (!(o.snapshot_every >= 0)) throw core::InputError("--snapshot-every must be >= 0 seconds");
}

/// Whether the options ask for anything to be drawn.
inline bool Records(const RecorderOptions& o) { return !o.video.empty() || o.snapshot_every > 0; }

}  // namespace autoscan::trial
