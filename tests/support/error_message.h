#pragma once
// The message of the exception of type E that `f` throws, or a test failure (and "") when
// it throws another type or nothing: for tests that check errors name their field.

#include <gtest/gtest.h>

#include <exception>
#include <string>

namespace tcap::testing {

template <typename E, typename F>
std::string ErrorMessage(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected another exception type, got: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected an exception, nothing was thrown";
  return "";
}

}  // namespace tcap::testing
