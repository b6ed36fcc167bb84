#include "index/index_dir.h"

#include "index/potree_format.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <stdexcept>

namespace lookout::index {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& dir, const std::string& reason) {
  throw std::runtime_error("cannot write index '" + dir + "': " + reason);
}

// "<name>.tmp.<pid>" beside `dir` whose process is gone: a killed build's.
void removeStaleTemps(const fs::path& dir) {
  std::error_code ec;
  const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
  const std::string prefix = dir.filename().string() + ".tmp.";
  for (const fs::directory_entry& e : fs::directory_iterator(parent, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string pid = name.substr(prefix.size());
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (::kill(pid_t(std::stol(pid)), 0) == 0 || errno != ESRCH) continue;
    fs::remove_all(e.path(), ec);
  }
}

}  // namespace

IndexDirectory::IndexDirectory(std::string dir) : dir_(std::move(dir)) {
  if (dir_.empty()) fail(dir_, "the path is empty");
  while (dir_.size() > 1 && dir_.back() == '/') dir_.pop_back();
  std::error_code ec;
  const fs::file_status st = fs::status(dir_, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st)) fail(dir_, "it exists and is not a directory");
    if (!fs::is_empty(dir_, ec) && !fs::exists(fs::path(dir_) / kMetadataFile, ec))
      fail(dir_, "it is a directory that holds no index (no metadata.json); not replacing it");
  }
  const fs::path parent =
      fs::path(dir_).parent_path().empty() ? fs::path(".") : fs::path(dir_).parent_path();
  if (!fs::is_directory(parent, ec)) fail(dir_, "no directory '" + parent.string() + "'");
  removeStaleTemps(dir_);
  temp_ = dir_ + ".tmp." + std::to_string(::getpid());
  fs::remove_all(temp_, ec);
  if (!fs::create_directory(temp_, ec)) fail(dir_, "cannot make '" + temp_ + "': " + ec.message());
}

IndexDirectory::~IndexDirectory() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(temp_, ec);
}

void IndexDirectory::commit() {
  std::error_code ec;
  if (fs::exists(dir_, ec) &&
      ::renameat2(AT_FDCWD, temp_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) == 0) {
    // Swapped in one step: DIR named the old index, now the new; the old is under temp_.
    fs::remove_all(temp_, ec);
  } else if (fs::exists(dir_, ec)) {
    // No RENAME_EXCHANGE (another file system): rename() cannot replace a non-empty directory: move
    // the old index aside first, so DIR names the old index or the new one at every moment but one
    // (between the two renames).
    const std::string old = dir_ + ".old." + std::to_string(::getpid());
    fs::rename(dir_, old, ec);
    if (ec) fail(dir_, "cannot move the old index aside: " + ec.message());
    fs::rename(temp_, dir_, ec);
    if (ec) {
      std::error_code back;
      fs::rename(old, dir_, back);
      fail(dir_, "cannot rename '" + temp_ + "': " + ec.message());
    }
    fs::remove_all(old, ec);
  } else {
    fs::rename(temp_, dir_, ec);
    if (ec) fail(dir_, "cannot rename '" + temp_ + "': " + ec.message());
  }
  committed_ = true;
}

}  // namespace lookout::index
