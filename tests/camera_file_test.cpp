// Camera files (io/camera_json.h), Tr back to R and the eye (math/view_matrix.h), an OpenCV
// extrinsic converted as docs/conventions.md says, and the orthographic projection, on the CPU.
#include "cpu/raster.h"
#include "gpu/view_settings.h"
#include "io/camera_json.h"
#include "math/camera.h"
#include "math/view_matrix.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstring>
#include <string>

namespace lookout::test {
namespace {

const double s = std::sqrt(0.5);

// The article's worked example after "look at": eye (-1, 0, 1), Out (-1/sqrt2, 0, 1/sqrt2),
// Up (0, 1, 0), Right (1/sqrt2, 0, 1/sqrt2); Tr's last column (0, 0, -sqrt 2). Written by hand.
const char* const kWorkedExample = R"({
  "format": "lookout camera 1",
  "eye": [-1, 0, 1],
  "right": [0.7071067811865476, 0, 0.7071067811865476],
  "up": [0, 1, 0],
  "out": [-0.7071067811865476, 0, 0.7071067811865476],
  "world_up": [0, 1, 0],
  "Tr": [[0.7071067811865476, 0, 0.7071067811865476, 0],
         [0, 1, 0, 0],
         [-0.7071067811865476, 0, 0.7071067811865476, -1.4142135623730951],
         [0, 0, 0, 1]],
  "projection": "perspective",
  "fov_degrees": 45,
  "near": 0.5,
  "far": 20,
  "size": [320, 200]
})";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The message parseCameraJson refuses `text` with ("" if it accepts it).
std::string refusal(const std::string& text) {
  try {
    io::parseCameraJson(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(CameraFile, ReadsTheWorkedExampleWrittenByHand) {
  const io::CameraRecord c = io::parseCameraJson(kWorkedExample);
  EXPECT_EQ(c.eye, glm::dvec3(-1, 0, 1));
  EXPECT_EQ(out(c.R), glm::dvec3(-0.7071067811865476, 0, 0.7071067811865476));
  EXPECT_EQ(right(c.R), glm::dvec3(0.7071067811865476, 0, 0.7071067811865476));
  EXPECT_FALSE(c.ortho);
  EXPECT_EQ(c.fovDegrees, 45.0);
  EXPECT_EQ(c.nearPlane, 0.5);
  EXPECT_EQ(c.farPlane, 20.0);
  EXPECT_EQ(c.width, 320u);
  EXPECT_EQ(c.height, 200u);
}

TEST(CameraFile, AWrittenCameraReadsBackBitForBit) {
  Camera cam = makeCamera({3.25, -1.5, 7}, {0.1, 0.2, -0.3}, {0, 1, 0.2});
  yaw(cam, 0.3);
  roll(cam, -0.7);
  io::CameraRecord w;
  w.R = cam.R;
  w.eye = cam.eye;
  w.worldUp = cam.worldUp;
  w.ortho = true;
  w.orthoWidth = 12.375;
  w.nearPlane = double(0.05f);  // a float, as the draw keeps it
  w.farPlane = double(333.3f);
  w.width = 17;
  w.height = 9;
  const std::string text =
      io::jsonText(io::cameraJson(w), io::JsonLayout::Pretty, io::JsonDigits::Shortest);
  const io::CameraRecord r = io::parseCameraJson(text);
  EXPECT_EQ(0, std::memcmp(&r.R, &w.R, sizeof w.R)) << text;
  EXPECT_EQ(r.eye, w.eye);
  EXPECT_EQ(r.worldUp, w.worldUp);
  EXPECT_TRUE(r.ortho);
  EXPECT_EQ(r.orthoWidth, w.orthoWidth);
  EXPECT_EQ(float(r.nearPlane), 0.05f);
  EXPECT_EQ(float(r.farPlane), 333.3f);
  EXPECT_EQ(r.width, 17u);
  EXPECT_EQ(r.height, 9u);
}

TEST(CameraFile, RefusesEachBadFieldNamingItAndTheValue) {
  const std::string ok = kWorkedExample;
  struct Case {
    std::string text, field, value;
  };
  const Case cases[] = {
      {replaced(ok, R"("eye": [-1, 0, 1],)", ""), "'eye'", "missing"},
      {replaced(ok, R"("eye": [-1, 0, 1])", R"("eye": "here")"), "'eye'", "\"here\""},
      {replaced(ok, R"("eye": [-1, 0, 1])", R"("eye": [-1, 0])"), "'eye'", "[-1,0]"},
      {replaced(ok, R"("eye": [-1, 0, 1])", R"("eye": [-1, 0, 1e999])"), "not JSON", "1e999"},
      {replaced(ok, R"("up": [0, 1, 0])", R"("up": [0, 1.01, 0])"), "right, up, out", "det"},
      {replaced(ok, R"("right": [0.7071067811865476, 0, 0.7071067811865476])",
                R"("right": [-0.7071067811865476, 0, -0.7071067811865476])"),
       "right/up/out", "det -1"},
      {replaced(ok, "-1.4142135623730951]", "-1.5]"), "'Tr'", "not at 'eye' (-1, 0, 1)"},
      {replaced(ok, "[0, 0, 0, 1]]", "[0, 0, 0.5, 1]]"), "'Tr'", "last row"},
      {replaced(ok, R"("fov_degrees": 45)", R"("fov_degrees": 180)"), "'fov_degrees'", "180"},
      {replaced(ok, R"("perspective")", R"("fisheye")"), "'projection'", "fisheye"},
      {replaced(ok, R"("perspective")", R"("orthographic")"), "'ortho_width'", "missing"},
      {replaced(ok, R"("near": 0.5)", R"("near": 30)"), "'near'", "30"},
      {replaced(ok, "[320, 200]", "[320, 0]"), "'size'", "[320,0]"},
      {replaced(ok, "[320, 200]", "[320.5, 200]"), "'size'", "320.5"},
      {replaced(ok, "lookout camera 1", "lookout camera 2"), "'format'", "camera 2"},
      {"[1, 2]", "JSON object", "[1,2]"},
      {"{\"eye\": [1,", "not JSON", "parse error"},
  };
  for (const Case& c : cases) {
    const std::string why = refusal(c.text);
    EXPECT_NE(why.find(c.field), std::string::npos) << why << "\n" << c.text;
    EXPECT_NE(why.find(c.value), std::string::npos) << why;
    EXPECT_EQ(why.find('\n'), std::string::npos) << why;
  }
}

TEST(ViewMatrix, RecoversTheWorkedExamplesEyeFromTr) {
  // After "pitch up 45": R' rows (1/sqrt2, 0, 1/sqrt2), (1/2, 1/sqrt2, -1/2), (-1/2, 1/sqrt2,
  // 1/2), Tr's last column (0, 1, -1) (the article's worked example).
  const glm::dmat4 Tr = matrixFromRows({s, 0, s, 0, 0.5, s, -0.5, 1, -0.5, s, 0.5, -1, 0, 0, 0, 1});
  const Pose p = poseFromTr(Tr, 1e-9);
  EXPECT_NEAR(p.eye.x, -1, 1e-15);
  EXPECT_NEAR(p.eye.y, 0, 1e-15);
  EXPECT_NEAR(p.eye.z, 1, 1e-15);
  EXPECT_EQ(up(p.R), glm::dvec3(0.5, s, -0.5));
  // And the point (-2, sqrt2, 2) maps to (0, 0, 2) through it.
  const glm::dvec4 v = Tr * glm::dvec4(-2, std::sqrt(2.0), 2, 1);
  EXPECT_NEAR(v.x, 0, 1e-15);
  EXPECT_NEAR(v.y, 0, 1e-15);
  EXPECT_NEAR(v.z, 2, 1e-15);
}

std::string poseRefusal(const glm::dmat4& Tr) {
  try {
    poseFromTr(Tr, 1e-6);
  } catch (const MathError& e) {
    return e.what();
  }
  return "";
}

TEST(ViewMatrix, RefusesWhatIsNotARotationPlusATranslation) {
  EXPECT_NE(poseRefusal(matrixFromRows({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1}))
                .find("last row is (0, 0, 1, 1)"),
            std::string::npos);
  EXPECT_NE(poseRefusal(matrixFromRows({2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}))
                .find("not a rotation"),
            std::string::npos);
  // A right-handed camera's rows as they are: det -1.
  EXPECT_NE(
      poseRefusal(matrixFromRows({1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1})).find("mirror"),
      std::string::npos);
  EXPECT_NE(poseRefusal(matrixFromRows({NAN, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}))
                .find("not finite"),
            std::string::npos);
  EXPECT_EQ(poseRefusal(matrixFromRows({1, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1})), "");
}

// The pixel (column, row) a view-space point covers at point size 1, by the CPU raster reference.
glm::ivec2 pixelOf(const glm::dvec3& view, const gpu::ViewSettings& settings) {
  cpu::RasterInput in;
  in.projection = gpu::projection(settings);
  in.width = settings.width;
  in.height = settings.height;
  cpu::PixelRange r{};
  EXPECT_TRUE(cpu::splatOf(glm::vec4(glm::vec3(view), 1.0f), in, r));
  EXPECT_EQ(r.x0, r.x1);
  EXPECT_EQ(r.y0, r.y1);
  return {r.x0, r.y0};
}

// docs/conventions.md, "From an OpenCV camera": p_cv = R_cv p + t (x right, y down, z forward,
// pixel (u, v) = (fx x/z + cx, fy y/z + cy)). With the data as it is, Tr = diag(-1, -1, 1, 1)
// [R_cv | t] and the image is OpenCV's mirrored left-right: pixel (W - 1 - u, v). With the
// data's x negated, Tr = diag(1, -1, 1, 1) [R_cv | t] diag(-1, 1, 1, 1) gives pixel (u, v).
TEST(ViewMatrix, AnOpenCvExtrinsicConvertedAsDocumentedPutsAPointOnThePredictedPixel) {
  const uint32_t W = 64, H = 48;
  gpu::ViewSettings view;
  view.width = W;
  view.height = H;
  view.fovYRadians = 2 * std::atan(0.75);  // fy = (H/2) / tan(fov/2) = 32
  const double f = 32, cx = (W - 1) / 2.0, cy = (H - 1) / 2.0;
  // A right-handed camera rotation: 30 degrees about the world's y, then 10 about x.
  const double a = 0.5235987755982988, b = 0.17453292519943295;
  const glm::dmat3 Ry(std::cos(a), 0, -std::sin(a), 0, 1, 0, std::sin(a), 0, std::cos(a));
  const glm::dmat3 Rx(1, 0, 0, 0, std::cos(b), std::sin(b), 0, -std::sin(b), std::cos(b));
  const glm::dmat3 Rcv = Rx * Ry;
  const glm::dvec3 t(0.3, -0.2, 4.0);
  // The world point OpenCV sees at pixel (u, v) = (40, 13), depth 5.
  const double u = 40, v = 13, z = 5;
  const glm::dvec3 pc((u - cx) * z / f, (v - cy) * z / f, z);
  const glm::dvec3 p = glm::transpose(Rcv) * (pc - t);
  ASSERT_NEAR(glm::length(Rcv * p + t - pc), 0, 1e-12);

  glm::dmat4 E(Rcv);  // [R_cv | t] with the last row 0, 0, 0, 1
  E[3] = glm::dvec4(t, 1);
  const glm::dmat4 flipXY = glm::scale(glm::dmat4(1.0), glm::dvec3(-1, -1, 1));
  const glm::dmat4 TrAsIs = flipXY * E;
  const Pose asIs = poseFromTr(TrAsIs, 1e-12);  // a rotation: det +1
  EXPECT_NEAR(glm::determinant(glm::dmat3(asIs.R)), 1, 1e-12);
  EXPECT_EQ(pixelOf(glm::dvec3(TrAsIs * glm::dvec4(p, 1)), view), glm::ivec2(W - 1 - u, v));

  const glm::dmat4 flipY = glm::scale(glm::dmat4(1.0), glm::dvec3(1, -1, 1));
  const glm::dmat4 mirrorX = glm::scale(glm::dmat4(1.0), glm::dvec3(-1, 1, 1));
  const glm::dmat4 TrMirrored = flipY * E * mirrorX;
  poseFromTr(TrMirrored, 1e-12);
  const glm::dvec3 pMirrored(-p.x, p.y, p.z);
  EXPECT_EQ(pixelOf(glm::dvec3(TrMirrored * glm::dvec4(pMirrored, 1)), view), glm::ivec2(u, v));
}

TEST(Ortho, AViewPointLandsAtColumnXOverWPlusAHalfTimesTheWidth) {
  gpu::ViewSettings view;
  view.width = 80;
  view.height = 40;
  view.orthoWidth = 50;  // 50 units wide, so 25 high
  // Pixel centres: column c at x = ((c + 0.5) / 80 - 0.5) 50, row r at y = (0.5 - (r + 0.5) /
  // 40) 25.
  for (const glm::ivec2 px :
       {glm::ivec2(0, 0), glm::ivec2(79, 39), glm::ivec2(40, 20), glm::ivec2(13, 31)}) {
    const double x = ((px.x + 0.5) / 80 - 0.5) * 50, y = (0.5 - (px.y + 0.5) / 40) * 25;
    for (const double z : {1.0, 7.0, 400.0})  // the same pixel at every depth
      EXPECT_EQ(pixelOf({x, y, z}, view), px) << x << " " << y << " " << z;
  }
  // Depth is linear in z: near -> 0, far -> 1.
  cpu::RasterInput in;
  in.projection = gpu::projection(view);
  in.width = 80;
  in.height = 40;
  cpu::PixelRange r{};
  ASSERT_TRUE(cpu::splatOf({0, 0, 250.025f, 1}, in, r));
  float depth;
  std::memcpy(&depth, &r.depthBits, 4);
  EXPECT_NEAR(depth, 0.5f, 1e-6f);
  // Nearer than --near or beyond --far: not drawn, as in perspective.
  EXPECT_FALSE(cpu::splatOf({0, 0, 0.01f, 1}, in, r));
  EXPECT_FALSE(cpu::splatOf({0, 0, 600, 1}, in, r));
  // Outside the view's sides: clipped.
  EXPECT_FALSE(cpu::splatOf({25.5f, 0, 5, 1}, in, r));
}

}  // namespace
}  // namespace lookout::test
