#include "depthcue/results/provenance.hpp"

#include "depthcue/core/atomic_file.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/json_text.hpp"
#include "depthcue/core/parse_number.hpp"
#include "depthcue/results/result_schema.hpp"

#include <chrono>
#include <ctime>
#include <fmt/format.h>
#include <fstream>
#include <string_view>
#include <unistd.h>

namespace depthcue::results {

namespace fs = std::filesystem;

namespace {

// The inverse of jsonString for the strings it writes.
std::optional<std::string> unescape(std::string_view quoted) {
  if (quoted.size() < 2 || quoted.front() != '"' || quoted.back() != '"') {
    return std::nullopt;
  }
  std::string out;
  for (std::size_t i = 1; i + 1 < quoted.size(); ++i) {
    char c = quoted[i];
    if (c == '\\') {
      if (i + 2 >= quoted.size()) {
        return std::nullopt;
      }
      c = quoted[++i];
      switch (c) {
      case 'n':
        out += '\n';
        break;
      case 'r':
        out += '\r';
        break;
      case 't':
        out += '\t';
        break;
      case '"':
      case '\\':
        out += c;
        break;
      default:
        return std::nullopt;
      }
    } else {
      out += c;
    }
  }
  return out;
}

} // namespace

std::string provenanceJson(const Provenance& p) {
  std::string resumed = "[";
  for (std::size_t i = 0; i < p.resumedUtc.size(); ++i) {
    resumed += (i > 0 ? ", " : "") + jsonString(p.resumedUtc[i]);
  }
  resumed += "]";
  std::string out = "{\n";
  const auto add = [&out](std::string_view key, const std::string& value, bool last = false) {
    out += fmt::format("  \"{}\": {}{}\n", key, value, last ? "" : ",");
  };
  add("results_format", std::to_string(kResultFormatVersion));
  add("session", jsonString(p.session));
  add("subject", jsonString(p.subject));
  add("results_file", jsonString(p.resultsFile));
  add("depthcue_version", jsonString(p.depthcueVersion));
  add("git_sha", jsonString(p.gitSha));
  add("protocol", jsonString(p.protocolPath));
  add("protocol_sha256", jsonString(p.protocolSha256));
  add("experiment", jsonString(p.experiment));
  add("display_file", jsonString(p.displayPath));
  add("display_sha256", jsonString(p.displaySha256));
  add("display_name", jsonString(p.displayName));
  add("display_kind", jsonString(p.displayKind));
  add("gl_vendor", jsonString(p.glVendor));
  add("gl_renderer", jsonString(p.glRenderer));
  add("gl_version", jsonString(p.glVersion));
  add("refresh_hz", fmt::format("{:.17g}", p.refreshHz));
  add("clock", jsonString(p.clock));
  add("measured_refresh_hz",
      p.measuredRefreshHz ? fmt::format("{:.17g}", *p.measuredRefreshHz) : std::string("null"));
  add("vblank_timing", jsonString(p.vblankTiming));
  add("screen", jsonString(p.screen));
  std::string warnings = "[";
  for (std::size_t i = 0; i < p.warnings.size(); ++i) {
    warnings += (i > 0 ? ", " : "") + jsonString(p.warnings[i]);
  }
  add("warnings", warnings + "]");
  add("session_seed", jsonString(std::to_string(p.sessionSeed)));
  add("observer", jsonString(p.observer));
  add("host", jsonString(p.host));
  add("started_utc", jsonString(p.startedUtc));
  add("ended_utc", p.endedUtc.empty() ? std::string("null") : jsonString(p.endedUtc));
  add("resumed_utc", resumed);
  add("status", jsonString(p.status));
  add("trials_planned", std::to_string(p.trialsPlanned));
  add("trials_completed", std::to_string(p.trialsCompleted));
  std::string tracks = "[";
  for (std::size_t i = 0; i < p.adaptiveTracks.size(); ++i) {
    tracks += (i > 0 ? ", " : "") + p.adaptiveTracks[i];
  }
  add("adaptive_tracks", tracks + "]", true);
  out += "}\n";
  return out;
}

fs::path sidecarPath(const fs::path& resultsFile) {
  fs::path p = resultsFile;
  p.replace_extension(".json");
  return p;
}

void writeProvenance(const fs::path& path, const Provenance& provenance) {
  writeFileAtomically(path, provenanceJson(provenance));
}

std::optional<KeptProvenance> readKeptProvenance(const fs::path& path) {
  std::ifstream in(path);
  if (!in) {
    return std::nullopt;
  }
  // Empty: created with the session file and never written (killed before the session's
  // first write of it), which says no more than a missing one.
  if (in.peek() == std::ifstream::traits_type::eof()) {
    return std::nullopt;
  }
  KeptProvenance kept;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::string_view v(line);
    const auto strip = [&v](std::string_view key) {
      const std::string prefix = fmt::format("  \"{}\": ", key);
      if (v.substr(0, prefix.size()) != prefix) {
        return false;
      }
      v.remove_prefix(prefix.size());
      if (!v.empty() && v.back() == ',') {
        v.remove_suffix(1);
      }
      return true;
    };
    const auto bad = [&]() {
      return InputError(fmt::format("{}:{}: not a line depthcue writes", path.string(), number));
    };
    if (strip("started_utc")) {
      auto s = unescape(v);
      if (!s) {
        throw bad();
      }
      kept.startedUtc = *s;
    } else if (strip("protocol")) {
      auto s = unescape(v);
      if (!s) {
        throw bad();
      }
      kept.protocolPath = *s;
    } else if (strip("display_file")) {
      auto s = unescape(v);
      if (!s) {
        throw bad();
      }
      kept.displayPath = *s;
    } else if (strip("status")) {
      auto s = unescape(v);
      if (!s) {
        throw bad();
      }
      kept.status = *s;
    } else if (strip("display_sha256")) {
      auto s = unescape(v);
      if (!s) {
        throw bad();
      }
      kept.displaySha256 = *s;
      kept.displaySha256Line = number;
    } else if (strip("refresh_hz")) {
      kept.refreshHz = parseDouble(v);
      if (!kept.refreshHz) {
        throw bad();
      }
      kept.refreshHzLine = number;
    } else if (strip("resumed_utc")) {
      if (v.size() < 2 || v.front() != '[' || v.back() != ']') {
        throw bad();
      }
      v = v.substr(1, v.size() - 2);
      while (!v.empty()) {
        const std::size_t comma = v.find("\", \"");
        const std::string_view item =
            v.substr(0, comma == std::string_view::npos ? v.size() : comma + 1);
        auto s = unescape(item);
        if (!s) {
          throw bad();
        }
        kept.resumedUtc.push_back(*s);
        v = comma == std::string_view::npos ? std::string_view() : v.substr(comma + 3);
      }
    }
  }
  return kept;
}

std::string utcNow() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}.{:03}Z", tm.tm_year + 1900, tm.tm_mon + 1,
                     tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
}

std::string hostName() {
  char buffer[256] = {};
  if (::gethostname(buffer, sizeof(buffer) - 1) != 0 || buffer[0] == '\0') {
    return "unknown";
  }
  return buffer;
}

} // namespace depthcue::results
