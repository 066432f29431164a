#include "depthcue/protocols/value_range.hpp"

#include <fmt/format.h>

namespace depthcue::protocols {

namespace {

// Formats a bound without trailing zeros: 0, 0.5, 90.
std::string bound(double value) {
  return fmt::format("{}", value);
}

} // namespace

bool NumberRange::contains(double value) const {
  if (min && (minExclusive ? !(value > *min) : !(value >= *min))) {
    return false;
  }
  if (max && (maxExclusive ? !(value < *max) : !(value <= *max))) {
    return false;
  }
  return true;
}

std::string NumberRange::describe() const {
  if (min && max) {
    return fmt::format("must be in {}{}, {}{}", minExclusive ? "(" : "[", bound(*min), bound(*max),
                       maxExclusive ? ")" : "]");
  }
  if (min) {
    return fmt::format("must be {} {}", minExclusive ? ">" : ">=", bound(*min));
  }
  if (max) {
    return fmt::format("must be {} {}", maxExclusive ? "<" : "<=", bound(*max));
  }
  return "any number";
}

bool IntegerRange::contains(long long value) const {
  return (!min || value >= *min) && (!max || value <= *max);
}

std::string IntegerRange::describe() const {
  if (min && max) {
    return fmt::format("must be in [{}, {}]", *min, *max);
  }
  if (min) {
    return fmt::format("must be >= {}", *min);
  }
  if (max) {
    return fmt::format("must be <= {}", *max);
  }
  return "any whole number";
}

} // namespace depthcue::protocols
