#pragma once

// A strict reading layer over pugixml, shared by every depthcue XML format (display
// descriptions, experiment protocols). pugixml returns silent defaults for missing or
// misspelt attributes; these helpers instead demand required attributes, parse numbers with
// std::from_chars (whole text, locale-independent), check ranges, reject unknown elements and
// attributes, and report every problem as one line:
//
//   file.xml:12:5: element <projector> attribute 'xMm': required
//
// Columns count characters (UTF-8 code points) from 1; lines count from 1.

#include "depthcue/core/error.hpp"

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <pugixml.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace depthcue::protocols {

// Malformed or invalid XML content; the message starts with "file:line:column: ".
class XmlError : public InputError {
public:
  using InputError::InputError;
};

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

class XmlElement;

// One parsed XML file together with its text, so errors can name line and column.
class XmlDocument {
public:
  // Reads and parses a file. Throws IoError when it cannot be read, XmlError when it is not
  // well-formed XML. `sourceName` in messages is the path as given.
  static XmlDocument load(const std::filesystem::path& path);
  // Parses text already in memory; `sourceName` stands for the file in messages.
  static XmlDocument parse(std::string text, std::string sourceName);

  XmlDocument(XmlDocument&&) noexcept;
  XmlDocument& operator=(XmlDocument&&) noexcept;
  ~XmlDocument();

  // The root element, checked to be named `expectedName` (XmlError otherwise).
  XmlElement root(std::string_view expectedName) const;

  const std::string& sourceName() const { return sourceName_; }
  // "file:line:column" for a byte offset into the text.
  std::string location(std::size_t offset) const;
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
  // "file:line:column" of the element's '<'.
  std::string location() const;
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

  // Exactly one child element named `childName`.
  XmlElement requiredChild(std::string_view childName) const;
  // At most one.
  std::optional<XmlElement> optionalChild(std::string_view childName) const;
  // Every child element named `childName`, in document order.
  std::vector<XmlElement> children(std::string_view childName) const;

private:
  std::string attributeLocation(std::string_view attribute) const;
  std::optional<std::string> rawAttribute(std::string_view attribute) const;

  const XmlDocument* document_;
  pugi::xml_node node_;
};

// Strict number parsing shared with other readers: the whole text must be the number
// (an optional leading '+' is accepted), finite; nullopt otherwise.
std::optional<double> parseNumber(std::string_view text);
std::optional<long long> parseInteger(std::string_view text);

} // namespace depthcue::protocols
