#include "depthcue/protocols/key_names.hpp"

#include <array>
#include <cctype>

namespace depthcue::protocols {

namespace {

constexpr std::array<std::string_view, 88> kNames = {
    "A",     "B",   "C",         "D",    "E",   "F",    "G",      "H",   "I",    "J",     "K",
    "L",     "M",   "N",         "O",    "P",   "Q",    "R",      "S",   "T",    "U",     "V",
    "W",     "X",   "Y",         "Z",    "0",   "1",    "2",      "3",   "4",    "5",     "6",
    "7",     "8",   "9",         "F1",   "F2",  "F3",   "F4",     "F5",  "F6",   "F7",    "F8",
    "F9",    "F10", "F11",       "F12",  "F13", "F14",  "F15",    "F16", "F17",  "F18",   "F19",
    "F20",   "F21", "F22",       "F23",  "F24", "Left", "Right",  "Up",  "Down", "Space", "Return",
    "Enter", "Tab", "Backspace", "Home", "End", "PgUp", "PgDown", "Ins", "Del",  ",",     ".",
    "/",     ";",   "'",         "[",    "]",   "-",    "=",      "\\",  "`",    "*",     "+"};

bool sameIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i]))) {
      return false;
    }
  }
  return true;
}

} // namespace

std::span<const std::string_view> keyNames() {
  return kNames;
}

std::optional<std::string> canonicalKeyName(std::string_view name) {
  for (const std::string_view known : kNames) {
    if (sameIgnoringCase(known, name)) {
      return std::string(known);
    }
  }
  return std::nullopt;
}

std::string keyNamesSummary() {
  return "letters A-Z, digits 0-9, F1-F24, Left, Right, Up, Down, Space, Return, Enter, Tab, "
         "Backspace, Home, End, PgUp, PgDown, Ins, Del, , . / ; ' [ ] - = \\ ` * +";
}

} // namespace depthcue::protocols
