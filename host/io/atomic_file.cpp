#include "io/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace lookout::io {

namespace {
std::string tempPathFor(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}
}  // namespace

void writeAtomically(const std::string& path, const std::function<void(std::FILE*)>& write) {
  const std::string temp = tempPathFor(path);
  std::FILE* f = std::fopen(temp.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  try {
    write(f);
    if (std::fflush(f) != 0 || std::ferror(f))
      throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  } catch (...) {
    std::fclose(f);
    std::remove(temp.c_str());
    throw;
  }
  if (std::fclose(f) != 0) {
    std::remove(temp.c_str());
    throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(temp.c_str());
    throw std::runtime_error("cannot rename '" + temp + "' to '" + path +
                             "': " + std::strerror(err));
  }
}

void checkWritable(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw std::runtime_error("output path is empty");
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw std::runtime_error("cannot write '" + path + "': it is a directory");
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec))
    throw std::runtime_error("cannot write '" + path + "': directory '" + dir.string() +
                             "' does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw std::runtime_error("cannot write '" + path + "': directory '" + dir.string() +
                             "' is not writable");
}

}  // namespace lookout::io
