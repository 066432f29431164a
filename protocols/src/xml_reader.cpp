#include "xml_reader.hpp"

#include "depthcue/core/input_file.hpp"

#include "depthcue/core/parse_number.hpp"
#include "depthcue/core/text.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

namespace depthcue::protocols {

namespace {

template <typename T>
T requiredValue(const XmlElement& e, std::string_view attribute, std::optional<T> value) {
  if (!value) {
    e.failAttribute(attribute, "required");
  }
  return *std::move(value);
}

// An attribute's text, when present, as checkedValue reads it.
template <typename T, typename Range>
std::optional<T> optionalValue(const XmlElement& e, std::string_view attribute,
                               const std::optional<std::string>& text, const Range& range,
                               std::optional<T> (*parse)(std::string_view), std::string_view kind) {
  if (!text) {
    return std::nullopt;
  }
  return checkedValue(*text, range, parse, kind,
                      [&](const std::string& message) { e.failAttribute(attribute, message); });
}

// A file alone, for problems with the whole file ("a.xml: cannot open: ...").
SourceLocation fileLocation(const std::filesystem::path& path) {
  SourceLocation where;
  where.file = path.string();
  return where;
}

std::span<const std::string_view> asSpan(std::initializer_list<std::string_view> names) {
  return {names.begin(), names.size()};
}

} // namespace

std::string joinNames(std::span<const std::string_view> names) {
  std::string joined;
  for (std::string_view n : names) {
    joined += joined.empty() ? std::string(n) : fmt::format(", {}", n);
  }
  return joined;
}

// ---------------------------------------------------------------------------------------------

LineIndex::LineIndex(std::string_view text) : text_(text) {
  lineStarts_.push_back(0);
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') {
      lineStarts_.push_back(i + 1);
    }
  }
}

TextPosition LineIndex::position(std::size_t offset) const {
  offset = std::min(offset, text_.size());
  const auto next = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
  const std::size_t lineIndex = static_cast<std::size_t>(next - lineStarts_.begin()) - 1;
  const std::size_t start = lineStarts_[lineIndex];
  int column = 1;
  for (std::size_t i = start; i < offset; ++i) {
    // Count code points: UTF-8 continuation bytes (10xxxxxx) do not start a character.
    if ((static_cast<unsigned char>(text_[i]) & 0xC0U) != 0x80U) {
      ++column;
    }
  }
  return {static_cast<int>(lineIndex) + 1, column};
}

std::string readTextFile(const std::filesystem::path& path) {
  return readTextInput(path, fileLocation(path));
}

// ---------------------------------------------------------------------------------------------

XmlDocument::XmlDocument(std::string text, std::string sourceName)
    : text_(std::make_unique<std::string>(std::move(text))), sourceName_(std::move(sourceName)),
      lines_(std::make_unique<LineIndex>(*text_)), dom_(std::make_unique<pugi::xml_document>()) {
  // parse_default keeps comments, declarations and blank text out of the tree, so any text
  // node left is content the format does not allow.
  const pugi::xml_parse_result result =
      dom_->load_buffer(text_->data(), text_->size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    throw XmlError(fmt::format("not well-formed XML: {}", result.description()),
                   location(static_cast<std::size_t>(result.offset)));
  }
}

XmlDocument::XmlDocument(XmlDocument&&) noexcept = default;
XmlDocument& XmlDocument::operator=(XmlDocument&&) noexcept = default;
XmlDocument::~XmlDocument() = default;

XmlDocument XmlDocument::parse(std::string text, std::string sourceName) {
  return XmlDocument(std::move(text), std::move(sourceName));
}

SourceLocation XmlDocument::location(std::size_t offset, std::string field) const {
  const TextPosition p = lines_->position(offset);
  return {sourceName_, p.line, p.column, std::move(field)};
}

XmlElement XmlDocument::root(std::string_view expectedName) const {
  const pugi::xml_node element = dom_->document_element();
  if (!element) {
    throw XmlError(fmt::format("no root element, expected <{}>", expectedName),
                   location(text_->size()));
  }
  XmlElement root(*this, element);
  if (root.name() != expectedName) {
    throw XmlError(fmt::format("root element is <{}>, expected <{}>", root.name(), expectedName),
                   root.location());
  }
  return root;
}

XmlElement XmlDocument::versionedRoot(std::string_view expectedName, int supportedVersion) const {
  const XmlElement element = root(expectedName);
  const long long version = element.requiredInteger("version", IntegerRange{});
  if (version != supportedVersion) {
    element.failAttribute("version",
                          fmt::format("unsupported version {} (this build reads version {})",
                                      version, supportedVersion));
  }
  return element;
}

// ---------------------------------------------------------------------------------------------

std::string XmlElement::name() const {
  return node_.name();
}

SourceLocation XmlElement::location() const {
  // pugixml's offset points at the element's name; the '<' is one byte before it.
  const std::ptrdiff_t offset = node_.offset_debug();
  return document_->location(offset > 0 ? static_cast<std::size_t>(offset - 1) : 0);
}

SourceLocation XmlElement::elementLocation() const {
  SourceLocation where = location();
  where.field = fmt::format("element <{}>", name());
  return where;
}

void XmlElement::fail(std::string_view message) const {
  throw XmlError(std::string(message), elementLocation());
}

void XmlElement::failAttribute(std::string_view attribute, std::string_view message) const {
  throw XmlError(std::string(message), attributeLocation(attribute));
}

SourceLocation XmlElement::attributeLocation(std::string_view attribute) const {
  SourceLocation where = location();
  where.field = fmt::format("element <{}> attribute '{}'", name(), attribute);
  if (!has(attribute)) {
    return where;
  }
  // pugixml keeps no attribute offsets: scan the start tag for `attribute` followed by '='.
  const std::string& text = document_->text();
  const std::ptrdiff_t start = node_.offset_debug();
  char quote = 0;
  for (std::size_t i = start > 0 ? static_cast<std::size_t>(start) : 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quote != 0) {
      quote = c == quote ? 0 : quote;
      continue;
    }
    if (c == '"' || c == '\'') {
      quote = c;
      continue;
    }
    if (c == '>') {
      break;
    }
    if (isAsciiSpace(c) && text.compare(i + 1, attribute.size(), attribute) == 0) {
      std::size_t j = i + 1 + attribute.size();
      while (j < text.size() && isAsciiSpace(text[j])) {
        ++j;
      }
      if (j < text.size() && text[j] == '=') {
        return document_->location(i + 1, std::move(where.field));
      }
    }
  }
  return where;
}

void XmlElement::expectAttributes(std::initializer_list<std::string_view> known) const {
  for (const pugi::xml_attribute& a : node_.attributes()) {
    const std::string_view attributeName = a.name();
    if (std::find(known.begin(), known.end(), attributeName) == known.end()) {
      failAttribute(attributeName,
                    known.size() == 0
                        ? std::string("unknown (this element takes none)")
                        : fmt::format("unknown (known: {})", joinNames(asSpan(known))));
    }
  }
}

void XmlElement::expectChildren(std::initializer_list<std::string_view> known) const {
  for (const pugi::xml_node& child : node_.children()) {
    if (child.type() == pugi::node_element) {
      const std::string_view childName = child.name();
      if (std::find(known.begin(), known.end(), childName) == known.end()) {
        throw XmlError(fmt::format("unknown inside <{}> ({})", name(),
                                   known.size() == 0
                                       ? std::string("it takes no child elements")
                                       : fmt::format("known: {}", joinNames(asSpan(known)))),
                       XmlElement(*document_, child).elementLocation());
      }
    } else if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) {
      const std::ptrdiff_t offset = child.offset_debug();
      throw XmlError("unexpected text content",
                     document_->location(offset > 0 ? static_cast<std::size_t>(offset) : 0,
                                         fmt::format("element <{}>", name())));
    }
  }
}

bool XmlElement::has(std::string_view attribute) const {
  return static_cast<bool>(node_.attribute(std::string(attribute).c_str()));
}

std::optional<std::string> XmlElement::rawAttribute(std::string_view attribute) const {
  const pugi::xml_attribute a = node_.attribute(std::string(attribute).c_str());
  if (!a) {
    return std::nullopt;
  }
  return std::string(a.value());
}

std::optional<std::string> XmlElement::optionalString(std::string_view attribute) const {
  auto value = rawAttribute(attribute);
  if (value && value->empty()) {
    failAttribute(attribute, "must not be empty");
  }
  return value;
}

std::string XmlElement::requiredString(std::string_view attribute) const {
  return requiredValue(*this, attribute, optionalString(attribute));
}

std::optional<double> XmlElement::optionalNumber(std::string_view attribute,
                                                 const NumberRange& range) const {
  return optionalValue(*this, attribute, rawAttribute(attribute), range, parseDouble, "a number");
}

double XmlElement::requiredNumber(std::string_view attribute, const NumberRange& range) const {
  return requiredValue(*this, attribute, optionalNumber(attribute, range));
}

std::optional<long long> XmlElement::optionalInteger(std::string_view attribute,
                                                     const IntegerRange& range) const {
  return optionalValue(*this, attribute, rawAttribute(attribute), range, parseInteger,
                       "a whole number");
}

long long XmlElement::requiredInteger(std::string_view attribute, const IntegerRange& range) const {
  return requiredValue(*this, attribute, optionalInteger(attribute, range));
}

std::size_t XmlElement::requiredChoice(std::string_view attribute,
                                       std::span<const std::string_view> choices) const {
  const std::string text = requiredValue(*this, attribute, rawAttribute(attribute));
  const auto found = std::find(choices.begin(), choices.end(), text);
  if (found == choices.end()) {
    failAttribute(attribute, fmt::format("'{}' is not one of: {}", text, joinNames(choices)));
  }
  return static_cast<std::size_t>(found - choices.begin());
}

std::vector<XmlElement> XmlElement::children(std::string_view childName) const {
  std::vector<XmlElement> found;
  // pugixml's named range keeps the name pointer: the string must outlive the loop.
  const std::string key(childName);
  for (const pugi::xml_node& child : node_.children(key.c_str())) {
    found.emplace_back(*document_, child);
  }
  return found;
}

std::optional<XmlElement> XmlElement::optionalChild(std::string_view childName) const {
  auto found = children(childName);
  if (found.size() > 1) {
    throw XmlError(fmt::format("appears more than once inside <{}>", name()),
                   found[1].elementLocation());
  }
  if (found.empty()) {
    return std::nullopt;
  }
  return found.front();
}

XmlElement XmlElement::requiredChild(std::string_view childName) const {
  auto child = optionalChild(childName);
  if (!child) {
    fail(fmt::format("child element <{}>: required", childName));
  }
  return *child;
}

} // namespace depthcue::protocols
