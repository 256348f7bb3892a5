#pragma once
/// Text drawn into finished images with the built-in 5 x 7 pixel font.

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "autoscan/render/image.h"

namespace autoscan::render {

/// Width and height of `text` in pixels: each font pixel is a scale x scale block and glyphs are
/// one font pixel apart.
int TextWidth(std::string_view text, int scale);
int TextHeight(int scale);

/// Draws `text` with its top-left corner at (x, y); clipped at the image border. Lower case draws
/// as upper case; characters the font lacks draw as '?'.
void DrawText(Image& image, int x, int y, std::string_view text, int scale,
              const Eigen::Vector3f& rgb);

/// The overlay panel: `lines` in white over a darkened box in the top-left corner. Scale 0 picks
/// one from the image height (2 at 720 px).
void DrawOverlay(Image& image, const std::vector<std::string>& lines, int scale = 0);

}  // namespace autoscan::render
