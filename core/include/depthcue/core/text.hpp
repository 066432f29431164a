#pragma once

// The small text operations every reader needs (header files, protocol attribute lists,
// command-line lists), written once so that "white space" and "a list" mean the same thing in
// every format depthcue reads.

#include <string>
#include <string_view>
#include <vector>

namespace depthcue {

// The ASCII white space of text formats: space, tab, CR, LF, vertical tab, form feed. Not
// std::isspace, whose answer depends on the locale.
constexpr bool isAsciiSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

// `text` without leading and trailing ASCII white space (a view into `text`).
inline std::string_view trimmed(std::string_view text) {
  while (!text.empty() && isAsciiSpace(text.front())) {
    text.remove_prefix(1);
  }
  while (!text.empty() && isAsciiSpace(text.back())) {
    text.remove_suffix(1);
  }
  return text;
}

// The words of `text` separated by runs of ASCII white space; none for blank text.
inline std::vector<std::string_view> splitWords(std::string_view text) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && isAsciiSpace(text[i])) {
      ++i;
    }
    const std::size_t start = i;
    while (i < text.size() && !isAsciiSpace(text[i])) {
      ++i;
    }
    if (i > start) {
      words.push_back(text.substr(start, i - start));
    }
  }
  return words;
}

// The pieces of `text` between each `separator`, empty ones included: "a,,b" gives "a", "",
// "b" and "" gives one empty piece, so a caller can reject empty items by name.
inline std::vector<std::string_view> splitAt(std::string_view text, char separator) {
  std::vector<std::string_view> pieces;
  while (true) {
    const std::size_t at = text.find(separator);
    pieces.push_back(text.substr(0, at));
    if (at == std::string_view::npos) {
      return pieces;
    }
    text.remove_prefix(at + 1);
  }
}

// ASCII lower case (header keys, enum names); other bytes unchanged.
inline std::string asciiLowercase(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') {
      c = static_cast<char>(c - 'A' + 'a');
    }
  }
  return out;
}

} // namespace depthcue
