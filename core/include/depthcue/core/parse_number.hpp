#pragma once

// Strict, locale-independent number parsing (std::from_chars) for command-line arguments and
// CSV cells: the whole text must be the number, with at most one leading sign.

#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>
#include <system_error>

namespace depthcue {

namespace detail {

// Drops one leading '+' (from_chars rejects it, and people and spreadsheets write it); false
// when what follows is empty or another sign, so "+-5" and "++5" are not numbers.
inline bool skipPlus(const char*& begin, const char* end) {
  if (begin != end && *begin == '+') {
    ++begin;
    if (begin == end || *begin == '-' || *begin == '+') {
      return false;
    }
  }
  return begin != end;
}

} // namespace detail

// A finite double: decimal or scientific notation, optional sign; nullopt otherwise (empty,
// trailing characters, "inf", "nan", out of range).
inline std::optional<double> parseDouble(std::string_view text) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (!detail::skipPlus(begin, end)) {
    return std::nullopt;
  }
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc{} || ptr != end || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

// Whether `text` is a well-formed decimal number whose magnitude a double cannot hold: above
// about 1.8e308, or nonzero below the smallest subnormal 4.9e-324 ("1e400", "-1e-400"), so a
// message can say "out of double range" rather than "not a number".
inline bool outOfDoubleRange(std::string_view text) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (!detail::skipPlus(begin, end)) {
    return false;
  }
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  return ec == std::errc::result_out_of_range && ptr == end;
}

// The message part for a double that `text` is not: "is out of double range (...)" or "is
// not a number".
inline const char* notADoubleReason(std::string_view text) {
  return outOfDoubleRange(text) ? "is out of double range (nonzero magnitudes from 4.9e-324 to "
                                  "1.8e308)"
                                : "is not a number";
}

// A decimal integer that fits a long long, optional sign; nullopt otherwise.
inline std::optional<long long> parseInteger(std::string_view text) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (!detail::skipPlus(begin, end)) {
    return std::nullopt;
  }
  long long value = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc{} || ptr != end) {
    return std::nullopt;
  }
  return value;
}

// A decimal whole number in [0, 2^64 - 1] (seeds use all 64 bits, beyond long long); an
// optional '+', no '-'; nullopt otherwise.
inline std::optional<std::uint64_t> parseUnsigned(std::string_view text) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (!detail::skipPlus(begin, end) || *begin == '-') {
    return std::nullopt;
  }
  std::uint64_t value = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc{} || ptr != end) {
    return std::nullopt;
  }
  return value;
}

} // namespace depthcue
