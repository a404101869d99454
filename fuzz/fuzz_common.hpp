#pragma once
// Shared by the libFuzzer harnesses: core::InputError is the expected answer to a bad input;
// any other exception escaping is a finding (libFuzzer reports it as a deadly signal via abort).

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <typeinfo>

#include "leeway/core/error.hpp"

namespace leeway::fuzz {

template <class F>
void expect_only_input_errors(F&& f) {
  try {
    f();
  } catch (const core::InputError&) {
    // Refused with a message: the expected outcome for most inputs.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "leeway fuzz: unexpected %s escaped: %s\n", typeid(e).name(), e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "leeway fuzz: an exception that is not a std::exception escaped\n");
    std::abort();
  }
}

}  // namespace leeway::fuzz
