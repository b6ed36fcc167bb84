// The message of the exception a piece of code must throw, for the tests of refusals.
#pragma once

#include <gtest/gtest.h>

#include <exception>
#include <functional>
#include <string>

namespace lookout::test {

// The message of the E that `f` throws; "" and a test failure if it throws nothing. Any other
// exception is not caught: it fails the test as one the code must not throw.
template <class E = std::exception>
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "nothing thrown";
  return "";
}

}  // namespace lookout::test
