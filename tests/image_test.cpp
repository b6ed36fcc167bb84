// The host's image passes of `lookout render`'s outputs: eye-dome lighting (image/eye_dome.h),
// depth texels to view z and the 16-bit mapping (image/depth_image.h), and the 16-bit greyscale
// PNG (io/png_gray16.h), read back with libpng.
#include "image/depth_image.h"
#include "image/eye_dome.h"
#include "io/png_gray16.h"
#include "support/gray16_read.h"

#include <gtest/gtest.h>
#include <png.h>
#include <glm/ext/matrix_clip_space.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace lookout::test {
namespace {

constexpr float kNone = std::numeric_limits<float>::quiet_NaN();

std::vector<uint8_t> grey(size_t pixels, uint8_t v) {
  std::vector<uint8_t> rgba(pixels * 4, v);
  for (size_t i = 0; i < pixels; ++i) rgba[4 * i + 3] = 255;
  return rgba;
}

TEST(EyeDome, AFlatRegionIsLeftExactlyAsItWas) {
  const uint32_t w = 9, h = 7;
  std::vector<float> z(w * h, 4.0f);
  std::vector<uint8_t> rgba = grey(w * h, 200);
  const std::vector<uint8_t> before = rgba;
  image::eyeDomeLighting(rgba, z, w, h, {});
  EXPECT_EQ(rgba, before);
}

TEST(EyeDome, APixelBesideANearerOneDarkensAndTheNearerOneDoesNot) {
  // Left half at z = 8, right half at z = 4: the far pixels next to the edge have nearer
  // neighbours; the near pixels and the far pixels away from the edge do not.
  const uint32_t w = 8, h = 5;
  std::vector<float> z(w * h);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) z[y * w + x] = x < 4 ? 8.0f : 4.0f;
  std::vector<uint8_t> rgba = grey(w * h, 200);
  image::eyeDomeLighting(rgba, z, w, h, {});
  const auto r = [&](uint32_t x, uint32_t y) { return rgba[4 * (y * w + x)]; };
  // An interior edge pixel has 3 of 8 neighbours one octave (log2 8 - log2 4 = 1) nearer:
  // 200 * exp(-300 * 3 / 8), which rounds to 0.
  EXPECT_EQ(r(3, 2), uint8_t(std::lround(200 * std::exp(-300.0 * 3 / 8))));
  EXPECT_LT(r(3, 2), 200);
  EXPECT_EQ(r(2, 2), 200) << "two pixels from the edge: radius 1.4 reaches one";
  EXPECT_EQ(r(4, 2), 200) << "the nearer side is not darkened";
  EXPECT_EQ(rgba[4 * (2 * w + 3) + 3], 255) << "alpha is kept";
}

TEST(EyeDome, StrengthScalesTheResponseAndEmptyNeighboursCountNothing) {
  const uint32_t w = 3, h = 1;
  // The centre pixel's right neighbour is 1% nearer; its left one is empty.
  const std::vector<float> z = {kNone, 10.0f, 9.9f};
  for (const float strength : {0.5f, 2.0f}) {
    std::vector<uint8_t> rgba = grey(w * h, 250);
    image::eyeDomeLighting(rgba, z, w, h, {strength, 1.4f});
    const double response = (std::log2(10.0) - std::log2(double(9.9f))) / 8;
    EXPECT_EQ(rgba[4], uint8_t(std::lround(250 * std::exp(-300.0 * strength * response))));
    EXPECT_EQ(rgba[0], 250) << "an empty pixel is not shaded";
  }
}

TEST(DepthImage, TexelsInvertThePerspectiveDepth) {
  // glm's perspectiveLH_ZO depth: d = far (z - near) / (z (far - near)).
  const float n = 0.5f, f = 50.0f;
  const glm::mat4 P = glm::perspectiveLH_ZO(1.0f, 1.5f, n, f);
  const std::vector<double> zs = {0.75, 2.0, 10.0, 49.0};
  std::vector<uint32_t> f32, d24;
  for (const double z : zs) {
    const float d = float(f * (z - n) / (z * (f - n)));
    uint32_t bits;
    std::memcpy(&bits, &d, 4);
    f32.push_back(bits);
    d24.push_back(0xAB000000u | uint32_t(std::lround(double(d) * 16777215.0)));  // top 8 undefined
  }
  const float one = 1.0f;
  uint32_t oneBits;
  std::memcpy(&oneBits, &one, 4);
  f32.push_back(oneBits);
  d24.push_back(0x00FFFFFFu);
  const std::vector<float> a = image::viewDepths(f32, false, P);
  const std::vector<float> b = image::viewDepths(d24, true, P);
  for (size_t i = 0; i < zs.size(); ++i) {
    EXPECT_NEAR(a[i], zs[i], 1e-5 * zs[i] * zs[i]) << zs[i];
    EXPECT_NEAR(b[i], zs[i], 1e-4 * zs[i] * zs[i]) << zs[i];
  }
  EXPECT_TRUE(std::isnan(a.back()));
  EXPECT_TRUE(std::isnan(b.back()));
}

TEST(DepthImage, ValuesAreLinearBetweenTheNearestAndTheFarthestPixel) {
  const std::vector<float> z = {kNone, 2.0f, 6.0f, 4.0f, 2.0000305f};
  const image::DepthImage d = image::quantizeDepths(z);
  EXPECT_EQ(d.drawn, 4u);
  EXPECT_EQ(d.nearZ, 2.0);
  EXPECT_EQ(d.farZ, 6.0);
  EXPECT_EQ(d.values, (std::vector<uint16_t>{0, 1, 65535, 32768, 1 + 0}));
  // 2.0000305 is half a step (4 / 65534 / 2) above near: it rounds to one of the two values.
  for (size_t i = 1; i < z.size(); ++i)
    EXPECT_NEAR(image::depthOfValue(d.values[i], d.nearZ, d.farZ), z[i], 4.0 / 65534 / 2 + 1e-9);
  EXPECT_TRUE(std::isnan(image::depthOfValue(0, d.nearZ, d.farZ)));
  EXPECT_EQ(image::depthMappingText(2.0, 6.0),
            "z = 2 + (v - 1) * (6 - 2) / 65534 along Out; v = 0: nothing drawn");
}

TEST(DepthImage, OneDepthOrNothingDrawn) {
  const image::DepthImage one = image::quantizeDepths(std::vector<float>{kNone, 3.5f, 3.5f});
  EXPECT_EQ(one.values, (std::vector<uint16_t>{0, 1, 1}));
  EXPECT_EQ(one.nearZ, 3.5);
  EXPECT_EQ(one.farZ, 3.5);
  const image::DepthImage none = image::quantizeDepths(std::vector<float>{kNone, kNone});
  EXPECT_EQ(none.values, (std::vector<uint16_t>{0, 0}));
  EXPECT_EQ(none.drawn, 0u);
}

TEST(Gray16Png, LibpngReadsBackTheSamplesAndTheText) {
  const std::vector<uint16_t> values = {0, 1, 0x1234, 0xFFFF, 32768, 7};
  const io::PngText texts[2] = {{"depth_near", "1.25"}, {"Comment", "z = ..."}};
  const Gray16 g = readGray16(io::encodeGray16Png(values, 3, 2, texts));
  EXPECT_EQ(g.width, 3u);
  EXPECT_EQ(g.height, 2u);
  EXPECT_EQ(g.bitDepth, 16);
  EXPECT_EQ(g.colorType, PNG_COLOR_TYPE_GRAY);
  EXPECT_EQ(g.values, values);
  EXPECT_EQ(g.texts.at("depth_near"), "1.25");
  EXPECT_EQ(g.texts.at("Comment"), "z = ...");
}

TEST(Gray16Png, TheHeaderIsAsTheSpecWritesIt) {
  const std::vector<uint8_t> png = io::encodeGray16Png(std::vector<uint16_t>{5}, 1, 1);
  const uint8_t expected[] = {
      137, 80, 78, 71, 13,  10,  26,  10,  // signature
      0,   0,  0,  13, 'I', 'H', 'D', 'R', 0, 0, 0,
      1,   0,  0,  0,  1,   16,  0,   0,   0, 0};  // 16 bits, greyscale, deflate, filter 0, no
                                                   // interlace
  ASSERT_GE(png.size(), sizeof expected);
  EXPECT_EQ(std::vector<uint8_t>(png.begin(), png.begin() + sizeof expected),
            std::vector<uint8_t>(expected, expected + sizeof expected));
  EXPECT_THROW(io::encodeGray16Png(std::vector<uint16_t>{1, 2}, 1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace lookout::test
