#include "autoscan/render/overlay.h"

#include <algorithm>
#include <cmath>

#include "bitmap_font.h"

namespace autoscan::render {
namespace {

void Blend(Image& image, int x, int y, const Eigen::Vector3f& rgb, float alpha) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
  std::uint8_t* px = &image.rgb[(static_cast<std::size_t>(y) * image.width + x) * 3];
  for (int k = 0; k < 3; ++k) {
    const float target = 255.0f * std::clamp(rgb[k], 0.0f, 1.0f);
    px[k] = static_cast<std::uint8_t>(std::lround((1.0f - alpha) * px[k] + alpha * target));
  }
}

}  // namespace

int TextWidth(std::string_view text, int scale) {
  if (text.empty()) return 0;
  return static_cast<int>(text.size()) * (detail::kGlyphWidth + 1) * scale - scale;
}

int TextHeight(int scale) { return detail::kGlyphHeight * scale; }

void DrawText(Image& image, int x, int y, std::string_view text, int scale,
              const Eigen::Vector3f& rgb) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const detail::Glyph& g = detail::GlyphOf(text[i]);
    const int x0 = x + static_cast<int>(i) * (detail::kGlyphWidth + 1) * scale;
    for (int row = 0; row < detail::kGlyphHeight; ++row) {
      for (int col = 0; col < detail::kGlyphWidth; ++col) {
        if ((g[static_cast<std::size_t>(row)] & (1u << (4 - col))) == 0) continue;
        for (int dy = 0; dy < scale; ++dy) {
          for (int dx = 0; dx < scale; ++dx) {
            Blend(image, x0 + col * scale + dx, y + row * scale + dy, rgb, 1.0f);
          }
        }
      }
    }
  }
}

void DrawOverlay(Image& image, const std::vector<std::string>& lines, int scale) {
  if (lines.empty()) return;
  if (scale <= 0) scale = std::max(1, image.height / 360);
  const int margin = 4 * scale, line_step = TextHeight(scale) + 3 * scale;
  int width = 0;
  for (const std::string& line : lines) width = std::max(width, TextWidth(line, scale));
  const int box_w = width + 2 * margin;
  const int box_h = static_cast<int>(lines.size()) * line_step - 3 * scale + 2 * margin;
  for (int y = margin; y < margin + box_h; ++y) {
    for (int x = margin; x < margin + box_w; ++x) Blend(image, x, y, {0, 0, 0}, 0.55f);
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    DrawText(image, 2 * margin, 2 * margin + static_cast<int>(i) * line_step, lines[i], scale,
             {1, 1, 1});
  }
}

}  // namespace autoscan::render
