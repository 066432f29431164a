#pragma once

// The one text format of adaptive-procedure states: "<tag>" then "<level>:<0|1>;" per answer,
// levels in {:.17g} so they read back exactly. Private to experiments/src.

#include "depthcue/core/error.hpp"
#include "depthcue/protocols/xml_reader.hpp"

#include <fmt/format.h>
#include <string>
#include <string_view>
#include <vector>

namespace depthcue::experiments::detail {

// The inverse of parseHistory: "tag" then "<level>:<0|1>;" per answer.
template <typename Answer>
inline std::string formatHistory(std::string_view tag, const std::vector<Answer>& answers) {
  std::string text(tag);
  for (const Answer& a : answers) {
    text += fmt::format("{:.17g}:{};", a.level, a.correct ? 1 : 0);
  }
  return text;
}

// Splits "tag;a:1;b:0;" into the answers after checking the tag.
template <typename Answer>
inline std::vector<Answer> parseHistory(std::string_view state, std::string_view tag,
                                        std::string_view what) {
  if (state.substr(0, tag.size()) != tag) {
    throw InputError(fmt::format("{} state '{}' does not start with '{}'", what, state, tag));
  }
  std::vector<Answer> answers;
  std::size_t i = tag.size();
  while (i < state.size()) {
    const std::size_t end = state.find(';', i);
    if (end == std::string_view::npos) {
      throw InputError(
          fmt::format("{} state: entry '{}' is not terminated by ';'", what, state.substr(i)));
    }
    const std::string_view entry = state.substr(i, end - i);
    const std::size_t colon = entry.rfind(':');
    const auto level = colon == std::string_view::npos
                           ? std::nullopt
                           : protocols::parseNumber(entry.substr(0, colon));
    const std::string_view answer = colon == std::string_view::npos ? "" : entry.substr(colon + 1);
    if (!level || (answer != "0" && answer != "1")) {
      throw InputError(fmt::format("{} state: entry '{}' is not <level>:<0|1>", what, entry));
    }
    answers.push_back({*level, answer == "1"});
    i = end + 1;
  }
  return answers;
}

} // namespace depthcue::experiments::detail
