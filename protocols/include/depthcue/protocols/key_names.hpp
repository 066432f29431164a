#pragma once

// The key names a protocol may give in <key key=".."> and <screens continueKey="..">: Qt's
// own names for single keys (what QKeySequence::fromString reads), so the subject window maps
// them without a table of its own. Plain data: protocols needs no Qt to validate a protocol;
// the GUI's tests hold every name here against Qt's parser.

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace depthcue::protocols {

// Every accepted name, in Qt's spelling: A–Z, 0–9, F1–F24, Left, Right, Up, Down, Space,
// Return, Enter, Tab, Backspace, Home, End, PgUp, PgDown, Ins, Del and a few punctuation keys.
// Escape is not among them: it pauses the session.
std::span<const std::string_view> keyNames();

// The canonical spelling of `name` (matched without regard to case: "left", "LEFT" and "Left"
// are the same key), or nullopt when it is not a key name.
std::optional<std::string> canonicalKeyName(std::string_view name);

// "letters A-Z, digits 0-9, F1-F24, Left, Right, Up, Down, Space, Return, ..." for messages.
std::string keyNamesSummary();

} // namespace depthcue::protocols
