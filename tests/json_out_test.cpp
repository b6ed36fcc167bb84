// The commands' JSON writer (io/json_out.h): the layouts, both forms of numbers, escaping, and
// that nlohmann reads back what it writes.
#include "io/json_out.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace lookout::test {
namespace {

using io::Json;
using io::JsonDigits;
using io::JsonLayout;
using io::jsonText;

std::string compact(const Json& j, JsonDigits digits = JsonDigits::All17) {
  return jsonText(j, JsonLayout::Compact, digits);
}

TEST(JsonOut, CompactIsOneLineWithNoSpacesInTheOrderAdded) {
  const Json j = {{"z", 1}, {"a", {0.0, -2.5}}, {"ok", true}, {"none", nullptr}};
  EXPECT_EQ(compact(j), R"({"z":1,"a":[0,-2.5],"ok":true,"none":null})");
}

TEST(JsonOut, PrettyExpandsOnlyContainersOfContainers) {
  const Json j = {{"eye", {1.0, 2.0, 3.0}},
                  {"stats", {{"kept", 3u}, {"culled", 1u}}},
                  {"frames", {{{"frame", 1}, {"t", {0.5}}}}},
                  {"empty", Json::array()}};
  EXPECT_EQ(jsonText(j, JsonLayout::Pretty, JsonDigits::Shortest),
            "{\n"
            "  \"eye\": [1, 2, 3],\n"
            "  \"stats\": {\"kept\": 3, \"culled\": 1},\n"
            "  \"frames\": [\n"
            "    {\n"
            "      \"frame\": 1,\n"
            "      \"t\": [0.5]\n"
            "    }\n"
            "  ],\n"
            "  \"empty\": []\n"
            "}");
}

TEST(JsonOut, All17PrintsExplainsDocumentedDigits) {
  EXPECT_EQ(compact(Json{0.0, 4.4408920985006262e-16, 2.0}), "[0,4.4408920985006262e-16,2]");
  EXPECT_EQ(compact(Json{0.1, 1e300}), "[0.10000000000000001,1.0000000000000001e+300]");
  // -0 is written as it is: a caller that wants "0" normalises it, as explain does.
  EXPECT_EQ(compact(Json{-0.0}), "[-0]");
}

TEST(JsonOut, ShortestPrintsTheFewestDigitsThatRoundTrip) {
  EXPECT_EQ(compact(Json{0.1, 176.266656, 1e300, 2.0, 1e-320}, JsonDigits::Shortest),
            "[0.1,176.266656,1e+300,2,1e-320]");
}

TEST(JsonOut, BothFormsReadBackTheSameDouble) {
  const double values[] = {1.0 / 3.0, 0.70710678118654746, 5e-324, 1.7976931348623157e308};
  for (const JsonDigits digits : {JsonDigits::Shortest, JsonDigits::All17})
    for (const double v : values)
      EXPECT_EQ(Json::parse(compact(Json{v}, digits))[0].get<double>(), v) << v;
}

TEST(JsonOut, NonFiniteDoublesAreNull) {
  const Json j = {std::numeric_limits<double>::infinity(), std::nan("")};
  EXPECT_EQ(compact(j), "[null,null]");
  EXPECT_EQ(compact(j, JsonDigits::Shortest), "[null,null]");
}

TEST(JsonOut, StringsAndKeysAreEscaped) {
  const Json j = {{"a\"b", "c\\d\n\x01 \u00b0"}};
  EXPECT_EQ(compact(j), "{\"a\\\"b\":\"c\\\\d\\n\\u0001 \u00b0\"}");
  EXPECT_EQ(Json::parse(jsonText(j, JsonLayout::Pretty, JsonDigits::Shortest)), j);
}

TEST(JsonOut, IntegersKeepEveryDigit) {
  const Json j = {{"big", uint64_t(18446744073709551615u)}, {"neg", -3}};
  EXPECT_EQ(compact(j), R"({"big":18446744073709551615,"neg":-3})");
}

}  // namespace
}  // namespace lookout::test
