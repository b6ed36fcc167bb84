// Labels for the figures (scene/figures.h) as line segments, so the renderer that draws the
// figure's vectors draws its words too: a stroke font of capitals, digits and a few signs on a
// 4 x 6 grid, each glyph a few polylines.
#pragma once

#include <glm/glm.hpp>

#include <string_view>
#include <vector>

namespace lookout::scene {

// The glyph grid: a glyph is kGlyphWidth wide and kGlyphHeight high; the next one starts
// kGlyphAdvance further on.
inline constexpr double kGlyphWidth = 4, kGlyphHeight = 6, kGlyphAdvance = 6;

// Appends `text` as LINE_LIST segments (pairs of points) to `out`: the glyph grid's x along
// `across`, its y along `upward`, one grid unit = the length of those vectors, the text's lower
// left corner at `at`. Letters are upper case (lower case is drawn as upper case); a character
// the font does not have is drawn as a box, so a missing glyph shows.
void strokeText(std::vector<glm::dvec3>& out, std::string_view text, const glm::dvec3& at,
                const glm::dvec3& across, const glm::dvec3& upward);

// The width of `text` in grid units (the last glyph's advance not counted).
double strokeTextWidth(std::string_view text);

}  // namespace lookout::scene
