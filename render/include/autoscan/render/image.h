#pragma once
/// RGB images and PNG files.

#include <cstdint>
#include <string>
#include <vector>

namespace autoscan::render {

/// 8-bit RGB, rows from the top.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // size width * height * 3
  const std::uint8_t* At(int x, int y) const {
    return &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
  }
};

/// Writes a PNG atomically (temp file, then rename) with a tEXt entry per (key, value).
/// Throws RenderInputError when the path cannot be written.
void WritePng(const Image& image, const std::string& path,
              const std::vector<std::pair<std::string, std::string>>& text = {});

/// Reads an 8-bit RGB or RGBA PNG. Throws RenderInputError for a missing or malformed file.
Image ReadPng(const std::string& path);

}  // namespace autoscan::render
