#include "depthcue/protocols/transfer_function_xml.hpp"

#include "depthcue/protocols/xml_reader.hpp"

#include <cstdio>
#include <fmt/format.h>
#include <fstream>

namespace depthcue::protocols {

namespace {

TransferFunctionFile parseDocument(const XmlDocument& document) {
  const XmlElement root = document.root("depthcue-transfer-function");
  const long long version = root.requiredInteger("version", IntegerRange{});
  if (version != kTransferFunctionFormatVersion) {
    root.failAttribute("version",
                       fmt::format("unsupported version {} (this build reads version {})", version,
                                   kTransferFunctionFormatVersion));
  }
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

std::string escapeAttribute(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
    case '&':
      out += "&amp;";
      break;
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    case '"':
      out += "&quot;";
      break;
    default:
      out += c;
    }
  }
  return out;
}

} // namespace

TransferFunctionFile loadTransferFunction(const std::filesystem::path& path) {
  return parseDocument(XmlDocument::load(path));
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
  const std::string text = formatTransferFunction(function);
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw IoError(fmt::format("{}: cannot write transfer function", temporary.string()));
    }
    out << text;
    out.flush();
    if (!out) {
      throw IoError(fmt::format("{}: write failed", temporary.string()));
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw IoError(fmt::format("{}: cannot write transfer function", path.string()));
  }
}

} // namespace depthcue::protocols
