#pragma once

// JSON string literals, shared by every writer of JSON so they escape alike.

#include <string>
#include <string_view>

namespace depthcue {

// `text` as a JSON string: quote and backslash escaped, \n \r \t by their short escapes and
// every other control byte as \u00XX (RFC 8259 section 7); other bytes pass through unchanged.
inline std::string jsonString(std::string_view text) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
    case '"':
      out += "\\\"";
      break;
    case '\\':
      out += "\\\\";
      break;
    case '\n':
      out += "\\n";
      break;
    case '\r':
      out += "\\r";
      break;
    case '\t':
      out += "\\t";
      break;
    default:
      if (const auto byte = static_cast<unsigned char>(c); byte < 0x20) {
        out += "\\u00";
        out += hex[byte >> 4];
        out += hex[byte & 0xf];
      } else {
        out += c;
      }
    }
  }
  return out + "\"";
}

} // namespace depthcue
