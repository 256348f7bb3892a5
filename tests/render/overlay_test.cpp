// The bitmap font and the overlay panel, on plain images (no GL needed).

#include "autoscan/render/overlay.h"

#include <gtest/gtest.h>

#include "../../render/src/bitmap_font.h"

namespace autoscan::render {
namespace {

Image Blank(int w, int h) {
  Image image;
  image.width = w;
  image.height = h;
  image.rgb.assign(static_cast<std::size_t>(w) * h * 3, 0);
  return image;
}

bool Lit(const Image& image, int x, int y) { return image.At(x, y)[0] == 255; }

TEST(BitmapFont, OneDrawsItsStemAndFoot) {
  Image image = Blank(10, 10);
  DrawText(image, 0, 0, "1", 1, {1, 1, 1});
  for (int y = 0; y < 7; ++y) EXPECT_TRUE(Lit(image, 2, y)) << y;   // the stem, column 2
  for (int x = 1; x <= 3; ++x) EXPECT_TRUE(Lit(image, x, 6)) << x;  // the foot
  EXPECT_FALSE(Lit(image, 0, 0));
  EXPECT_FALSE(Lit(image, 4, 3));
  EXPECT_FALSE(Lit(image, 2, 7));  // nothing below the 7 rows
}

TEST(BitmapFont, EveryGlyphIsDistinctAndLowerCaseDrawsAsUpper) {
  const std::string chars = " 0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ.,:;-+=_/%()[]'\"!?#*<>|";
  for (std::size_t i = 0; i < chars.size(); ++i) {
    EXPECT_TRUE(detail::HasGlyph(chars[i])) << chars[i];
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_NE(detail::GlyphOf(chars[i]), detail::GlyphOf(chars[j]))
          << chars[i] << " and " << chars[j];
    }
  }
  EXPECT_EQ(detail::GlyphOf('m'), detail::GlyphOf('M'));
  EXPECT_FALSE(detail::HasGlyph('~'));
  EXPECT_EQ(detail::GlyphOf('~'), detail::GlyphOf('?'));
}

TEST(BitmapFont, ScaleMakesBlocksAndTextIsClippedAtTheBorder) {
  Image image = Blank(20, 20);
  DrawText(image, 0, 0, "1", 3, {1, 0, 0});
  for (int dy = 0; dy < 3; ++dy)
    for (int dx = 0; dx < 3; ++dx) EXPECT_TRUE(Lit(image, 6 + dx, 18 + dy - 3)) << dx << dy;
  EXPECT_EQ(image.At(7, 10)[1], 0);  // drawn red
  EXPECT_EQ(TextWidth("12", 3), 2 * 6 * 3 - 3);
  EXPECT_EQ(TextHeight(3), 21);
  Image small = Blank(4, 4);
  DrawText(small, -3, -3, "WWW", 2, {1, 1, 1});  // would crash if not clipped
  DrawText(small, 3, 3, "W", 2, {1, 1, 1});
  EXPECT_TRUE(Lit(small, 3, 3));
}

TEST(Overlay, DarkensAPanelSizedToTheLongestLine) {
  Image image = Blank(400, 200);
  for (auto& v : image.rgb) v = 200;
  DrawOverlay(image, {"SHORT", "A LONGER LINE"}, 2);
  const int margin = 8;
  const int panel_right = margin + TextWidth("A LONGER LINE", 2) + 2 * margin;
  EXPECT_LT(image.At(margin + 1, margin + 1)[0], 100);       // darkened
  EXPECT_LT(image.At(panel_right - 2, margin + 1)[0], 100);  // the panel reaches the long line
  EXPECT_EQ(image.At(panel_right + 2, margin + 1)[0], 200);  // and stops after it
  EXPECT_EQ(image.At(300, 150)[0], 200);
  Image untouched = Blank(50, 50);
  DrawOverlay(untouched, {});
  EXPECT_EQ(untouched.rgb, Blank(50, 50).rgb);
}

}  // namespace
}  // namespace autoscan::render
