#pragma once

// The message of the error a call throws, for tests that hold an error path's text.

#include "depthcue/core/error.hpp"

#include <catch2/catch.hpp>
#include <string>
#include <utility>

namespace depthcue::test {

// Runs `call` and returns the what() of the `E` (a depthcue::Error by default) it throws;
// fails the test where it throws none.
template <class E = depthcue::Error, class Call>
std::string messageOf(Call&& call) {
  try {
    std::forward<Call>(call)();
  } catch (const E& e) {
    return e.what();
  }
  FAIL("the call threw no error");
  return {};
}

} // namespace depthcue::test
