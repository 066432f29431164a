#include "depthcue/protocols/xml_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

namespace depthcue::protocols {

namespace {

std::string joinNames(std::initializer_list<std::string_view> names) {
  std::string joined;
  for (std::string_view n : names) {
    joined += joined.empty() ? std::string(n) : fmt::format(", {}", n);
  }
  return joined;
}

bool isXmlSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// Formats a bound without trailing zeros: 0, 0.5, 90.
std::string bound(double value) {
  return fmt::format("{}", value);
}

} // namespace

std::optional<double> parseNumber(std::string_view text) {
  if (text.empty()) {
    return std::nullopt;
  }
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (*begin == '+') {
    ++begin; // from_chars rejects a leading '+', which XML Schema's xs:double allows
  }
  double value = 0.0;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc{} || ptr != end || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::optional<long long> parseInteger(std::string_view text) {
  if (text.empty()) {
    return std::nullopt;
  }
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (*begin == '+') {
    ++begin;
  }
  long long value = 0;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc{} || ptr != end) {
    return std::nullopt;
  }
  return value;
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

// ---------------------------------------------------------------------------------------------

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

// ---------------------------------------------------------------------------------------------

XmlDocument::XmlDocument(std::string text, std::string sourceName)
    : text_(std::make_unique<std::string>(std::move(text))), sourceName_(std::move(sourceName)),
      lines_(std::make_unique<LineIndex>(*text_)), dom_(std::make_unique<pugi::xml_document>()) {
  // parse_default keeps comments, declarations and blank text out of the tree, so any text
  // node left is content the format does not allow.
  const pugi::xml_parse_result result =
      dom_->load_buffer(text_->data(), text_->size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    throw XmlError(fmt::format("{}: not well-formed XML: {}",
                               location(static_cast<std::size_t>(result.offset)),
                               result.description()));
  }
}

XmlDocument::XmlDocument(XmlDocument&&) noexcept = default;
XmlDocument& XmlDocument::operator=(XmlDocument&&) noexcept = default;
XmlDocument::~XmlDocument() = default;

XmlDocument XmlDocument::load(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw IoError(fmt::format("{}: cannot open: {}", path.string(), std::strerror(errno)));
  }
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) {
    throw IoError(fmt::format("{}: cannot read: {}", path.string(), std::strerror(errno)));
  }
  return XmlDocument(std::move(content).str(), path.string());
}

XmlDocument XmlDocument::parse(std::string text, std::string sourceName) {
  return XmlDocument(std::move(text), std::move(sourceName));
}

std::string XmlDocument::location(std::size_t offset) const {
  const TextPosition p = lines_->position(offset);
  return fmt::format("{}:{}:{}", sourceName_, p.line, p.column);
}

XmlElement XmlDocument::root(std::string_view expectedName) const {
  const pugi::xml_node element = dom_->document_element();
  if (!element) {
    throw XmlError(
        fmt::format("{}: no root element, expected <{}>", location(text_->size()), expectedName));
  }
  XmlElement root(*this, element);
  if (root.name() != expectedName) {
    throw XmlError(fmt::format("{}: root element is <{}>, expected <{}>", root.location(),
                               root.name(), expectedName));
  }
  return root;
}

// ---------------------------------------------------------------------------------------------

std::string XmlElement::name() const {
  return node_.name();
}

std::string XmlElement::location() const {
  // pugixml's offset points at the element's name; the '<' is one byte before it.
  const std::ptrdiff_t offset = node_.offset_debug();
  return document_->location(offset > 0 ? static_cast<std::size_t>(offset - 1) : 0);
}

void XmlElement::fail(std::string_view message) const {
  throw XmlError(fmt::format("{}: element <{}>: {}", location(), name(), message));
}

void XmlElement::failAttribute(std::string_view attribute, std::string_view message) const {
  throw XmlError(fmt::format("{}: element <{}> attribute '{}': {}", attributeLocation(attribute),
                             name(), attribute, message));
}

std::string XmlElement::attributeLocation(std::string_view attribute) const {
  if (!node_.attribute(std::string(attribute).c_str())) {
    return location();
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
    if (isXmlSpace(c) && text.compare(i + 1, attribute.size(), attribute) == 0) {
      std::size_t j = i + 1 + attribute.size();
      while (j < text.size() && isXmlSpace(text[j])) {
        ++j;
      }
      if (j < text.size() && text[j] == '=') {
        return document_->location(i + 1);
      }
    }
  }
  return location();
}

void XmlElement::expectAttributes(std::initializer_list<std::string_view> known) const {
  for (const pugi::xml_attribute& a : node_.attributes()) {
    const std::string_view attributeName = a.name();
    if (std::find(known.begin(), known.end(), attributeName) == known.end()) {
      failAttribute(attributeName, known.size() == 0
                                       ? std::string("unknown (this element takes none)")
                                       : fmt::format("unknown (known: {})", joinNames(known)));
    }
  }
}

void XmlElement::expectChildren(std::initializer_list<std::string_view> known) const {
  for (const pugi::xml_node& child : node_.children()) {
    if (child.type() == pugi::node_element) {
      const std::string_view childName = child.name();
      if (std::find(known.begin(), known.end(), childName) == known.end()) {
        const XmlElement unknown(*document_, child);
        throw XmlError(fmt::format("{}: element <{}>: unknown inside <{}> ({})", unknown.location(),
                                   childName, name(),
                                   known.size() == 0 ? std::string("it takes no child elements")
                                                     : fmt::format("known: {}", joinNames(known))));
      }
    } else if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) {
      const std::ptrdiff_t offset = child.offset_debug();
      throw XmlError(fmt::format(
          "{}: element <{}>: unexpected text content",
          document_->location(offset > 0 ? static_cast<std::size_t>(offset) : 0), name()));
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
  auto value = optionalString(attribute);
  if (!value) {
    failAttribute(attribute, "required");
  }
  return *value;
}

std::optional<double> XmlElement::optionalNumber(std::string_view attribute,
                                                 const NumberRange& range) const {
  const auto text = rawAttribute(attribute);
  if (!text) {
    return std::nullopt;
  }
  const auto value = parseNumber(*text);
  if (!value) {
    failAttribute(attribute, fmt::format("'{}' is not a number", *text));
  }
  if (!range.contains(*value)) {
    failAttribute(attribute, fmt::format("{} is out of range ({})", *text, range.describe()));
  }
  return value;
}

double XmlElement::requiredNumber(std::string_view attribute, const NumberRange& range) const {
  const auto value = optionalNumber(attribute, range);
  if (!value) {
    failAttribute(attribute, "required");
  }
  return *value;
}

std::optional<long long> XmlElement::optionalInteger(std::string_view attribute,
                                                     const IntegerRange& range) const {
  const auto text = rawAttribute(attribute);
  if (!text) {
    return std::nullopt;
  }
  const auto value = parseInteger(*text);
  if (!value) {
    failAttribute(attribute, fmt::format("'{}' is not a whole number", *text));
  }
  if (!range.contains(*value)) {
    failAttribute(attribute, fmt::format("{} is out of range ({})", *text, range.describe()));
  }
  return value;
}

long long XmlElement::requiredInteger(std::string_view attribute, const IntegerRange& range) const {
  const auto value = optionalInteger(attribute, range);
  if (!value) {
    failAttribute(attribute, "required");
  }
  return *value;
}

std::size_t XmlElement::requiredChoice(std::string_view attribute,
                                       std::span<const std::string_view> choices) const {
  const auto text = rawAttribute(attribute);
  if (!text) {
    failAttribute(attribute, "required");
  }
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (*text == choices[i]) {
      return i;
    }
  }
  std::string known;
  for (std::string_view c : choices) {
    known += known.empty() ? std::string(c) : fmt::format(", {}", c);
  }
  failAttribute(attribute, fmt::format("'{}' is not one of: {}", *text, known));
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
    throw XmlError(fmt::format("{}: element <{}>: appears more than once inside <{}>",
                               found[1].location(), childName, name()));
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
