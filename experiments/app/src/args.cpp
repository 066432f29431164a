#include "depthcue/app/args.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/parse_number.hpp"
#include "depthcue/core/quoted_text.hpp"

#include <fmt/format.h>

namespace depthcue::app {

Args::Args(std::string command, std::vector<std::string> tokens)
    : command_(std::move(command)), tokens_(std::move(tokens)) {}

void Args::fail(std::string_view message) const {
  throw UsageError(fmt::format("depthcue {}: {}", command_, message));
}

std::optional<std::string> Args::take(std::string_view name, bool wantValue) {
  const std::string flagText = fmt::format("--{}", name);
  for (auto it = tokens_.begin(); it != tokens_.end(); ++it) {
    if (*it == "--") {
      break; // everything after "--" is positional
    }
    if (*it == flagText) {
      if (!wantValue) {
        tokens_.erase(it);
        return std::string{};
      }
      if (it + 1 == tokens_.end()) {
        fail(fmt::format("option '{}' needs a value", flagText));
      }
      std::string value = *(it + 1);
      tokens_.erase(it, it + 2);
      return value;
    }
    if (wantValue && it->starts_with(flagText + "=")) {
      std::string value = it->substr(flagText.size() + 1);
      tokens_.erase(it);
      return value;
    }
    if (!wantValue && it->starts_with(flagText + "=")) {
      fail(fmt::format("option '{}' takes no value", flagText));
    }
  }
  return std::nullopt;
}

bool Args::flag(std::string_view name) {
  bool seen = false;
  while (take(name, false)) {
    seen = true;
  }
  return seen;
}

std::optional<std::string> Args::option(std::string_view name) {
  std::optional<std::string> last;
  while (auto value = take(name, true)) {
    last = std::move(value);
  }
  return last;
}

std::vector<std::string> Args::options(std::string_view name) {
  std::vector<std::string> values;
  while (auto value = take(name, true)) {
    values.push_back(std::move(*value));
  }
  return values;
}

std::optional<double> Args::number(std::string_view name) {
  auto text = option(name);
  if (!text) {
    return std::nullopt;
  }
  return toReal(*text, fmt::format("--{}", name));
}

std::optional<long long> Args::integer(std::string_view name) {
  auto text = option(name);
  if (!text) {
    return std::nullopt;
  }
  return toInteger(*text, fmt::format("--{}", name));
}

bool Args::leadingWord(std::string_view word) {
  if (tokens_.empty() || tokens_.front() != word) {
    return false;
  }
  tokens_.erase(tokens_.begin());
  return true;
}

std::string Args::positional(std::string_view what) {
  for (auto it = tokens_.begin(); it != tokens_.end(); ++it) {
    if (*it == "--") {
      if (it + 1 == tokens_.end()) {
        break;
      }
      std::string value = *(it + 1);
      tokens_.erase(it + 1);
      return value;
    }
    if (!it->starts_with("--") || *it == "-") {
      std::string value = *it;
      tokens_.erase(it);
      return value;
    }
    // A negative number is a positional value, not an option.
    if (parseDouble(*it)) {
      std::string value = *it;
      tokens_.erase(it);
      return value;
    }
  }
  fail(fmt::format("missing {}", what));
}

std::vector<std::string> Args::positionals() {
  std::vector<std::string> values;
  for (auto it = tokens_.begin(); it != tokens_.end();) {
    if (*it == "--") {
      values.insert(values.end(), it + 1, tokens_.end());
      tokens_.erase(it, tokens_.end());
      break;
    }
    if (!it->starts_with("--") || parseDouble(*it)) {
      values.push_back(*it);
      it = tokens_.erase(it);
    } else {
      ++it;
    }
  }
  return values;
}

void Args::finish() const {
  if (tokens_.empty()) {
    return;
  }
  const std::string& first = tokens_.front();
  if (first.starts_with("--")) {
    fail(fmt::format("unknown option {} (see 'depthcue {} --help')", quotedText(first), command_));
  }
  fail(fmt::format("unexpected argument {} (see 'depthcue {} --help')", quotedText(first),
                   command_));
}

std::optional<double> Args::parseDouble(std::string_view text) {
  return depthcue::parseDouble(text);
}

std::optional<long long> Args::parseInteger(std::string_view text) {
  return depthcue::parseInteger(text);
}

double Args::toReal(std::string_view text, std::string_view what) const {
  auto value = parseDouble(text);
  if (!value) {
    fail(fmt::format("{}: {} {}", what, quotedText(text), notADoubleReason(text)));
  }
  return *value;
}

std::vector<double> Args::toNumberList(std::string_view text, std::size_t count,
                                       std::string_view what, std::string_view shape) const {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string_view piece = text.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    const auto value = parseDouble(piece);
    if (!value) {
      values.clear();
      break;
    }
    values.push_back(*value);
    if (comma == std::string_view::npos) {
      break;
    }
    start = comma + 1;
  }
  if (values.size() != count) {
    fail(fmt::format("{}: {} is not {}", what, quotedText(text), shape));
  }
  return values;
}

long long Args::toInteger(std::string_view text, std::string_view what) const {
  auto value = parseInteger(text);
  if (!value) {
    fail(fmt::format("{}: {} is not a whole number", what, quotedText(text)));
  }
  return *value;
}

} // namespace depthcue::app
