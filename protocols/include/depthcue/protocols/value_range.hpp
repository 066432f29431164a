#pragma once

// The bounds a number read from a protocol or display file must lie within, and how they are
// named in messages ("must be > 0", "must be in (0, 90)").

#include <optional>
#include <string>

namespace depthcue::protocols {

// Bounds for a real-valued attribute; unset bounds are open-ended.
struct NumberRange {
  std::optional<double> min;
  std::optional<double> max;
  bool minExclusive = false;
  bool maxExclusive = false;

  static NumberRange any() { return {}; }
  static NumberRange positive() { return {0.0, std::nullopt, true, false}; }
  static NumberRange negative() { return {std::nullopt, 0.0, false, true}; }
  static NumberRange atLeast(double low) { return {low, std::nullopt, false, false}; }
  static NumberRange above(double low) { return {low, std::nullopt, true, false}; }
  // low < x < high
  static NumberRange openInterval(double low, double high) { return {low, high, true, true}; }
  // low <= x <= high
  static NumberRange closedInterval(double low, double high) { return {low, high, false, false}; }

  bool contains(double value) const;
  std::string describe() const; // "must be > 0", "must be in (0, 90)"
};

// Bounds for an integer attribute (both inclusive).
struct IntegerRange {
  std::optional<long long> min;
  std::optional<long long> max;

  static IntegerRange atLeast(long long low) { return {low, std::nullopt}; }
  static IntegerRange between(long long low, long long high) { return {low, high}; }

  bool contains(long long value) const;
  std::string describe() const;
};

} // namespace depthcue::protocols
