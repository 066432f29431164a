#pragma once

// Protocol key names (protocols/key_names.hpp, Qt's spelling) to Qt key codes and back.

#include <optional>
#include <string>
#include <string_view>

namespace depthcue::gui {

// The Qt::Key of a protocol key name (any case); nullopt for a name Qt does not read as one
// key.
std::optional<int> qtKeyOf(std::string_view keyName);
// The protocol key name of a Qt::Key, nullopt for keys no protocol can name (Escape, Shift).
std::optional<std::string> keyNameOf(int qtKey);

} // namespace depthcue::gui
