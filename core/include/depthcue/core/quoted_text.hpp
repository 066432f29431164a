#pragma once

// User text (a cell, a column name, a file's bytes) shown inside a one-line error message.
// Every message quotes such text with quotedText(), so a cell holding "1\n2" cannot split the
// message over two lines or hide characters from the reader.

#include <string>
#include <string_view>

namespace depthcue {

// The text with CR, LF, tab, backslash and every other control byte escaped C-style ("\n",
// "\r", "\t", "\\", "\x1b"); all other bytes (UTF-8 included) as given.
inline std::string escapedText(std::string_view text) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    switch (c) {
    case '\n':
      out += "\\n";
      break;
    case '\r':
      out += "\\r";
      break;
    case '\t':
      out += "\\t";
      break;
    case '\\':
      out += "\\\\";
      break;
    default:
      if (byte < 0x20 || byte == 0x7f) {
        out += "\\x";
        out += hex[byte >> 4];
        out += hex[byte & 0xf];
      } else {
        out += c;
      }
    }
  }
  return out;
}

// escapedText between single quotes: the form of every user text inside a message.
inline std::string quotedText(std::string_view text) {
  std::string out(1, '\'');
  out += escapedText(text);
  out += '\'';
  return out;
}

} // namespace depthcue
