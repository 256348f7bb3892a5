#include <png.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "autoscan/render/image.h"
#include "autoscan/render/render_errors.h"

namespace autoscan::render {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f != nullptr) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

}  // namespace

void WritePng(const Image& image, const std::string& path,
              const std::vector<std::pair<std::string, std::string>>& text) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw RenderError(path + ": image of " + std::to_string(image.width) + " x " +
                      std::to_string(image.height) + " has no pixels to write");
  }
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  {
    File file(std::fopen(temp.c_str(), "wb"));
    if (!file) {
      throw RenderInputError(path + ": cannot write (" + std::strerror(errno) +
                             "); check that the folder exists and is writable");
    }
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, &info);
      std::remove(temp.c_str());
      throw RenderError(path + ": libpng failed while writing");
    }
    png_init_io(png, file.get());
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
                 static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    std::vector<png_text> entries(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
      entries[i].compression = PNG_TEXT_COMPRESSION_NONE;
      entries[i].key = const_cast<char*>(text[i].first.c_str());
      entries[i].text = const_cast<char*>(text[i].second.c_str());
    }
    if (!entries.empty()) png_set_text(png, info, entries.data(), static_cast<int>(entries.size()));
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y) {
      png_write_row(png, const_cast<png_bytep>(image.At(0, y)));
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw RenderInputError(path + ": cannot move the finished file into place (" + ec.message() +
                           ")");
  }
}

Image ReadPng(const std::string& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) throw RenderInputError(path + ": PNG file not found");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw RenderInputError(path + ": not a readable PNG file");
  }
  png_init_io(png, file.get());
  png_read_info(png, info);
  png_set_strip_16(png);
  png_set_palette_to_rgb(png);
  png_set_strip_alpha(png);
  png_set_gray_to_rgb(png);
  png_read_update_info(png, info);
  Image image;
  image.width = static_cast<int>(png_get_image_width(png, info));
  image.height = static_cast<int>(png_get_image_height(png, info));
  image.rgb.resize(static_cast<std::size_t>(image.width) * image.height * 3);
  for (int y = 0; y < image.height; ++y)
    png_read_row(png, &image.rgb[static_cast<std::size_t>(y) * image.width * 3], nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

}  // namespace autoscan::render
