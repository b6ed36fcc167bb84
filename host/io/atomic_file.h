// Nothing is written half, and nothing is destroyed that was not meant to be. How an output is
// written depends on what its path names (docs/conventions.md, "Outputs"):
//   - nothing yet, or a regular file: the bytes go to "<target>.tmp.<pid>" in the same directory
//     and are renamed over the target once complete, so a reader sees the old file or the whole
//     new one (an existing file keeps its permission bits);
//   - a symbolic link: followed, every link of a chain, and its final target written so; the
//     link itself stays a link;
//   - a FIFO or a character device (/dev/null, a terminal): written directly, streaming; a
//     rename would put a regular file in the node's place;
//   - a descriptor of this process (/dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N): written
//     to that descriptor, whatever it is open on;
//   - a directory, a block device, a socket: refused.
#pragma once

#include <cstdio>
#include <functional>
#include <string>
#include <string_view>

namespace lookout::io {

enum class OutputKind {
  Replace,     // temp file, then rename over the target
  Stream,      // opened and written in place (FIFO, character device)
  Descriptor,  // an already open descriptor of this process
};

struct OutputTarget {
  std::string path;    // as given
  std::string target;  // after following symbolic links (Replace, Stream)
  OutputKind kind = OutputKind::Replace;
  int fd = -1;  // Descriptor
};

// What `path` names and how it will be written. Throws std::runtime_error "cannot write
// '<path>': <reason>" for an empty path, a directory, a block device, a socket, a loop of links.
OutputTarget resolveOutput(const std::string& path);

// One output being written. Not committed (destroyed early, or after an exception), a Replace
// output leaves no trace: its temp file is removed and the target is untouched.
class OutputFile {
 public:
  explicit OutputFile(const std::string& path);  // throws "cannot write '<path>': <reason>"
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::FILE* file() const { return file_; }
  const OutputTarget& target() const { return target_; }
  // Flushes and closes; throws if any write failed. For several outputs that succeed or fail
  // together, close() every one before commit()ting any.
  void close();
  // close() if not done, then (Replace) renames the temp file over the target.
  void commit();

 private:
  void discard() noexcept;
  OutputTarget target_;
  std::string temp_;  // Replace only
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

// OutputFile(path), write(file), commit(). On any failure (write() throwing included) the temp
// file is removed and a std::runtime_error names the path and the reason.
void writeAtomically(const std::string& path, const std::function<void(std::FILE*)>& write);

// Throws a one-line error if `path` cannot be written (resolveOutput's refusals, a missing or
// read-only directory, a node not open for writing), before any expensive work is done.
void checkWritable(const std::string& path);

// Where the bytes written to `path` (or read from it) land, for telling two paths apart: the
// real path of its directory and its name after following links; "descriptor N" for a
// descriptor of this process; "" for a character device (/dev/null takes any number of
// outputs). Never throws: a path that cannot be resolved is taken as written, made absolute.
std::string fileIdentity(const std::string& path);

// The temp file name of an output written by process `pid`: "<target>.tmp.<pid>", the name cut
// short where that would be longer than the directory takes.
std::string tempPathFor(const std::string& target, long pid);

// Removes the temp files a killed process left for outputs in `directory`: "<name>.tmp.<pid>"
// whose process no longer exists, for every <name> that `belongs` accepts. Returns how many.
// Another live process's temp files are never touched.
size_t removeStaleTemps(const std::string& directory,
                        const std::function<bool(std::string_view name)>& belongs);
// The same for the one output `path` (after following its links).
size_t removeStaleTemps(const std::string& path);

}  // namespace lookout::io
