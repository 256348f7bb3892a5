// MP4 files as a player reads them back: frame count, size, codec.

#include "autoscan/render/video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "autoscan/render/render_errors.h"
#include "test_support.h"

namespace autoscan::render {
namespace {

struct Decoded {
  int frames = 0;
  int width = 0, height = 0;
  AVCodecID codec = AV_CODEC_ID_NONE;
  AVPixelFormat format = AV_PIX_FMT_NONE;
  AVColorPrimaries primaries = AVCOL_PRI_UNSPECIFIED;
  AVColorTransferCharacteristic transfer = AVCOL_TRC_UNSPECIFIED;
  AVColorSpace matrix = AVCOL_SPC_UNSPECIFIED;
  AVColorRange range = AVCOL_RANGE_UNSPECIFIED;
  double first_luma = -1;  // the first frame's mean Y
  int keyframes = 0;
};

// Decodes every frame of a video file with libavformat/libavcodec.
Decoded Decode(const std::string& path) {
  Decoded d;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) return d;
  avformat_find_stream_info(format, nullptr);
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  const AVCodecParameters* par = format->streams[index]->codecpar;
  d.codec = par->codec_id;
  d.width = par->width;
  d.height = par->height;
  d.format = static_cast<AVPixelFormat>(par->format);
  d.primaries = par->color_primaries;
  d.transfer = par->color_trc;
  d.matrix = par->color_space;
  d.range = par->color_range;
  const AVCodec* decoder = avcodec_find_decoder(par->codec_id);
  AVCodecContext* ctx = avcodec_alloc_context3(decoder);
  avcodec_parameters_to_context(ctx, par);
  avcodec_open2(ctx, decoder, nullptr);
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto drain = [&] {
    while (avcodec_receive_frame(ctx, frame) >= 0) {
      if (d.frames++ > 0) continue;
      double sum = 0;
      for (int y = 0; y < frame->height; ++y) {
        for (int x = 0; x < frame->width; ++x) sum += frame->data[0][y * frame->linesize[0] + x];
      }
      d.first_luma = sum / (static_cast<double>(frame->width) * frame->height);
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == index) {
      d.keyframes += (packet->flags & AV_PKT_FLAG_KEY) != 0;
      // A full decoder says EAGAIN: take its frames, then hand the packet over again.
      while (avcodec_send_packet(ctx, packet) == AVERROR(EAGAIN)) drain();
      drain();
    }
    av_packet_unref(packet);
  }
  avcodec_send_packet(ctx, nullptr);
  drain();
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&ctx);
  avformat_close_input(&format);
  return d;
}

Image Frame(int w, int h, int i) {
  Image image;
  image.width = w;
  image.height = h;
  image.rgb.assign(static_cast<std::size_t>(w) * h * 3, static_cast<std::uint8_t>(i * 8));
  return image;
}

TEST(VideoWriter, ThreeSecondsAtTenFpsDecodeToThirtyFrames) {
  test::ScratchDir dir;
  VideoWriter video(dir.Path("clip.mp4"), 160, 120, 10);
  for (int i = 0; i < 30; ++i) video.Write(Frame(160, 120, i));
  EXPECT_FALSE(
      std::filesystem::exists(dir.Path("clip.mp4")));  // only the hidden partial file so far
  video.Close();
  const Decoded d = Decode(dir.Path("clip.mp4"));
  EXPECT_EQ(d.frames, 30);
  EXPECT_EQ(d.width, 160);
  EXPECT_EQ(d.height, 120);
  EXPECT_EQ(d.codec, AV_CODEC_ID_H264);
  EXPECT_EQ(d.format, AV_PIX_FMT_YUV420P);
  std::size_t entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    entries += e.is_regular_file();
  EXPECT_EQ(entries, 1u);  // no temporary left behind
}

// Browsers play it as it loads (the index first) and show its colours as rendered: BT.709 tags,
// and pure red encoded with BT.709's matrix (limited-range Y 16 + 219 x 0.2126 = 63; BT.601's
// would be 82).
TEST(VideoWriter, StreamsFromTheStartWithBT709Colours) {
  test::ScratchDir dir;
  VideoWriter video(dir.Path("red.mp4"), 64, 64, 5);
  Image red;
  red.width = red.height = 64;
  for (int i = 0; i < 64 * 64; ++i) red.rgb.insert(red.rgb.end(), {255, 0, 0});
  for (int i = 0; i < 5; ++i) video.Write(red);
  video.Close();
  const Decoded d = Decode(dir.Path("red.mp4"));
  EXPECT_EQ(d.primaries, AVCOL_PRI_BT709);
  EXPECT_EQ(d.transfer, AVCOL_TRC_BT709);
  EXPECT_EQ(d.matrix, AVCOL_SPC_BT709);
  EXPECT_EQ(d.range, AVCOL_RANGE_MPEG);
  EXPECT_NEAR(d.first_luma, 63.0, 3.0);
  std::ifstream in(dir.Path("red.mp4"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_NE(bytes.find("moov"), std::string::npos);
  EXPECT_LT(bytes.find("moov"), bytes.find("mdat"));  // +faststart
}

// A textured frame that moves a pixel a frame: what the rate factor has to spend bits on.
Image Texture(int w, int h, int shift) {
  Image image;
  image.width = w;
  image.height = h;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const auto v = static_cast<std::uint8_t>(((x + shift) * 37 ^ y * 91) * 13);
      image.rgb.insert(image.rgb.end(), {v, static_cast<std::uint8_t>(v / 2), 80});
    }
  }
  return image;
}

std::uintmax_t ClipBytes(const std::string& path, const VideoEncoding& encoding) {
  VideoWriter video(path, 128, 96, 10, encoding);
  for (int i = 0; i < 20; ++i) video.Write(Texture(128, 96, i));
  video.Close();
  return std::filesystem::file_size(path);
}

// The rate factor trades size for quality, the keyframe spacing sets where a player can seek;
// values outside x264's ranges are refused.
TEST(VideoWriter, RateFactorAndKeyframeSpacingAreTheEncodings) {
  test::ScratchDir dir;
  EXPECT_LT(2 * ClipBytes(dir.Path("small.mp4"), {40, 10.0}),
            ClipBytes(dir.Path("fine.mp4"), {18, 10.0}));
  {
    VideoWriter video(dir.Path("keys.mp4"), 64, 64, 10, {28, 2.0});
    for (int i = 0; i < 50; ++i) video.Write(Texture(64, 64, i / 10));  // no scene cuts
    video.Close();
  }
  const Decoded d = Decode(dir.Path("keys.mp4"));
  EXPECT_EQ(d.frames, 50);
  EXPECT_EQ(d.keyframes, 3);  // frames 0, 20 and 40
  EXPECT_THROW(VideoWriter(dir.Path("a.mp4"), 64, 64, 10, {52, 10.0}), RenderInputError);
  EXPECT_THROW(VideoWriter(dir.Path("a.mp4"), 64, 64, 10, {-1, 10.0}), RenderInputError);
  EXPECT_THROW(VideoWriter(dir.Path("a.mp4"), 64, 64, 10, {28, 0.0}), RenderInputError);
  EXPECT_THROW(VideoWriter(dir.Path("a.mp4"), 64, 64, 10, {28, 10.0, "quick"}), RenderInputError);
}

TEST(VideoWriter, AWriterNeverClosedLeavesNoFile) {
  test::ScratchDir dir;
  {
    VideoWriter video(dir.Path("cut.mp4"), 64, 64, 25);
    for (int i = 0; i < 12; ++i) video.Write(Frame(64, 64, i));
    // No Close(): as when a run fails with an exception.
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(VideoWriter, CloseFinishesEveryFrameWritten) {
  test::ScratchDir dir;
  VideoWriter video(dir.Path("short.mp4"), 64, 64, 25);
  for (int i = 0; i < 12; ++i) video.Write(Frame(64, 64, i));
  video.Close();
  video.Close();  // idempotent
  EXPECT_EQ(Decode(dir.Path("short.mp4")).frames, 12);
}

TEST(VideoWriter, RejectsOddSizesBadRatesAndPaths) {
  test::ScratchDir dir;
  EXPECT_THROW(VideoWriter(dir.Path("a.mp4"), 641, 480, 10), RenderInputError);
  EXPECT_THROW(VideoWriter(dir.Path("a.mp4"), 640, 480, 0), RenderInputError);
  EXPECT_THROW(VideoWriter(dir.Path("a.avi"), 640, 480, 10), RenderInputError);
  EXPECT_THROW(VideoWriter("/nonexistent/dir/a.mp4", 640, 480, 10), RenderInputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));  // no partial files
}

}  // namespace
}  // namespace autoscan::render
