#pragma once

// The one text format of adaptive-procedure states: "<tag>" then "<level>:<0|1>;" per answer,
// levels in {:.17g} so they read back exactly. Private to experiments/src.

#include "depthcue/core/error.hpp"
#include "depthcue/core/parse_number.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/core/text.hpp"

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
    throw InputError(
        fmt::format("{} state {} does not start with '{}'", what, quotedShortText(state), tag));
  }
  const std::vector<std::string_view> entries = splitAt(state.substr(tag.size()), ';');
  std::vector<Answer> answers;
  for (std::size_t i = 0; i + 1 < entries.size(); ++i) {
    const std::string_view entry = entries[i];
    const std::size_t colon = entry.rfind(':');
    const auto level =
        colon == std::string_view::npos ? std::nullopt : parseDouble(entry.substr(0, colon));
    const std::string_view answer = colon == std::string_view::npos ? "" : entry.substr(colon + 1);
    if (!level || (answer != "0" && answer != "1")) {
      throw InputError(
          fmt::format("{} state: entry {} is not <level>:<0|1>", what, quotedShortText(entry)));
    }
    answers.push_back({*level, answer == "1"});
  }
  // Every entry ends in ';', so the piece after the last one is empty.
  if (!entries.back().empty()) {
    throw InputError(fmt::format("{} state: entry {} is not terminated by ';'", what,
                                 quotedShortText(entries.back())));
  }
  return answers;
}

} // namespace depthcue::experiments::detail
