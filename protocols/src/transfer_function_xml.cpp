#include "depthcue/protocols/transfer_function_xml.hpp"

#include "depthcue/core/atomic_file.hpp"
#include "xml_reader.hpp"

#include <fmt/format.h>
#include <string_view>

namespace depthcue::protocols {

namespace {

TransferFunctionFile parseDocument(const XmlDocument& document) {
  const XmlElement root =
      document.versionedRoot("depthcue-transfer-function", kTransferFunctionFormatVersion);
  root.expectAttributes({"version", "name"});
  root.expectChildren({"point"});
  TransferFunctionFile out;
  out.name = root.optionalString("name").value_or("");
  const NumberRange unit = NumberRange::closedInterval(0.0, 1.0);
  for (const XmlElement& p : root.children("point")) {
    p.expectAttributes({"value", "r", "g", "b", "a"});
    p.expectChildren({});
    TransferFunctionPointXml point;
    point.value = p.requiredNumber("value", unit);
    point.r = p.requiredNumber("r", unit);
    point.g = p.requiredNumber("g", unit);
    point.b = p.requiredNumber("b", unit);
    point.a = p.requiredNumber("a", unit);
    if (!out.points.empty() && !(point.value > out.points.back().value)) {
      p.failAttribute("value", fmt::format("{} must be greater than the previous point's {}",
                                           point.value, out.points.back().value));
    }
    out.points.push_back(point);
  }
  if (out.points.empty()) {
    root.fail("at least one <point> is required");
  }
  return out;
}

// `text` inside a double-quoted attribute: the characters XML gives meaning there as entities.
std::string escapeAttribute(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const std::string_view entity = c == '&'   ? "&amp;"
                                    : c == '<' ? "&lt;"
                                    : c == '>' ? "&gt;"
                                    : c == '"' ? "&quot;"
                                               : "";
    if (entity.empty()) {
      out += c;
    } else {
      out += entity;
    }
  }
  return out;
}

} // namespace

TransferFunctionFile loadTransferFunction(const std::filesystem::path& path) {
  return parseTransferFunction(readTextFile(path), path.string());
}

TransferFunctionFile parseTransferFunction(std::string xml, std::string sourceName) {
  return parseDocument(XmlDocument::parse(std::move(xml), std::move(sourceName)));
}

std::string formatTransferFunction(const TransferFunctionFile& function) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format("<depthcue-transfer-function version=\"{}\" name=\"{}\">\n",
                     kTransferFunctionFormatVersion, escapeAttribute(function.name));
  for (const TransferFunctionPointXml& p : function.points) {
    out += fmt::format(
        "  <point value=\"{:.17g}\" r=\"{:.17g}\" g=\"{:.17g}\" b=\"{:.17g}\" a=\"{:.17g}\"/>\n",
        p.value, p.r, p.g, p.b, p.a);
  }
  out += "</depthcue-transfer-function>\n";
  return out;
}

void saveTransferFunction(const std::filesystem::path& path, const TransferFunctionFile& function) {
  writeFileAtomically(path, formatTransferFunction(function));
}

} // namespace depthcue::protocols
