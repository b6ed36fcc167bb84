#include "io/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace lookout::io {

namespace fs = std::filesystem;

namespace {

std::runtime_error cannotWrite(const std::string& path, const std::string& reason) {
  return std::runtime_error("cannot write '" + path + "': " + reason);
}

std::string errnoText(int err) {
  return std::strerror(err);
}

// /dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N: the descriptor, else -1.
int descriptorOf(const std::string& path) {
  const std::string p = fs::path(path).lexically_normal().string();
  if (p == "/dev/stdout") return 1;
  if (p == "/dev/stderr") return 2;
  for (const std::string_view prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    if (!p.starts_with(prefix) || p.size() == prefix.size()) continue;
    int fd = -1;
    const char* first = p.data() + prefix.size();
    const auto [end, ec] = std::from_chars(first, p.data() + p.size(), fd);
    if (ec == std::errc() && end == p.data() + p.size()) return fd;
  }
  return -1;
}

// The output's bytes must not mix with what the command prints on stdout: the first time stdout
// is an output, lookout keeps a copy of the descriptor for it and points fd 1 at stderr.
int claimStdout() {
  static int kept = -1;
  if (kept >= 0) return kept;
  std::fflush(stdout);
  kept = ::fcntl(1, F_DUPFD_CLOEXEC, 3);
  if (kept >= 0) ::dup2(2, 1);
  return kept;
}

// Follows symbolic links until a path that is not one; relative links are read from their own
// directory.
std::string followLinks(const std::string& path) {
  std::string current = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st;
    if (::lstat(current.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return current;
    std::error_code ec;
    const fs::path link = fs::read_symlink(current, ec);
    if (ec) throw cannotWrite(path, "cannot read the link '" + current + "': " + ec.message());
    current =
        link.is_absolute() ? link.string() : (fs::path(current).parent_path() / link).string();
  }
  throw cannotWrite(path, "too many levels of symbolic links");
}

}  // namespace

namespace {

// The longest file name the directory of `path` takes (NAME_MAX where it cannot say).
size_t nameMax(const fs::path& path) {
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  const long n = ::pathconf(dir.c_str(), _PC_NAME_MAX);
  return n > 0 ? size_t(n) : size_t(NAME_MAX);
}

// "<name>.tmp.<pid>", the name cut short where the whole would not fit: a temp file must fit
// wherever its output's name fits.
std::string tempNameFor(const std::string& name, long pid, size_t max) {
  const std::string suffix = ".tmp." + std::to_string(pid);
  return name.substr(0, std::min(name.size(), max > suffix.size() ? max - suffix.size() : 1)) +
         suffix;
}

}  // namespace

std::string tempPathFor(const std::string& target, long pid) {
  const fs::path p(target);
  const std::string name = p.filename().string();
  if (name.empty()) return target + ".tmp." + std::to_string(pid);
  return (p.parent_path() / tempNameFor(name, pid, nameMax(p))).string();
}

std::string fileIdentity(const std::string& path) {
  if (path.empty()) return "";
  if (const int fd = descriptorOf(path); fd >= 0) return "descriptor " + std::to_string(fd);
  std::error_code ec;
  fs::path target;
  try {
    target = followLinks(path);
  } catch (const std::exception&) {
    target = path;  // a loop of links: refused when written
  }
  struct stat st;
  if (::stat(target.c_str(), &st) == 0 && S_ISCHR(st.st_mode)) return "";
  const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  fs::path dir = fs::weakly_canonical(fs::absolute(parent, ec), ec);
  if (ec) dir = fs::absolute(parent, ec).lexically_normal();
  return (dir / target.filename()).lexically_normal().string();
}

OutputTarget resolveOutput(const std::string& path) {
  if (path.empty()) throw std::runtime_error("output path is empty");
  OutputTarget t{path, path};
  if (const int fd = descriptorOf(path); fd >= 0) {
    t.kind = OutputKind::Descriptor;
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags < 0 || (flags & O_ACCMODE) == O_RDONLY)
      throw cannotWrite(path, "descriptor " + std::to_string(fd) + " is not open for writing");
    t.fd = fd == 1 ? claimStdout() : fd;
    if (t.fd < 0) throw cannotWrite(path, errnoText(errno));
    return t;
  }
  t.target = followLinks(path);
  struct stat st;
  if (::stat(t.target.c_str(), &st) != 0) {
    if (errno == ENOENT) return t;  // a new file (or a dangling link's target)
    throw cannotWrite(path, errnoText(errno));
  }
  if (S_ISREG(st.st_mode)) return t;
  if (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode)) {
    t.kind = OutputKind::Stream;
    return t;
  }
  const char* what = S_ISDIR(st.st_mode)    ? "it is a directory"
                     : S_ISBLK(st.st_mode)  ? "it is a block device"
                     : S_ISSOCK(st.st_mode) ? "it is a socket"
                                            : "it is not a file";
  throw cannotWrite(
      path, std::string(what) + " (lookout writes regular files, FIFOs and character devices)");
}

OutputFile::OutputFile(const std::string& path) : target_(resolveOutput(path)) {
  int fd = -1;
  switch (target_.kind) {
    case OutputKind::Descriptor:
      fd = ::fcntl(target_.fd, F_DUPFD_CLOEXEC, 3);
      break;
    case OutputKind::Stream:
      // A FIFO waits here for its reader, as any writer of a FIFO does.
      fd = ::open(target_.target.c_str(), O_WRONLY | O_CLOEXEC);
      break;
    case OutputKind::Replace: {
      temp_ = tempPathFor(target_.target, long(::getpid()));
      ::unlink(temp_.c_str());  // a dead process with this pid may have left one
      struct stat old;
      const bool exists = ::stat(target_.target.c_str(), &old) == 0;
      fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd >= 0 && exists) ::fchmod(fd, old.st_mode & 07777);
      break;
    }
  }
  if (fd < 0) throw cannotWrite(path, errnoText(errno));
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    const int err = errno;
    ::close(fd);
    discard();
    throw cannotWrite(path, errnoText(err));
  }
}

OutputFile::~OutputFile() {
  if (!committed_) discard();
}

void OutputFile::discard() noexcept {
  if (file_) std::fclose(file_);
  file_ = nullptr;
  if (!temp_.empty()) ::unlink(temp_.c_str());
}

void OutputFile::close() {
  if (!file_) return;
  const bool failed = std::fflush(file_) != 0 || std::ferror(file_);
  const int err = errno;
  const bool closeFailed = std::fclose(file_) != 0;
  file_ = nullptr;
  if (failed || closeFailed) {
    discard();
    throw cannotWrite(target_.path, errnoText(failed ? err : errno));
  }
}

void OutputFile::commit() {
  close();
  if (target_.kind == OutputKind::Replace &&
      std::rename(temp_.c_str(), target_.target.c_str()) != 0) {
    const int err = errno;
    discard();
    throw std::runtime_error("cannot rename '" + temp_ + "' to '" + target_.target +
                             "': " + errnoText(err));
  }
  committed_ = true;
}

void writeAtomically(const std::string& path, const std::function<void(std::FILE*)>& write) {
  OutputFile out(path);
  write(out.file());
  out.commit();
}

void checkWritable(const std::string& path) {
  const OutputTarget t = resolveOutput(path);
  if (t.kind == OutputKind::Descriptor) return;  // resolveOutput checked its access mode
  if (t.kind == OutputKind::Stream) {
    if (::access(t.target.c_str(), W_OK) != 0) throw cannotWrite(path, errnoText(errno));
    return;
  }
  fs::path dir = fs::path(t.target).parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw cannotWrite(path, "directory '" + dir.string() + "' does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw cannotWrite(path, "directory '" + dir.string() + "' is not writable");
  if (fs::path(t.target).filename().string().size() > nameMax(t.target))
    throw cannotWrite(path, errnoText(ENAMETOOLONG));
}

namespace {

// Removes the regular files "<stem>.tmp.<pid>" of `directory` whose process is gone and that
// `belongs(file, stem, pid)` accepts.
size_t removeDeadTemps(
    const std::string& directory,
    const std::function<bool(std::string_view file, std::string_view stem, long pid)>& belongs) {
  size_t removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(directory.empty() ? "." : directory, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string file = it->path().filename().string();
    const size_t at = file.rfind(".tmp.");
    if (at == std::string::npos || at == 0) continue;
    long pid = 0;
    const char* first = file.data() + at + 5;
    const auto [last, err] = std::from_chars(first, file.data() + file.size(), pid);
    if (err != std::errc() || last != file.data() + file.size() || first == last || pid <= 0)
      continue;
    // A process that still runs (this one, or another lookout writing the same name) keeps its
    // temp file; only one whose process is gone is debris.
    if (pid == long(::getpid()) || ::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;
    if (!belongs(file, std::string_view(file).substr(0, at), pid)) continue;
    struct stat st;
    if (::lstat(it->path().c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
    removed += ::unlink(it->path().c_str()) == 0;
  }
  return removed;
}

}  // namespace

size_t removeStaleTemps(const std::string& directory,
                        const std::function<bool(std::string_view name)>& belongs) {
  return removeDeadTemps(
      directory, [&](std::string_view, std::string_view stem, long) { return belongs(stem); });
}

size_t removeStaleTemps(const std::string& path) {
  const OutputTarget t = resolveOutput(path);
  if (t.kind != OutputKind::Replace) return 0;
  const fs::path target(t.target);
  const std::string name = target.filename().string();
  const size_t max = nameMax(target);
  // The temp name as tempPathFor made it for that pid (a long name's cut short).
  return removeDeadTemps(target.parent_path().string(),
                         [&](std::string_view file, std::string_view, long pid) {
                           return file == tempNameFor(name, pid, max);
                         });
}

}  // namespace lookout::io
