// The one exception every lookout call throws. what() is the line the command-line tool prints
// after "lookout: " for the same mistake (a bad value names the argument and the value; a bad file
// its line or byte), and kind() is the tool's exit code for it.
#pragma once

#include "lookout/export.h"

#include <stdexcept>
#include <string>

namespace lookout {
// v1: the API's version in every mangled name (and apart from lookout's internal types).
inline namespace v1 {

enum class ErrorKind {
  Usage = 64,      // a bad argument: wrong shape, out of range, not finite, eye == target
  Runtime = 2,     // a file, the device or memory
  Validation = 3,  // the Vulkan validation layer reported something (RendererOptions::validate)
};

class LOOKOUT_API Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const { return kind_; }
  int exitCode() const { return int(kind_); }

 private:
  ErrorKind kind_;
};

}  // namespace v1
}  // namespace lookout
