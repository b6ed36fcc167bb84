// Reads a 16-bit greyscale PNG and its tEXt chunks with libpng, for the tests of --depth-out.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace lookout::test {

struct Gray16 {
  uint32_t width = 0, height = 0;
  int bitDepth = 0, colorType = -1;
  std::vector<uint16_t> values;
  std::map<std::string, std::string> texts;
};

// The image and its tEXt chunks; an ADD_FAILURE and what was read so far if libpng fails.
Gray16 readGray16(const std::vector<uint8_t>& png);

}  // namespace lookout::test
