#pragma once
/// H.264 MP4 video through the FFmpeg libraries, at a constant frame rate.

#include <memory>
#include <string>

#include "autoscan/render/image.h"

namespace autoscan::render {

/// How the H.264 stream trades size for quality: x264's constant rate factor (0 lossless, 51
/// worst; each +6 roughly halves the bit rate) and the keyframe spacing. Measured choice:
/// docs/results.md "Video size and quality".
struct VideoEncoding {
  int crf = 28;
  double keyframe_seconds = 10.0;  // a browser seeks to the keyframe before the time asked
  std::string preset = "faster";   // x264's speed/size trade: ultrafast ... veryslow
};

/// Encodes RGB frames to an MP4 (H.264, yuv420p, constant frame rate). Frames go to a hidden
/// temporary file that Close() finishes and moves into place, so the target is either absent or
/// a complete, playable file. Destroying a writer that was never closed (a failed run)
/// discards its frames.
class VideoWriter {
 public:
  /// Throws RenderInputError for odd or out-of-range sizes (H.264 with yuv420p needs even ones),
  /// a frame rate outside [1, 240], a crf outside [0, 51], a keyframe spacing that is not
  /// positive, a path that is not .mp4 or cannot be written.
  VideoWriter(const std::string& path, int width, int height, int fps,
              const VideoEncoding& encoding = {});
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Appends one frame (its size must match).
  void Write(const Image& frame);
  /// Flushes the encoder, writes the trailer and renames the file into place. Idempotent.
  void Close();
  int frames() const;

 private:
  struct Encoder;  // the libav muxer, encoder and scaler
  std::unique_ptr<Encoder> encoder_;
};

}  // namespace autoscan::render
