// The observer's legend (scene/observer_legend.h), drawn on the host into the observer's pixels:
// the colours it shows are the ones the observer's shaders draw (computed here from the shaders'
// linear values with the sRGB formula), it draws only inside the box it reports, it goes to the
// corner that hides the least, and the command's observer views carry it.
#include "scene/observer_legend.h"
#include "io/png_write.h"
#include "support/run_command.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

// sRGB bytes of a linear colour, from IEC 61966-2-1 (not the code under test).
uint32_t srgb(double r, double g, double b) {
  const auto e = [](double c) {
    const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
    return uint32_t(std::lround(s * 255));
  };
  return e(r) | e(g) << 8 | e(b) << 16 | 0xffu << 24;
}

const uint32_t kBackground = srgb(0.004, 0.004, 0.012);  // ViewSettings' default background

std::vector<uint8_t> filled(uint32_t w, uint32_t h, uint32_t rgba) {
  std::vector<uint8_t> v(size_t(w) * h * 4);
  for (size_t i = 0; i < v.size(); ++i) v[i] = uint8_t(rgba >> (8 * (i % 4)));
  return v;
}

uint32_t at(const std::vector<uint8_t>& v, uint32_t w, uint32_t x, uint32_t y) {
  const uint8_t* p = v.data() + (size_t(y) * w + x) * 4;
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

TEST(ObserverLegend, ItsColoursAreTheObserverShadersColours) {
  const scene::LegendColours c = scene::observerLegendColours();
  EXPECT_EQ(c.kept, srgb(1.0, 0.42, 0.04));      // observer_points.vert: kept
  EXPECT_EQ(c.behind, srgb(0.015, 0.07, 0.55));  // behind
  EXPECT_EQ(c.outside, srgb(0.2, 0.05, 0.25));   // beyond far / outside a side
  EXPECT_EQ(c.out, srgb(0.3, 1.0, 0.15));        // observer_lines.vert: Out
  EXPECT_EQ(c.frustum, srgb(0.9, 0.9, 0.9));
  EXPECT_EQ(c.plane, srgb(0.3, 0.55, 1.0));
  EXPECT_EQ(c.right, srgb(1.0, 0.15, 0.15));
  EXPECT_EQ(c.up, srgb(0.2, 0.9, 1.0));
}

TEST(ObserverLegend, DrawsEachColourInsideItsBoxAndNothingOutside) {
  const uint32_t w = 640, h = 360;
  std::vector<uint8_t> image = filled(w, h, kBackground);
  const auto box = scene::drawObserverLegend({image, w, h}, 0, w);
  ASSERT_TRUE(box);
  // The top left corner on an empty picture, a margin in: capitals 2.5% of 360 = 9 pixels high,
  // the margin 0.6 of that, 5.4, whole pixels.
  EXPECT_EQ(box->x, 5u);
  EXPECT_EQ(box->y, 5u);
  std::set<uint32_t> inside;
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      const bool in =
          x >= box->x && x < box->x + box->width && y >= box->y && y < box->y + box->height;
      if (in)
        inside.insert(at(image, w, x, y));
      else
        ASSERT_EQ(at(image, w, x, y), kBackground) << x << ", " << y;
    }
  const scene::LegendColours c = scene::observerLegendColours();
  for (const uint32_t colour :
       {c.kept, c.behind, c.outside, c.out, c.frustum, c.plane, c.right, c.up, c.text})
    EXPECT_TRUE(inside.count(colour)) << std::hex << colour;
}

TEST(ObserverLegend, GoesToTheCornerThatHidesTheLeast) {
  const uint32_t w = 640, h = 360;
  std::vector<uint8_t> image = filled(w, h, kBackground);
  // Points over the whole left half: the legend goes right, on top.
  for (uint32_t y = 0; y < h; y += 3)
    for (uint32_t x = 0; x < w / 2; x += 3) image[(size_t(y) * w + x) * 4] = 200;
  const auto box = scene::drawObserverLegend({image, w, h}, 0, w);
  ASSERT_TRUE(box);
  EXPECT_GE(box->x, w / 2);
  EXPECT_EQ(box->y, 5u);
  // A frustum line across the top right: fewer pixels than the points, but the camera's lines
  // weigh more. The legend goes bottom right.
  image = filled(w, h, kBackground);
  for (uint32_t y = 0; y < h; y += 3)
    for (uint32_t x = 0; x < w / 2; x += 3) image[(size_t(y) * w + x) * 4] = 200;
  const uint32_t frustum = scene::observerLegendColours().frustum;
  for (uint32_t x = w / 2; x < w; ++x)
    for (int c = 0; c < 4; ++c) image[(size_t(40) * w + x) * 4 + c] = uint8_t(frustum >> (8 * c));
  const auto low = scene::drawObserverLegend({image, w, h}, 0, w);
  ASSERT_TRUE(low);
  EXPECT_GE(low->x, w / 2);
  EXPECT_GT(low->y, h / 2);
}

TEST(ObserverLegend, ASmallViewKeepsItsPixels) {
  const uint32_t w = 320, h = 180;
  EXPECT_FALSE(scene::observerLegendSize(w, h));
  const std::vector<uint8_t> before = filled(w, h, kBackground);
  std::vector<uint8_t> image = before;
  EXPECT_FALSE(scene::drawObserverLegend({image, w, h}, 0, w));
  EXPECT_EQ(image, before);
}

// Side by side, the legend is the observer's: the camera's half keeps every byte.
TEST(ObserverLegend, SideBySideDrawsInTheObserversHalfOnly) {
  const uint32_t w = 640, h = 360;
  std::vector<uint8_t> image = filled(2 * w, h, kBackground);
  const auto box = scene::drawObserverLegend({image, 2 * w, h}, w, w);
  ASSERT_TRUE(box);
  EXPECT_GE(box->x, w);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) ASSERT_EQ(at(image, 2 * w, x, y), kBackground);
}

// The command's observer view: the legend's words are there (the text's white is no colour the
// observer draws), and the kept and behind points are drawn in the legend's colours.
TEST(ObserverLegend, TheObserverViewOfRenderHasIt) {
  const fs::path dir = fs::path(LOOKOUT_TEST_OUT) / "observer_legend";
  fs::create_directories(dir);
  const CommandResult r =
      runCommand("render --scene cloud:20000 --observer --size 480x270 --out o.png", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const io::PngImage png = io::readPng((dir / "o.png").string());
  ASSERT_EQ(png.width, 480u);
  const scene::LegendColours c = scene::observerLegendColours();
  size_t text = 0, kept = 0, behind = 0;
  for (uint32_t y = 0; y < png.height; ++y)
    for (uint32_t x = 0; x < png.width; ++x) {
      const uint32_t p = at(png.rgba, png.width, x, y);
      text += p == c.text;
      kept += p == c.kept;
      behind += p == c.behind;
    }
  EXPECT_GT(text, 300u);
  EXPECT_GT(kept, 1000u);  // far more than the legend's own swatch
  EXPECT_GT(behind, 1000u);
}

}  // namespace
}  // namespace lookout::test
