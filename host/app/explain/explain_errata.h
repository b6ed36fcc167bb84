// `lookout explain --errata`: every place where lookout (and its docs) read the article otherwise
// than it is printed, each with the article's section, what it says and what lookout does. The
// one list: docs/walkthrough.md shows this output, and the doc test compares the two.
#pragma once

#include <string>
#include <vector>

namespace lookout::app {

struct Erratum {
  const char* kind;               // "typo", "sign", "letters", "words"
  const char* section;            // the article's heading (or figure)
  std::vector<const char*> text;  // what it says, then what lookout does: lines of the output
};

const std::vector<Erratum>& articleErrata();

// The list as `explain --errata` prints it.
void printErrata();

}  // namespace lookout::app
