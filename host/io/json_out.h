// The one JSON writer of the commands (render --stats, cull --stats, bench --json, explain
// --json): documents are built as nlohmann::ordered_json (keys stay in the order added) and
// written by jsonText.
//
// The text is lookout's own rather than nlohmann's dump(), for the numbers: explain prints every
// double at %.17g, as the walkthrough quotes it ("fallback_axis":[0,0,1],
// [0,4.4408920985006262e-16,2]), and dump() has no setting for that (it writes 0.0 and the
// shortest digits). Strings are escaped by nlohmann.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace lookout::io {

using Json = nlohmann::ordered_json;

enum class JsonLayout {
  // An object or array that holds another one gets one member per line, indented by two
  // spaces; one of plain values stays on one line ({"kept": 3, "culled": 1}, [1, 2, 3]).
  Pretty,
  // One line, no spaces: what explain --json prints.
  Compact,
};

// How doubles print. Both round-trip and print whole values without ".0".
enum class JsonDigits {
  Shortest,  // the fewest digits that read back the same double (std::to_chars): 0.25, 12.5
  All17,     // %.17g: explain --json's documented form
};

// `j` as text (no trailing newline). A non-finite double prints as null, as nlohmann's does;
// invalid UTF-8 in a string becomes U+FFFD.
std::string jsonText(const Json& j, JsonLayout layout, JsonDigits digits);

// jsonText(j, Pretty, Shortest) and a newline, written atomically (io/atomic_file.h).
void writeJsonFile(const std::string& path, const Json& j);

}  // namespace lookout::io
