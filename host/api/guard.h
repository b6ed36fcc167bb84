// The API's one error rule: whatever the code behind it throws leaves as lookout::Error with the
// message the command-line tool would print and its exit code as the kind (docs/conventions.md,
// "Exit codes"): std::invalid_argument (a value that cannot be used) is Usage, the rest Runtime.
#pragma once

#include "lookout/error.h"

#include <new>
#include <stdexcept>
#include <string>

namespace lookout::api {

[[noreturn]] inline void usage(const std::string& message) {
  throw Error(ErrorKind::Usage, message);
}

template <class F>
auto guarded(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Error&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw Error(ErrorKind::Usage, e.what());
  } catch (const std::bad_alloc&) {
    throw Error(ErrorKind::Runtime, "out of memory");
  } catch (const std::exception& e) {
    throw Error(ErrorKind::Runtime, e.what());
  }
}

}  // namespace lookout::api
