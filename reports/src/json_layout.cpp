#include "depthcue/reports/json_layout.hpp"

#include "depthcue/core/json_text.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace depthcue::reports {

namespace {

// nlohmann's own dump would write 87.0 as "87.0" and 0.95 as "0.95"; the documented form is
// {:.17g} ("87", "0.94999999999999996"), and infinity, which JSON lacks, as a string.
std::string numberText(double x) {
  if (std::isnan(x)) {
    return "null";
  }
  if (std::isinf(x)) {
    return x > 0 ? "\"inf\"" : "\"-inf\"";
  }
  return fmt::format("{:.17g}", x);
}

// `value` on one line, ", " between elements and ": " after keys.
void appendInline(std::string& out, const Json& value) {
  switch (value.type()) {
  case Json::value_t::object: {
    out += '{';
    bool first = true;
    for (const auto& [key, item] : value.items()) {
      out += first ? "" : ", ";
      first = false;
      out += jsonString(key) + ": ";
      appendInline(out, item);
    }
    out += '}';
    break;
  }
  case Json::value_t::array: {
    out += '[';
    for (std::size_t i = 0; i < value.size(); ++i) {
      out += i ? ", " : "";
      appendInline(out, value[i]);
    }
    out += ']';
    break;
  }
  case Json::value_t::string:
    out += jsonString(value.get_ref<const std::string&>());
    break;
  case Json::value_t::number_float:
    out += numberText(value.get<double>());
    break;
  case Json::value_t::number_integer:
    out += std::to_string(value.get<std::int64_t>());
    break;
  case Json::value_t::number_unsigned:
    out += std::to_string(value.get<std::uint64_t>());
    break;
  case Json::value_t::boolean:
    out += value.get<bool>() ? "true" : "false";
    break;
  default: // null, and the binary and discarded values reports never hold
    out += "null";
    break;
  }
}

} // namespace

Json orNull(const std::optional<double>& x) {
  return x ? Json(*x) : Json(nullptr);
}

std::string jsonText(const Json& report, std::initializer_list<std::string_view> listKeys) {
  std::string out = "{\n";
  std::size_t left = report.size();
  for (const auto& [key, value] : report.items()) {
    out += "  " + jsonString(key) + ": ";
    if (value.is_array() && !value.empty() &&
        std::find(listKeys.begin(), listKeys.end(), key) != listKeys.end()) {
      out += "[\n";
      for (std::size_t i = 0; i < value.size(); ++i) {
        out += "    ";
        appendInline(out, value[i]);
        out += i + 1 < value.size() ? ",\n" : "\n";
      }
      out += "  ]";
    } else {
      appendInline(out, value);
    }
    out += --left > 0 ? ",\n" : "\n";
  }
  return out + "}\n";
}

} // namespace depthcue::reports
