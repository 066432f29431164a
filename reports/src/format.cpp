#include "depthcue/reports/format.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>

namespace depthcue::reports {

std::optional<Format> parseFormat(std::string_view name) {
  if (name == "text") {
    return Format::Text;
  }
  if (name == "json") {
    return Format::Json;
  }
  if (name == "csv") {
    return Format::Csv;
  }
  if (name == "markdown") {
    return Format::Markdown;
  }
  return std::nullopt;
}

std::string human(double x) {
  if (std::isinf(x)) {
    return x > 0 ? "Inf" : "-Inf";
  }
  return fmt::format("{:.6g}", x);
}

std::string human(const std::optional<double>& x) {
  return x ? human(*x) : "NA";
}

std::string human(double x, int digits) {
  if (std::isinf(x)) {
    return x > 0 ? "Inf" : "-Inf";
  }
  return fmt::format("{:.{}g}", x, digits);
}

std::string human(const std::optional<double>& x, int digits) {
  return x ? human(*x, digits) : "NA";
}

int distinguishingDigits(std::span<const double> values, int least) {
  for (int digits = least; digits < 17; ++digits) {
    std::map<std::string, double> printed;
    bool distinct = true;
    for (const double v : values) {
      const auto [it, added] = printed.emplace(human(v, digits), v);
      if (!added && it->second != v) {
        distinct = false;
        break;
      }
    }
    if (distinct) {
      return digits;
    }
  }
  return 17;
}

std::string apaNumber(double x, int decimals) {
  const std::string text = fmt::format("{:.{}f}", x, decimals);
  if (text.rfind("0.", 0) == 0) {
    return text.substr(1);
  }
  if (text.rfind("-0.", 0) == 0) {
    return fmt::format("-{}", text.substr(2));
  }
  return text;
}

std::string apaP(double p) {
  return p < 0.001 ? std::string("p < .001") : fmt::format("p = {}", apaNumber(p, 3));
}

std::string humanP(double p) {
  return p < 2.2e-16 ? "< 2.2e-16" : fmt::format("{:.5g}", p);
}

std::string exactCsv(double x) {
  if (std::isinf(x)) {
    return x > 0 ? "inf" : "-inf";
  }
  return std::isnan(x) ? "" : fmt::format("{:.17g}", x);
}

std::string exactCsv(const std::optional<double>& x) {
  return x ? exactCsv(*x) : "";
}

std::string counted(std::size_t count, std::string_view noun) {
  return fmt::format("{} {}{}", count, noun, count == 1 ? "" : "s");
}

std::string textTable(const Rows& rows) {
  std::vector<std::size_t> width;
  for (const auto& row : rows) {
    width.resize(std::max(width.size(), row.size()), 0);
    for (std::size_t c = 0; c < row.size(); ++c) {
      width[c] = std::max(width[c], row[c].size());
    }
  }
  std::string out;
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c == 0) {
        line += fmt::format("{:<{}}", row[c], width[c]);
      } else {
        line += fmt::format("  {:>{}}", row[c], width[c]);
      }
    }
    while (!line.empty() && line.back() == ' ') {
      line.pop_back();
    }
    out += line + "\n";
  }
  return out;
}

std::string markdownCell(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

std::string markdownTable(const Rows& rows) {
  std::string out;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    out += "|";
    for (const std::string& cell : rows[r]) {
      out += fmt::format(" {} |", markdownCell(cell));
    }
    out += "\n";
    if (r == 0) {
      out += "|";
      for (std::size_t c = 0; c < rows[r].size(); ++c) {
        out += c == 0 ? " :--- |" : " ---: |";
      }
      out += "\n";
    }
  }
  return out;
}

} // namespace depthcue::reports
