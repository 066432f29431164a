#include "controller_support.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/parse_number.hpp"

#include <fmt/format.h>
#include <utility>

namespace depthcue::experiments::detail {

const std::string& specText(const TrialSpec& spec, std::string_view name) {
  const std::string* text = spec.parameter(name);
  if (text == nullptr) {
    // Every parameter a controller declares is in the specs it makes; a spec without it was
    // not made by this controller's specify().
    throw StateError("Controller::prepare",
                     fmt::format("the spec has no parameter '{}' (make it with specify())", name));
  }
  return *text;
}

double specReal(const TrialSpec& spec, std::string_view name) {
  return specToNumber(specText(spec, name));
}

int specInt(const TrialSpec& spec, std::string_view name) {
  const std::optional<long long> value = parseInteger(specText(spec, name));
  if (!value || !std::in_range<int>(*value)) {
    throw StateError("Controller::prepare",
                     fmt::format("the spec's parameter '{}' is not a whole number", name));
  }
  return static_cast<int>(*value);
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
