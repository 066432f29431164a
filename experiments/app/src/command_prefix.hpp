#pragma once

// The one rule for a command's messages: an error located in an input file ("a.csv:4: ...",
// "a.csv: cannot open: ...") is printed as it is; every other gets the command's prefix,
// "depthcue analyze: ", like usage errors.

#include "depthcue/core/error.hpp"

#include <string_view>

namespace depthcue::app {

template <typename Work>
auto withCommandPrefix(std::string_view command, Work&& work) -> decltype(work()) {
  try {
    return work();
  } catch (Error& e) {
    if (!e.location() || e.location()->file.empty()) {
      e.withContext(std::string(command));
    }
    throw;
  }
}

} // namespace depthcue::app
