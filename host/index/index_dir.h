// The output directory of `lookout index`, written atomically: the files go into
// "<DIR>.tmp.<pid>" beside DIR, which is renamed to DIR once every file is closed, so a build
// that fails or is killed leaves no index under DIR (a killed one leaves its temp directory,
// removed by the next build to the same DIR once that pid is gone). An existing DIR is replaced
// only if it is an index (it holds metadata.json) or empty; anything else is refused up front.
#pragma once

#include <string>

namespace lookout::index {

class IndexDirectory {
 public:
  // Checks DIR and makes the temp directory. Throws std::runtime_error "cannot write index
  // '<DIR>': <reason>".
  explicit IndexDirectory(std::string dir);
  ~IndexDirectory();  // removes the temp directory unless committed
  IndexDirectory(const IndexDirectory&) = delete;
  IndexDirectory& operator=(const IndexDirectory&) = delete;

  const std::string& temp() const { return temp_; }
  // Renames the temp directory to DIR (an old index there is replaced).
  void commit();

 private:
  std::string dir_, temp_;
  bool committed_ = false;
};

}  // namespace lookout::index
