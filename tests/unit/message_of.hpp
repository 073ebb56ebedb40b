// SPDX-License-Identifier: MIT
#pragma once
// The message of the exception a test expects, for EXPECT_THAT(message_of(...), HasSubstr(...)).
#include <gtest/gtest.h>

#include <exception>
#include <string>
#include <utility>

namespace splinekit_test {

/// What f throws as an E (an exception of another type propagates and fails the test); a
/// failure and a placeholder text when it throws nothing.
template <class E = std::exception, class F>
std::string message_of(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an exception, none was thrown";
  return "(no exception thrown)";
}

}  // namespace splinekit_test
