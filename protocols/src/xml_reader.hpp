#pragma once

// A strict reading layer over pugixml, shared by every depthcue XML format (display
// descriptions, experiment protocols, transfer functions) and private to protocols/, so
// pugixml stays out of every public header. pugixml returns silent defaults for missing or
// misspelt attributes; these helpers instead demand required attributes, parse numbers with
// core's parseDouble / parseInteger (whole text, locale-independent), check ranges, reject
// unknown elements and attributes, and report every problem as an XmlError located at its
// element or attribute:
//
//   file.xml:12:5: element <projector> attribute 'xMm': required
//
// Columns count characters (UTF-8 code points) from 1; lines count from 1.

#include "depthcue/core/error.hpp"
#include "depthcue/protocols/enum_names.hpp"
#include "depthcue/protocols/value_range.hpp"
#include "depthcue/protocols/xml_error.hpp"

#include <cstddef>
#include <filesystem>
#include <fmt/format.h>
#include <initializer_list>
#include <memory>
#include <optional>
#include <pugixml.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace depthcue::protocols {

struct TextPosition {
  int line = 1;   // from 1
  int column = 1; // from 1, in characters
};

// Maps byte offsets of a text to line:column positions.
class LineIndex {
public:
  explicit LineIndex(std::string_view text);
  TextPosition position(std::size_t offset) const;

private:
  std::string_view text_;
  std::vector<std::size_t> lineStarts_;
};

class XmlElement;

// The whole content of a file, for parsing; IoError "path: cannot open: reason" (or "cannot
// read") otherwise.
std::string readTextFile(const std::filesystem::path& path);

// One parsed XML file together with its text, so errors can name line and column.
class XmlDocument {
public:
  // Parses text (readTextFile for a file); `sourceName` stands for the file in messages.
  // Throws XmlError when it is not well-formed XML.
  static XmlDocument parse(std::string text, std::string sourceName);

  XmlDocument(XmlDocument&&) noexcept;
  XmlDocument& operator=(XmlDocument&&) noexcept;
  ~XmlDocument();

  // The root element, checked to be named `expectedName` (XmlError otherwise).
  XmlElement root(std::string_view expectedName) const;
  // The root, checked to be named `expectedName` and to have version="`supportedVersion`".
  // The version is checked before anything else: a newer file may use what this build does
  // not know.
  XmlElement versionedRoot(std::string_view expectedName, int supportedVersion) const;

  const std::string& sourceName() const { return sourceName_; }
  // The file, line and column of a byte offset into the text, about `field`.
  SourceLocation location(std::size_t offset, std::string field = {}) const;
  const std::string& text() const { return *text_; }

private:
  XmlDocument(std::string text, std::string sourceName);

  // Behind pointers so the index and the DOM keep pointing at the same text after a move.
  std::unique_ptr<std::string> text_;
  std::string sourceName_;
  std::unique_ptr<LineIndex> lines_;
  std::unique_ptr<pugi::xml_document> dom_;
};

// A checked view of one element. Every accessor reports problems with this element's
// position (or its attribute's position) as an XmlError; none returns a silent default.
class XmlElement {
public:
  XmlElement(const XmlDocument& document, pugi::xml_node node)
      : document_(&document), node_(node) {}

  std::string name() const;
  // File, line and column of the element's '<' (no field).
  SourceLocation location() const;
  // Where `attribute` is written, about "element <name> attribute 'attribute'"; the
  // element's place when the attribute is absent.
  SourceLocation attributeLocation(std::string_view attribute) const;
  const XmlDocument& document() const { return *document_; }

  // "loc: element <name>: message"
  [[noreturn]] void fail(std::string_view message) const;
  // "loc: element <name> attribute 'attr': message", at the attribute when it is present.
  [[noreturn]] void failAttribute(std::string_view attribute, std::string_view message) const;

  // Rejects any attribute not in `known`, listing the known ones.
  void expectAttributes(std::initializer_list<std::string_view> known) const;
  // Rejects child elements not in `known` and any non-blank text content.
  void expectChildren(std::initializer_list<std::string_view> known) const;

  bool has(std::string_view attribute) const;
  // Non-empty text.
  std::string requiredString(std::string_view attribute) const;
  std::optional<std::string> optionalString(std::string_view attribute) const;
  double requiredNumber(std::string_view attribute, const NumberRange& range) const;
  std::optional<double> optionalNumber(std::string_view attribute, const NumberRange& range) const;
  long long requiredInteger(std::string_view attribute, const IntegerRange& range) const;
  std::optional<long long> optionalInteger(std::string_view attribute,
                                           const IntegerRange& range) const;
  // One of `choices`, exactly (case-sensitive); returns its index in `choices`.
  std::size_t requiredChoice(std::string_view attribute,
                             std::span<const std::string_view> choices) const;
  // One of an enum's spellings, as that enum.
  template <typename Enum, std::size_t N>
  Enum requiredChoice(std::string_view attribute, const EnumNames<Enum, N>& spellings) const {
    return static_cast<Enum>(requiredChoice(attribute, spellings.names));
  }

  // Exactly one child element named `childName`.
  XmlElement requiredChild(std::string_view childName) const;
  // At most one.
  std::optional<XmlElement> optionalChild(std::string_view childName) const;
  // Every child element named `childName`, in document order.
  std::vector<XmlElement> children(std::string_view childName) const;

private:
  // Where the element is, about "element <name>".
  SourceLocation elementLocation() const;
  std::optional<std::string> rawAttribute(std::string_view attribute) const;

  const XmlDocument* document_;
  pugi::xml_node node_;
};

// "a, b, c": the names a message lists as known.
std::string joinNames(std::span<const std::string_view> names);

// `text` parsed by `parse` (core's parseDouble or parseInteger) and checked against `range`
// (NumberRange, IntegerRange). On a problem calls `fail(message)`, which throws: "'x' is not
// `kind`" ("a number", "a whole number") or "5 is out of range (must be > 0)".
template <typename Range, typename Parse, typename Fail>
auto checkedValue(std::string_view text, const Range& range, Parse parse, std::string_view kind,
                  Fail fail) {
  const auto value = parse(text);
  if (!value) {
    fail(fmt::format("'{}' is not {}", text, kind));
  }
  if (!range.contains(*value)) {
    fail(fmt::format("{} is out of range ({})", text, range.describe()));
  }
  return *value;
}

} // namespace depthcue::protocols
