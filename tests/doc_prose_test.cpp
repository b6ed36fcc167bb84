// The doc test's prose rules (docs/conventions.md, "Names in the docs") on small pages written
// here: which spans name what, which sentences state an exit code, what --help lists.
#include "doc_prose.h"

#include <gtest/gtest.h>

namespace lookout::test {
namespace {

const std::vector<std::string> kSubs = {"render", "explain", "figure"};

TEST(DocProseRules, SpansOutsideFencesAreFoundWithTheirSentence) {
  const auto s = proseSentences(
      "See `lookAt()`, e.g. here. Then `a`\n```sh\n`notprose()`\n```\n<!-- `hidden()` -->\n"
      "and `b`; last.\n\n| `c()` | d |\n");
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(s[0].text, "See `lookAt()`, e.g. here.");  // "e.g." ends no sentence
  ASSERT_EQ(s[0].spans.size(), 1u);
  EXPECT_EQ(s[0].spans[0].text, "lookAt()");
  EXPECT_EQ(s[0].spans[0].line, 1u);
  // A fenced block or a comment ends a paragraph, as a blank line does; "; " ends a sentence.
  EXPECT_EQ(s[1].text, "Then `a`");
  EXPECT_EQ(s[2].text, "and `b`;");
  EXPECT_EQ(s[2].spans[0].line, 6u);
  EXPECT_EQ(s[3].text, "last.");
  EXPECT_EQ(s[4].spans[0].text, "c()");
}

TEST(DocProseRules, SpansAreClassifiedByWhatTheyName) {
  EXPECT_EQ(classifySpan("frustumSides(camera, settings, unit)", kSubs).kind, SpanKind::Function);
  EXPECT_EQ(classifySpan("cpu::classify()", kSubs).names, std::vector<std::string>{"classify"});
  EXPECT_EQ(classifySpan("PipelineRaster::recordInTarget", kSubs).names,
            (std::vector<std::string>{"PipelineRaster", "recordInTarget"}));
  EXPECT_EQ(classifySpan("glm::lookAtLH", kSubs).names, std::vector<std::string>{"lookAtLH"});
  EXPECT_EQ(classifySpan("kPointsPerSegment", kSubs).kind, SpanKind::Name);
  EXPECT_EQ(classifySpan("Drift.Million", kSubs).kind, SpanKind::Test);
  EXPECT_EQ(classifySpan("LookAtDegenerate.*", kSubs).names,
            (std::vector<std::string>{"LookAtDegenerate", "*"}));
  EXPECT_EQ(classifySpan("host/math/rotation.cpp", kSubs).kind, SpanKind::Path);
  EXPECT_EQ(classifySpan("points.frag", kSubs).kind, SpanKind::Path);
  EXPECT_EQ(classifySpan("build/x.png", kSubs).kind, SpanKind::Other);  // not a source root
  const SpanMeaning c = classifySpan("lookout render --raster pipeline --out a.png", kSubs);
  EXPECT_EQ(c.kind, SpanKind::Command);
  EXPECT_EQ(c.subcommand, "render");
  EXPECT_EQ(c.options, (std::vector<std::string>{"--raster", "--out"}));
  const SpanMeaning e = classifySpan("LOOKOUT_DEVICE=x lookout devices", kSubs);
  EXPECT_EQ(e.kind, SpanKind::Command);
  EXPECT_EQ(e.subcommand, "devices");
  EXPECT_EQ(classifySpan("explain --right-handed", kSubs).subcommand, "explain");
  EXPECT_EQ(classifySpan("--tolerance 5", kSubs).options, std::vector<std::string>{"--tolerance"});
  EXPECT_EQ(classifySpan("--stream auto|always", kSubs).kind, SpanKind::Option);
  EXPECT_EQ(classifySpan("d > t", kSubs).kind, SpanKind::Other);
  EXPECT_EQ(classifySpan("(0, 0, 1)", kSubs).kind, SpanKind::Other);
}

TEST(DocProseRules, ExitCodesAreReadFromTheProseNotFromSpans) {
  EXPECT_EQ(statedExitCodes("`lookout explain --eye 1,1,1` exits 64 with one line"),
            std::vector<int>{64});
  EXPECT_EQ(statedExitCodes("refuses it (exit 64); a missing file is exit 2"),
            (std::vector<int>{64, 2}));
  EXPECT_EQ(statedExitCodes("it prints `exit 3` and exits with 1"), std::vector<int>{1});
  EXPECT_TRUE(statedExitCodes("exiting early, 64 times").empty());
}

TEST(DocProseRules, HelpListsOptionsAndSubcommands) {
  const std::string help =
      "Usage: lookout [OPTIONS] [SUBCOMMAND]\n\nOptions:\n  -h,--help  Print this\n"
      "  --eye x,y,z  the eye; see --target\n\nSubcommands:\n  render   Cull and draw\n"
      "                  more text --not-an-option\n  gen-points  Write\n";
  EXPECT_EQ(helpOptions(help), (std::vector<std::string>{"--help", "--eye"}));
  EXPECT_EQ(helpSubcommands(help), (std::vector<std::string>{"render", "gen-points"}));
}

TEST(DocProseRules, RelativeLinksDropTheirAnchorAndSkipTheWeb) {
  const auto l =
      relativeLinks("[a](conventions.md#x) [b](https://x.org) [c](#here)\n[d](trace.md)\n");
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0].text, "conventions.md");
  EXPECT_EQ(l[1].text, "trace.md");
  EXPECT_EQ(l[1].line, 2u);
}

}  // namespace
}  // namespace lookout::test
