#include "autoscan/render/video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "autoscan/render/render_errors.h"

namespace autoscan::render {
namespace {

std::string AvError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

}  // namespace

struct VideoWriter::Encoder {
  std::string path, temp;
  int width = 0, height = 0, frames = 0;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scale = nullptr;
  bool open = false;

  // Sends a frame (or nullptr to flush) and writes every packet the encoder returns.
  void Encode(AVFrame* f) {
    int rc = avcodec_send_frame(codec, f);
    if (rc < 0) throw RenderError(path + ": H.264 encoder refused a frame: " + AvError(rc));
    while ((rc = avcodec_receive_packet(codec, packet)) >= 0) {
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      const int w = av_interleaved_write_frame(format, packet);
      if (w < 0) throw RenderError(path + ": writing video failed: " + AvError(w));
    }
    if (rc != AVERROR(EAGAIN) && rc != AVERROR_EOF)
      throw RenderError(path + ": H.264 encoder failed: " + AvError(rc));
  }

  void Free() {
    sws_freeContext(scale);
    scale = nullptr;
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format != nullptr) {
      if (format->pb != nullptr) avio_closep(&format->pb);
      avformat_free_context(format);
      format = nullptr;
    }
  }
  ~Encoder() { Free(); }
};

VideoWriter::VideoWriter(const std::string& path, int width, int height, int fps,
                         const VideoEncoding& encoding)
    : encoder_(std::make_unique<Encoder>()) {
  if (std::filesystem::path(path).extension() != ".mp4") {
    throw RenderInputError(path + ": videos are MP4 files; name it *.mp4");
  }
  if (width < 16 || height < 16 || width > 8192 || height > 8192 || width % 2 != 0 ||
      height % 2 != 0) {
    throw RenderInputError(path + ": video size " + std::to_string(width) + " x " +
                           std::to_string(height) +
                           ": width and height must be even (H.264 yuv420p) and in [16, 8192]");
  }
  if (fps < 1 || fps > 240)
    throw RenderInputError(path + ": --fps " + std::to_string(fps) + ": must be in [1, 240]");
  if (encoding.crf < 0 || encoding.crf > 51) {
    throw RenderInputError(path + ": --video-crf " + std::to_string(encoding.crf) +
                           ": must be in [0, 51] (0 lossless, 51 smallest)");
  }
  if (!(encoding.keyframe_seconds > 0.0) || encoding.keyframe_seconds > 3600.0) {
    throw RenderInputError(path + ": --video-keyframes " +
                           std::to_string(encoding.keyframe_seconds) +
                           ": must be in (0, 3600] seconds");
  }
  static const std::vector<std::string> kPresets = {"ultrafast", "superfast", "veryfast",
                                                    "faster",    "fast",      "medium",
                                                    "slow",      "slower",    "veryslow"};
  if (std::find(kPresets.begin(), kPresets.end(), encoding.preset) == kPresets.end()) {
    throw RenderInputError(path + ": x264 has no preset '" + encoding.preset +
                           "'; use one of ultrafast, superfast, veryfast, faster, fast, medium, "
                           "slow, slower, veryslow");
  }
  Encoder& v = *encoder_;
  v.path = path;
  v.width = width;
  v.height = height;
  // Hidden sibling with the .mp4 extension, so the muxer is chosen by name.
  const std::filesystem::path p(path);
  // Built by appends: GCC 12 warns wrongly on "." + str.
  std::string name(".");
  name.append(p.stem().string())
      .append(".partial.")
      .append(std::to_string(::getpid()))
      .append(".mp4");
  v.temp = (p.parent_path() / name).string();

  av_log_set_level(AV_LOG_ERROR);  // libx264's banner on every file is noise; errors still show
  const AVCodec* h264 = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (h264 == nullptr)
    throw RenderError("no H.264 encoder in this FFmpeg (Debian: libavcodec59 with libx264)");
  if (avformat_alloc_output_context2(&v.format, nullptr, "mp4", v.temp.c_str()) < 0 ||
      v.format == nullptr) {
    throw RenderError(path + ": cannot set up an MP4 container");
  }
  v.stream = avformat_new_stream(v.format, nullptr);
  v.codec = avcodec_alloc_context3(h264);
  v.codec->width = width;
  v.codec->height = height;
  v.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  // HD video's colours, said in the stream: BT.709 primaries, transfer and matrix, limited
  // range (players that guess pick BT.601 for small frames and shift the colours).
  v.codec->color_primaries = AVCOL_PRI_BT709;
  v.codec->color_trc = AVCOL_TRC_BT709;
  v.codec->colorspace = AVCOL_SPC_BT709;
  v.codec->color_range = AVCOL_RANGE_MPEG;
  v.codec->time_base = AVRational{1, fps};
  v.codec->framerate = AVRational{fps, 1};
  v.codec->gop_size = std::max(
      1, static_cast<int>(std::lround(encoding.keyframe_seconds * static_cast<double>(fps))));
  // No B-frames: decode order is display order, so every player shows every frame, from the first.
  v.codec->max_b_frames = 0;
  if (v.format->oformat->flags & AVFMT_GLOBALHEADER) v.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  av_opt_set(v.codec->priv_data, "preset", encoding.preset.c_str(), 0);
  av_opt_set(v.codec->priv_data, "crf", std::to_string(encoding.crf).c_str(), 0);
  int rc = avcodec_open2(v.codec, h264, nullptr);
  if (rc < 0) throw RenderError(path + ": cannot open the H.264 encoder: " + AvError(rc));
  avcodec_parameters_from_context(v.stream->codecpar, v.codec);
  v.stream->time_base = v.codec->time_base;
  rc = avio_open(&v.format->pb, v.temp.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0)
    throw RenderInputError(path + ": cannot write (" + AvError(rc) + "); check the folder");
  // No edit list: players that honour one would hide the first frame of the stream. The index
  // (moov) at the front (+faststart, moved there when the file is finished): a browser plays
  // the video as it loads.
  AVDictionary* options = nullptr;
  av_dict_set(&options, "use_editlist", "0", 0);
  av_dict_set(&options, "movflags", "+faststart", 0);
  rc = avformat_write_header(v.format, &options);
  av_dict_free(&options);
  if (rc < 0) {
    std::remove(v.temp.c_str());
    throw RenderError(path + ": cannot write the MP4 header: " + AvError(rc));
  }
  v.frame = av_frame_alloc();
  v.frame->format = AV_PIX_FMT_YUV420P;
  v.frame->width = width;
  v.frame->height = height;
  av_frame_get_buffer(v.frame, 0);
  v.packet = av_packet_alloc();
  v.scale = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P,
                           SWS_BILINEAR, nullptr, nullptr, nullptr);
  // RGB (full range) to BT.709 YUV (limited range), as the stream says.
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  sws_setColorspaceDetails(v.scale, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
  v.open = true;
}

VideoWriter::~VideoWriter() {
  // Never closed: the run failed, so its video is discarded rather than left half-made.
  if (encoder_->open) {
    encoder_->Free();
    std::remove(encoder_->temp.c_str());
  }
}

int VideoWriter::frames() const { return encoder_->frames; }

void VideoWriter::Write(const Image& image) {
  Encoder& v = *encoder_;
  if (!v.open) throw RenderError(v.path + ": the video is already closed");
  if (image.width != v.width || image.height != v.height) {
    throw RenderError(v.path + ": frame of " + std::to_string(image.width) + " x " +
                      std::to_string(image.height) + " in a " + std::to_string(v.width) + " x " +
                      std::to_string(v.height) + " video");
  }
  av_frame_make_writable(v.frame);
  const std::uint8_t* src[1] = {image.rgb.data()};
  const int stride[1] = {3 * image.width};
  sws_scale(v.scale, src, stride, 0, image.height, v.frame->data, v.frame->linesize);
  v.frame->pts = v.frames++;
  v.Encode(v.frame);
}

void VideoWriter::Close() {
  Encoder& v = *encoder_;
  if (!v.open) return;
  v.open = false;
  v.Encode(nullptr);
  const int rc = av_write_trailer(v.format);
  avio_closep(&v.format->pb);
  v.Free();
  if (rc < 0) {
    std::remove(v.temp.c_str());
    throw RenderError(v.path + ": cannot finish the MP4: " + AvError(rc));
  }
  std::error_code ec;
  std::filesystem::rename(v.temp, v.path, ec);
  if (ec) {
    std::remove(v.temp.c_str());
    throw RenderInputError(v.path + ": cannot move the finished video into place (" + ec.message() +
                           ")");
  }
}

}  // namespace autoscan::render
