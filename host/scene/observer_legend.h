// The legend of `lookout render --observer`: what the observer's colours mean (kept points,
// culled ones, the camera's Out and frustum, the cull plane), written with the figures' stroke
// font into the observer's pixels after the readback. The GPU pass draws no text; this is the
// host's part.
#pragma once

#include "io/rgba_draw.h"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace lookout::scene {

struct LegendRect {
  uint32_t x, y, width, height;  // in the image, row 0 at the top
};

// The legend's size for an observer view of width x height pixels, or none when it would
// cover more than kLegendShare of the view's width or height (a small image keeps its pixels).
std::optional<LegendRect> observerLegendSize(uint32_t width, uint32_t height);
inline constexpr double kLegendShare = 0.45;

// Draws the legend into the columns [x0, x0 + width) of `image` (the observer's part of it), in
// the corner of that part where it hides the least: the fewest pixels not of the background (the
// colour most of the part has), a pixel of the camera's lines counting 20. Returns where it
// went, or none (as observerLegendSize).
std::optional<LegendRect> drawObserverLegend(io::RgbaImage image, uint32_t x0, uint32_t width);

// The observer's view with its legend: `observer` (width x height RGBA) copied into `scratch`,
// the legend drawn over it. Returns `scratch`.
std::span<const uint8_t> withObserverLegend(std::span<const uint8_t> observer, uint32_t width,
                                            uint32_t height, std::vector<uint8_t>& scratch);

// The colours it uses: the observer's shaders' (observer_points.vert, observer_lines.vert),
// sRGB-encoded as observer.frag writes them.
struct LegendColours {
  uint32_t kept, behind, outside, out, frustum, plane, right, up, text;
};
LegendColours observerLegendColours();

}  // namespace lookout::scene
