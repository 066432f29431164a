#pragma once

// JSON string literals, shared by every writer of JSON so they escape alike.

#include "depthcue/core/quoted_text.hpp"

#include <string>
#include <string_view>

namespace depthcue {

// `text` as a JSON string: quote and backslash escaped, \n \r \t by their short escapes and
// every other control byte as \u00XX (RFC 8259 section 7); other bytes pass through unchanged.
inline std::string jsonString(std::string_view text) {
  std::string out = "\"";
  detail::appendEscaped(out, text, '"', "\\u00", false);
  return out + "\"";
}

} // namespace depthcue
