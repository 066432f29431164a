#pragma once

// The spellings of an enum's values in a file format, in the enum's order: one table that the
// parser reads the attribute by and that names a value in output, so the two cannot drift
// apart. A table is declared under the name of its naming function, and called like one:
//
//   inline constexpr EnumNames<TrialOrder, 4> trialOrderName{{"sequential", ...}};
//   trialOrderName(TrialOrder::Shuffled) == "shuffled"

#include <array>
#include <cstddef>
#include <string_view>

namespace depthcue::protocols {

template <typename Enum, std::size_t N>
struct EnumNames {
  std::array<std::string_view, N> names;

  // The spelling of `value`.
  constexpr std::string_view operator()(Enum value) const {
    return names[static_cast<std::size_t>(value)];
  }
};

} // namespace depthcue::protocols
