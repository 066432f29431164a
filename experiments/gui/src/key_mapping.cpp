#include "depthcue/gui/key_mapping.hpp"

#include "depthcue/protocols/key_names.hpp"

#include <QKeySequence>
#include <QString>

namespace depthcue::gui {

std::optional<int> qtKeyOf(std::string_view keyName) {
  const auto canonical = protocols::canonicalKeyName(keyName);
  if (!canonical) {
    return std::nullopt;
  }
  const QKeySequence sequence =
      QKeySequence::fromString(QString::fromStdString(*canonical), QKeySequence::PortableText);
  if (sequence.count() != 1) {
    return std::nullopt;
  }
  const int key = sequence[0].key();
  if (key == Qt::Key_unknown || sequence[0].keyboardModifiers() != Qt::NoModifier) {
    return std::nullopt;
  }
  return key;
}

std::optional<std::string> keyNameOf(int qtKey) {
  // Keypad digits and Enter arrive as the same keys with KeypadModifier, which the caller
  // drops; the name is the key's own.
  const QString text = QKeySequence(qtKey).toString(QKeySequence::PortableText);
  const auto canonical = protocols::canonicalKeyName(text.toStdString());
  if (!canonical) {
    return std::nullopt;
  }
  return canonical;
}

} // namespace depthcue::gui
