// The article's figures as scenes (scene/figures.h) and their labels' stroke font: what is
// drawn comes from the article's camera, fits the observer's line buffer, uses only the line
// colours the observer's shader knows, and the command refuses an unknown name. The pictures
// themselves are compared by the docs test (docs/walkthrough.md draws each).
#include "scene/figures.h"
#include "gpu/observer_pass.h"
#include "math/rotation.h"
#include "scene/figure_layout.h"
#include "scene/stroke_font.h"
#include "shared.h"
#include "support/run_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

namespace lookout::test {
namespace {

TEST(StrokeFont, XIsTwoCrossingStrokesOnTheGlyphGrid) {
  std::vector<glm::dvec3> v;
  scene::strokeText(v, "X", glm::dvec3(10, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0));
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0], glm::dvec3(10, 0, 0));
  EXPECT_EQ(v[1], glm::dvec3(14, 6, 0));
  EXPECT_EQ(v[2], glm::dvec3(10, 6, 0));
  EXPECT_EQ(v[3], glm::dvec3(14, 0, 0));
}

TEST(StrokeFont, TheNextGlyphStartsOneAdvanceOnAndLowerCaseIsUpperCase) {
  std::vector<glm::dvec3> a, b;
  scene::strokeText(a, "xx", glm::dvec3(0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0));
  scene::strokeText(b, "X", glm::dvec3(scene::kGlyphAdvance, 0, 0), glm::dvec3(1, 0, 0),
                    glm::dvec3(0, 1, 0));
  ASSERT_EQ(a.size(), 8u);
  EXPECT_EQ(std::vector<glm::dvec3>(a.begin() + 4, a.end()), b);
  EXPECT_EQ(scene::strokeTextWidth("xx"), scene::kGlyphAdvance + scene::kGlyphWidth);
}

// The radius r is not the matrix R: a lower case glyph of its own.
TEST(StrokeFont, LowerCaseRHasItsOwnGlyph) {
  std::vector<glm::dvec3> lower, upper;
  scene::strokeText(lower, "r", glm::dvec3(0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0));
  scene::strokeText(upper, "R", glm::dvec3(0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0));
  EXPECT_NE(lower, upper);
  ASSERT_FALSE(lower.empty());
  for (const glm::dvec3& v : lower) EXPECT_LE(v.y, 4.0);  // x-height: below the capitals' 6
}

TEST(StrokeFont, ACharacterWithoutAGlyphIsABoxAndASpaceIsNothing) {
  std::vector<glm::dvec3> v;
  scene::strokeText(v, "~", glm::dvec3(0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0));
  EXPECT_EQ(v.size(), 8u);  // four sides
  v.clear();
  scene::strokeText(v, " ", glm::dvec3(0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0));
  EXPECT_TRUE(v.empty());
}

TEST(Figures, EachFitsTheObserversLinesAndUsesItsColours) {
  for (const std::string& name : scene::figureNames()) {
    const scene::FigureScene f = scene::makeFigure(name, 1.6);
    EXPECT_EQ(f.name, name);
    EXPECT_FALSE(f.caption.empty()) << name;
    EXPECT_GT(f.lines.size(), 20u) << name;
    EXPECT_EQ(f.lines.size() % 2, 0u) << name;
    EXPECT_LE(f.lines.size(), gpu::ObserverPass::kMaxLineVertices) << name;
    for (const glm::vec4& v : f.lines) {
      const uint32_t kind = uint32_t(v.w) & ~gpu::kObserverLineDim;
      EXPECT_LE(kind, gpu::kObserverLineAccent) << name;
      EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)) << name;
    }
  }
}

// Every figure is of the article's example: the eye at (-1, 0, 1), Out toward (-2, 0, 2).
TEST(Figures, AreDrawnForTheArticlesCamera) {
  for (const std::string& name : scene::figureNames()) {
    const scene::FigureScene f = scene::makeFigure(name, 1.6);
    if (name == "rotations") continue;  // three frames apart, each R of the article's camera
    EXPECT_NEAR(glm::length(f.camera.eye - glm::dvec3(-1, 0, 1)), 0, 1e-12) << name;
    // Before the pitch (Figures 1, 2, 4, 10) or after it (3, 5, 6-9, 11).
    const bool before = name == "axes" || name == "views" || name == "example";
    EXPECT_NEAR(out(f.camera.R).x, before ? -1 / std::sqrt(2.0) : -0.5, 1e-12) << name;
  }
}

// The camera options turn a figure around: a given camera replaces the article's, and every
// line and point stays finite.
TEST(Figures, AGivenCameraReplacesTheArticles) {
  const Camera given = makeCamera({2, 1, 0}, {2, 1, 5});
  for (const std::string& name : scene::figureNames()) {
    if (name == "buffers") {  // a diagram, not geometry: no camera to give it
      EXPECT_THROW(scene::makeFigure(name, 1.6, given), std::invalid_argument);
      continue;
    }
    const scene::FigureScene f = scene::makeFigure(name, 1.6, given);
    EXPECT_EQ(f.camera.eye, given.eye) << name;
    // look-up draws the given camera looking up 45 degrees, as Figure 3 does the article's.
    const glm::dvec3 expected =
        name == "look-up" ? glm::dvec3(0, std::sqrt(0.5), std::sqrt(0.5)) : glm::dvec3(0, 0, 1);
    EXPECT_NEAR(glm::length(out(f.camera.R) - expected), 0, 1e-12) << name;
    for (const glm::vec4& v : f.lines)
      EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)) << name;
  }
}

// The checker the next test relies on, on a scene worked by hand: an observer at the origin
// looking down +Z (Right = +X, Up = +Y), a label box 4 x 1 at depth 10 from (0, 0, 10).
TEST(FigureLayout, ALineThroughALabelIsReportedAndOneBesideItOrBehindIsNot) {
  scene::FigureScene f;
  f.name = "hand";
  f.observer = makeCamera({0, 0, 0}, {0, 0, 1});
  f.labels.push_back({"BOX", {0, 0, 10}, {4, 0, 0}, {0, 1, 0}, 0, 0});
  const auto crossings = [&](glm::vec3 a, glm::vec3 b) {
    f.lines = {glm::vec4(a, 6), glm::vec4(b, 6)};
    return scene::labelCrossings(f);
  };
  EXPECT_EQ(crossings({2, -1, 10}, {2, 2, 10}),
            std::vector<std::string>{"hand: 'BOX' is crossed by a line of colour 6"});
  // Deeper but on the same line of sight: (2, 0.5, 10) seen from (4, 1, 20).
  EXPECT_EQ(crossings({4, 1, 20}, {4, 1, 30}).size(), 1u);
  EXPECT_TRUE(crossings({5, -1, 10}, {5, 2, 10}).empty());         // 1 to the right of the box
  EXPECT_TRUE(crossings({2, 1.2f, 10}, {3, 1.2f, 10}).empty());    // above it, past the margin
  EXPECT_TRUE(crossings({2, 0.5f, -10}, {3, 0.5f, -10}).empty());  // behind the observer
  // Inside an image of aspect 1.6 at 30 degrees: x/z up to 0.268 * 1.6 = 0.43, so 0.4 fits.
  f.fovYDegrees = 30;
  EXPECT_TRUE(scene::labelsOutside(f, 1.6).empty());
  EXPECT_EQ(scene::labelsOutside(f, 1.4).size(), 1u);  // 0.375 < 0.4: past the right edge
}

// Labels are placed where no line is (FigureBuilder::labelClear): every label of these figures
// is clear of every line not its own, with a margin, and inside the image, at the docs' size.
TEST(Figures, TheirLabelsCrossNoLineAndStayInTheImage) {
  for (const char* name : {"sphere", "new-axes"}) {
    const scene::FigureScene f = scene::makeFigure(name, 800.0 / 500.0);
    EXPECT_GT(f.labels.size(), 4u) << name;
    EXPECT_EQ(scene::labelCrossings(f), std::vector<std::string>{}) << name;
    EXPECT_EQ(scene::labelsOutside(f, 800.0 / 500.0), std::vector<std::string>{}) << name;
  }
}

// Figure 5's circle (through the eye about the origin, radius sqrt2 in the XZ plane) is drawn
// by new-axes, and no longer by axes (Figures 1 and 2).
TEST(Figures, TheCircleOfFigure5IsNewAxesAlone) {
  const auto onCircle = [](const scene::FigureScene& f) {
    size_t n = 0;
    for (size_t i = 0; i + 1 < f.lines.size(); i += 2) {
      bool both = true;
      for (const glm::vec4& v : {f.lines[i], f.lines[i + 1]})
        both = both && std::abs(v.y) < 1e-6 &&
               std::abs(std::hypot(double(v.x), double(v.z)) - std::sqrt(2.0)) < 1e-5;
      n += both;
    }
    return n;
  };
  EXPECT_GE(onCircle(scene::makeFigure("new-axes", 1.6)), 72u);
  EXPECT_EQ(onCircle(scene::makeFigure("axes", 1.6)), 0u);
}

TEST(Figures, AnUnknownNameNamesTheFigures) {
  try {
    scene::makeFigure("teapot", 1.6);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "expected one of axes, look-up, views, new-axes, up, rotations, distance, sphere, "
                 "example, verified, buffers, got 'teapot'");
  }
}

TEST(Figures, TheCommandRefusesAnUnknownNameWithUsageAndWritesNothing) {
  const std::filesystem::path out = std::filesystem::path(LOOKOUT_TEST_OUT) / "figure-nope.png";
  std::filesystem::remove(out);
  const CommandResult r = runCommand("figure teapot --out " + out.string());
  EXPECT_EQ(r.exitCode, 64) << r.err;
  EXPECT_EQ(r.err,
            "lookout: figure: expected one of axes, look-up, views, new-axes, up, rotations, "
            "distance, sphere, example, verified, buffers, got 'teapot'\n");
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace lookout::test
