#include "scene/stroke_font.h"

#include <cctype>
#include <string>

namespace lookout::scene {

namespace {

// Each glyph: polylines separated by spaces, each a run of grid points written as two digits
// "xy" (x 0..4 to the right, y 0..6 up). "0046 0640" is X: (0,0)-(4,6) and (0,6)-(4,0).
// clang-format off
const char* glyph(char c) {
  switch (c) {
    case 'A': return "002640 1333";
    case 'B': return "00063645443303 3342413000";
    case 'C': return "4536160501103041";
    case 'D': return "00062644422000";
    case 'E': return "40000646 0333";
    case 'F': return "000646 0333";
    case 'G': return "45361605011030414323";
    case 'H': return "0006 4046 0343";
    case 'I': return "1636 2620 1030";
    case 'J': return "0110304146";
    case 'K': return "0006 4602 1340";
    case 'L': return "060040";
    case 'M': return "0006234640";
    case 'N': return "00064046";
    case 'O': return "100105163645413010";
    case 'P': return "00063645443303";
    case 'Q': return "100105163645413010 2240";
    case 'R': return "00063645443303 2340";
    case 'S': return "453616050413334241301001";
    case 'T': return "0646 2620";
    case 'U': return "060110304146";
    case 'V': return "062046";
    case 'W': return "0610233046";
    case 'X': return "0046 0640";
    case 'Y': return "062346 2320";
    case 'Z': return "06460040";
    case '0': return "100105163645413010 1445";
    case '1': return "152620 1030";
    case '2': return "05163645440040";
    case '3': return "0516364544334241301001 1333";
    case '4': return "30360242";
    case '5': return "4606033342413000";
    case '6': return "4536160501103041423303";
    case '7': return "064610";
    case '8': return "13040516364544331302011030414233";
    case '9': return "0110304145361605041343";
    case '-': return "1333";
    case '+': return "0343 2125";
    case '_': return "0040";
    case '=': return "1232 1434";
    case '<': return "351331";
    case '>': return "153311";
    case '.': return "2021";
    case ',': return "2110";
    case '(': return "36252130";
    case ')': return "16252110";
    case '/': return "0046";
    case ':': return "2223 2425";
    case '\'': return "0604";
    case 'r': return "1014 13243443";  // lower case: the radius r, not the matrix R
    case ' ': return "";
    default: return nullptr;
  }
}
// clang-format on

}  // namespace

void strokeText(std::vector<glm::dvec3>& out, std::string_view text, const glm::dvec3& at,
                const glm::dvec3& across, const glm::dvec3& upward) {
  double x0 = 0;
  for (const char raw : text) {
    // Its own glyph (r), else the upper case one: the font is upper case but for a few letters.
    const char* g = glyph(raw);
    if (!g) g = glyph(char(std::toupper(static_cast<unsigned char>(raw))));
    const std::string strokes = g ? g : "0006464000";  // no glyph: a box
    auto point = [&](size_t i) {
      return at + (x0 + (strokes[i] - '0')) * across + double(strokes[i + 1] - '0') * upward;
    };
    size_t start = 0;
    while (start < strokes.size()) {
      size_t end = strokes.find(' ', start);
      if (end == std::string::npos) end = strokes.size();
      for (size_t i = start; i + 2 < end; i += 2) {
        out.push_back(point(i));
        out.push_back(point(i + 2));
      }
      start = end + 1;
    }
    x0 += kGlyphAdvance;
  }
}

double strokeTextWidth(std::string_view text) {
  return text.empty() ? 0 : double(text.size() - 1) * kGlyphAdvance + kGlyphWidth;
}

}  // namespace lookout::scene
