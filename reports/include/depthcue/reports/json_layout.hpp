#pragma once

// Reports are built as nlohmann::ordered_json (keys in the documented order) and written in
// the one layout docs/analyze-json.md shows: one top-level key per line, the elements of the
// long lists (groups, fits) one per line, everything else on one line.

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

namespace depthcue::reports {

using Json = nlohmann::ordered_json;

// An optional quantity: its value, or null when undefined.
Json orNull(const std::optional<double>& x);

// The JSON text of `report`, a top-level object. Numbers that are not integers are written
// with 17 significant digits (`{:.17g}`, so parsing gives back the exact double), +-infinity
// as the strings "inf" / "-inf" and NaN as null; strings through depthcue::jsonString (as
// every depthcue JSON writer escapes them). The arrays under `listKeys` hold one element per
// line.
std::string jsonText(const Json& report, std::initializer_list<std::string_view> listKeys);

} // namespace depthcue::reports
