#pragma once
// Checking error messages: what an InputError said, and whether a text holds a part.

#include <exception>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "leeway/core/error.hpp"

namespace leeway::testing {

// The message of the core::InputError that `f` throws; a test failure if it throws nothing or
// something else.
inline std::string input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected core::InputError, got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected core::InputError, nothing was thrown";
  return {};
}

// Whether `text` holds `part`, showing the text when not.
inline ::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << part << "\" not found in: " << text;
}

}  // namespace leeway::testing
