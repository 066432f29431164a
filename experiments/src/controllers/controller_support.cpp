#include "controller_support.hpp"

#include <cassert>
#include <charconv>
#include <fmt/format.h>

namespace depthcue::experiments::detail {

const std::string& specText(const TrialSpec& spec, std::string_view name) {
  const std::string* text = spec.parameter(name);
  assert(text != nullptr);
  return *text;
}

double specReal(const TrialSpec& spec, std::string_view name) {
  return specToNumber(specText(spec, name));
}

int specInt(const TrialSpec& spec, std::string_view name) {
  const std::string& text = specText(spec, name);
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  assert(ec == std::errc() && end == text.data() + text.size());
  (void)end;
  (void)ec;
  return value;
}

bool specFlag(const TrialSpec& spec, std::string_view name) {
  return specText(spec, name) == "true";
}

std::vector<double> specList(const TrialSpec& spec, std::string_view name) {
  std::vector<double> values;
  std::string_view text = specText(spec, name);
  while (!text.empty()) {
    const std::size_t space = text.find(' ');
    values.push_back(specToNumber(text.substr(0, space)));
    text = space == std::string_view::npos ? std::string_view() : text.substr(space + 1);
  }
  return values;
}

void requireKeyResponses(const protocols::Protocol& protocol, std::string_view controller,
                         std::initializer_list<std::string_view> names) {
  const auto& keys = protocol.responses().keys;
  bool ok = keys.size() == names.size() && !protocol.responses().number;
  for (std::string_view name : names) {
    ok = ok && protocol.responses().key(name) != nullptr;
  }
  if (!ok) {
    std::string wanted;
    for (std::string_view name : names) {
      wanted += fmt::format("{}'{}'", wanted.empty() ? "" : " and ", name);
    }
    throw protocols::XmlError(fmt::format("{}: {} needs exactly the key responses {}",
                                          protocol.experimentLocation(), controller, wanted));
  }
}

} // namespace depthcue::experiments::detail
