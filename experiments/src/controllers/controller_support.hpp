#pragma once

// Shared by the four controllers: reading a resolved spec, checking response names.

#include "depthcue/experiments/controller.hpp"

#include <string_view>
#include <vector>

namespace depthcue::experiments::detail {

// The spec's value of a parameter the controller always resolves (asserts it is there).
const std::string& specText(const TrialSpec& spec, std::string_view name);
double specReal(const TrialSpec& spec, std::string_view name);
int specInt(const TrialSpec& spec, std::string_view name);
bool specFlag(const TrialSpec& spec, std::string_view name);
std::vector<double> specList(const TrialSpec& spec, std::string_view name);

// Throws XmlError at the protocol's <experiment> when its key responses are not exactly
// `names` (e.g. left and right).
void requireKeyResponses(const protocols::Protocol& protocol, std::string_view controller,
                         std::initializer_list<std::string_view> names);

} // namespace depthcue::experiments::detail
