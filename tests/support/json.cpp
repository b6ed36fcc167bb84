#include "support/json.h"

#include <fstream>

namespace lookout::test {

nlohmann::ordered_json readJson(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return nlohmann::ordered_json::parse(in);
}

}  // namespace lookout::test
