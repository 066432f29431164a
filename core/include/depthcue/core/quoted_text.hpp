#pragma once

// User text (a cell, a column name, a file's bytes) shown inside a one-line error message.
// Every message quotes such text with quotedText(), so a cell holding "1\n2" cannot split the
// message over two lines or hide characters from the reader.

#include <cstddef>
#include <string>
#include <string_view>

namespace depthcue {

namespace detail {

// The escaping every user-text form shares: CR, LF and tab by their short escapes, backslash
// and `quote` (when not 0) by a backslash, and every other control byte below 0x20 (and DEL
// where `escapeDel`) as `hexPrefix` and two lower-case hex digits.
inline void appendEscaped(std::string& out, std::string_view text, char quote,
                          std::string_view hexPrefix, bool escapeDel) {
  static constexpr char hex[] = "0123456789abcdef";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\\' || (quote != 0 && c == quote)) {
      out += '\\';
      out += c;
    } else if (byte < 0x20 || (escapeDel && byte == 0x7f)) {
      out += hexPrefix;
      out += hex[byte >> 4];
      out += hex[byte & 0xf];
    } else {
      out += c;
    }
  }
}

} // namespace detail

// The text with CR, LF, tab, backslash and every other control byte escaped C-style ("\n",
// "\r", "\t", "\\", "\x1b"); all other bytes (UTF-8 included) as given.
inline std::string escapedText(std::string_view text) {
  std::string out;
  detail::appendEscaped(out, text, 0, "\\x", true);
  return out;
}

// escapedText between single quotes: the form of every user text inside a message.
inline std::string quotedText(std::string_view text) {
  std::string out(1, '\'');
  out += escapedText(text);
  out += '\'';
  return out;
}

// quotedText of the first `maxBytes` bytes alone where `text` is longer, marked "...' (N
// bytes)", so a damaged input cannot put megabytes into a message. The cut backs off to a
// UTF-8 character's start.
inline std::string quotedShortText(std::string_view text, std::size_t maxBytes = 60) {
  if (text.size() <= maxBytes) {
    return quotedText(text);
  }
  std::size_t cut = maxBytes;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) {
    --cut;
  }
  std::string out(1, '\'');
  out += escapedText(text.substr(0, cut));
  out += "...' (";
  out += std::to_string(text.size());
  out += " bytes)";
  return out;
}

} // namespace depthcue
