#include "app/cli/view_options.h"
#include "app/cli/usage_error.h"

#include "app/cli/camera_options.h"
#include "math/angles.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace lookout::app {

namespace {

void parseSize(const std::string& text, uint32_t& w, uint32_t& h) {
  unsigned long pw = 0, ph = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%lu%c%lu%c", &pw, &x, &ph, &extra) != 3 ||
      (x != 'x' && x != 'X') || pw == 0 || ph == 0 || pw > 16384 || ph > 16384)
    throw UsageError("--size: expected WxH with 1..16384 each (e.g. 1280x720), got '" + text + "'");
  w = uint32_t(pw);
  h = uint32_t(ph);
}

// --background takes the colour as it appears in the PNG (sRGB-encoded, 0..1, like a colour
// picker's value / 255); the clear colour of the sRGB attachment is linear, so decode it here.
const char* const kBackgroundProblem =
    "expected r,g,b, each 0..1 as it appears in the PNG, or transparent";

float srgbToLinear(double v) {
  return float(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
}

}  // namespace

CLI::Validator backgroundCheck() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text == "transparent") return "";
        try {
          const glm::dvec3 c = parseVec3("--background", text);
          for (int i = 0; i < 3; ++i)
            if (!(c[i] >= 0.0 && c[i] <= 1.0)) throw CLI::ValidationError("range");
        } catch (const CLI::ValidationError&) {
          return std::string(kBackgroundProblem) + ", got '" + text + "'";
        }
        return "";
      },
      "", "R,G,B");
}

namespace {

std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

gpu::ViewSettings viewSettings(const ViewArgs& args) {
  gpu::ViewSettings view;
  parseSize(args.size, view.width, view.height);
  if (!(args.fovDegrees > 0.0 && args.fovDegrees < 180.0))
    throw UsageError("--fov: expected degrees in (0, 180), got " + std::to_string(args.fovDegrees));
  if (!(args.nearPlane > 0.0 && args.farPlane > args.nearPlane))
    throw UsageError("--near/--far: expected 0 < near < far, got near " +
                     std::to_string(args.nearPlane) + ", far " + std::to_string(args.farPlane));
  // The draw keeps far in float, and a projection with far = inf draws nothing.
  if (!(args.farPlane < 3.4e38))
    throw UsageError("--far: expected a finite distance below 3.4e38 (float), got " +
                     shortNumber(args.farPlane));
  if (!(args.pointSize >= 1.0f && args.pointSize <= 64.0f))
    throw UsageError("--point-size: expected 1..64 pixels, got " + std::to_string(args.pointSize));
  if (args.orthoWidth != 0.0 && !(args.orthoWidth > 0.0 && args.orthoWidth < 3.4e38))
    throw UsageError("--ortho: expected a width W > 0 in world units, got " +
                     std::to_string(args.orthoWidth));
  view.orthoWidth = args.orthoWidth;
  view.fovYRadians = radians(args.fovDegrees);
  view.nearPlane = float(args.nearPlane);
  view.farPlane = float(args.farPlane);
  view.pointSize = args.pointSize;
  if (args.background == "transparent") {
    view.background.a = 0.0f;  // the default colour, alpha 0 where nothing is drawn
  } else if (!args.background.empty()) {
    const glm::dvec3 c = parseVec3("--background", args.background);
    view.background = glm::vec4(srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b), 1.0f);
  }
  return view;
}

}  // namespace lookout::app
