#include "depthcue/results/result_schema.hpp"

#include "depthcue/core/error.hpp"

#include <algorithm>
#include <array>
#include <fmt/format.h>

namespace depthcue::results {

namespace {

// Every fixed column in file order; the condition columns go after the last leading one.
constexpr std::array kColumns = {
    ResultColumn{"session", "", "session id: the result file's name without .csv"},
    ResultColumn{"subject", "", "subject id as given to --subject"},
    ResultColumn{"protocol", "", "protocol file name"},
    ResultColumn{"protocol_sha256", "", "SHA-256 of the protocol file's bytes"},
    ResultColumn{"display", "", "display name (the display file's name attribute)"},
    ResultColumn{"display_kind", "", "light-field, monitor-2d or stereo-monitor"},
    ResultColumn{"experiment", "", "controller id, e.g. depth-discrimination"},
    ResultColumn{"block", "", "block number: 0 for practice, main blocks from 1"},
    ResultColumn{"trial", "",
                 "trial index, 0-based in run order, practice included (the index of "
                 "deriveTrialSeed and of `depthcue render --trial`)"},
    ResultColumn{"practice", "", "1 for a practice trial, 0 otherwise"},
    ResultColumn{"trial_seed", "",
                 "deriveTrialSeed(session seed, trial), decimal; regenerates the stimulus"},
    ResultColumn{"stimulus_digest", "", "sceneDigest of the trial's scene, 16 hex digits"},
    ResultColumn{"stimulus_level", "experiment's level unit (depth-discrimination: mm)",
                 "the stimulus level of an adaptive or level-driven trial; empty when none"},
    ResultColumn{"adaptive", "",
                 "id of the staircase / QUEST that chose the level; empty when none"},
    ResultColumn{"adaptive_state", "",
                 "serialised state of that procedure after this trial's answer (restored by "
                 "--resume); empty when none"},
    ResultColumn{"expected", "", "the correct response (focus-squares: empty)"},
    ResultColumn{"response", "",
                 "the observer's response; focus-squares: the focus setting entered, in mm"},
    ResultColumn{"correct", "", "1 or 0; empty where there is nothing to score"},
    ResultColumn{"error_size", "", "|response - expected| for counting answers; empty otherwise"},
    ResultColumn{"reaction_time_ms", "ms",
                 "from the stimulus's first flip to the response (a person: the key event; a "
                 "model observer: its simulated time); empty when not measured"},
    ResultColumn{"exposure_ms", "ms", "frames_shown / refresh rate, the exposure actually shown"},
    ResultColumn{"frames_shown", "", "frames rendered and presented during the exposure"},
    ResultColumn{"frames_dropped", "",
                 "frames that missed their refresh, as measured by a presenter on a real "
                 "display; empty for a headless session (a virtual clock has no deadline to "
                 "miss, so nothing is measured)"},
    ResultColumn{"onset_s", "s",
                 "the stimulus's first flip on the session clock (sidecar 'clock'); empty on "
                 "a virtual clock"},
    ResultColumn{"response_s", "s",
                 "the answer's key or mouse event on the session clock; empty when not measured"},
    ResultColumn{"flip_times_ms", "ms",
                 "every exposure flip after the first, from the first, space-separated; empty "
                 "on a virtual clock"},
    ResultColumn{"early_responses", "",
                 "response keys pressed after the trial began but before the stimulus's first "
                 "flip (they do not answer); empty when not measured"},
    ResultColumn{"rotation_deg", "deg",
                 "2D with mouse: total arcball rotation during the trial; empty otherwise"},
    ResultColumn{"rotation_ms", "ms",
                 "2D with mouse: time spent rotating (button held and moving); empty otherwise"},
    ResultColumn{"render_ms", "ms", "wall-clock time spent rendering the exposure (this machine)"},
    ResultColumn{"started_utc", "", "wall-clock start of the trial, ISO 8601 UTC"},
};

constexpr std::string_view kLastLeading = "stimulus_digest";

constexpr std::size_t leadingCount() {
  std::size_t n = 0;
  while (kColumns[n].name != kLastLeading) {
    ++n;
  }
  return n + 1;
}

} // namespace

std::span<const ResultColumn> leadingResultColumns() {
  return std::span(kColumns).first(leadingCount());
}

std::span<const ResultColumn> trailingResultColumns() {
  return std::span(kColumns).subspan(leadingCount());
}

std::vector<std::string> resultHeader(std::span<const std::string> factorNames) {
  std::vector<std::string> header;
  for (const ResultColumn& c : leadingResultColumns()) {
    header.emplace_back(c.name);
  }
  const auto isFixed = [](std::string_view name) {
    return std::any_of(kColumns.begin(), kColumns.end(),
                       [&](const ResultColumn& c) { return c.name == name; });
  };
  for (std::size_t i = 0; i < factorNames.size(); ++i) {
    const std::string& name = factorNames[i];
    if (name.empty()) {
      throw InputError("a factor has an empty name");
    }
    if (isFixed(name)) {
      throw InputError(
          fmt::format("factor '{}' has the name of a result column; rename the factor", name));
    }
    if (std::find(factorNames.begin(), factorNames.begin() + static_cast<std::ptrdiff_t>(i),
                  name) != factorNames.begin() + static_cast<std::ptrdiff_t>(i)) {
      throw InputError(fmt::format("factor '{}' appears twice", name));
    }
    header.push_back(name);
  }
  for (const ResultColumn& c : trailingResultColumns()) {
    header.emplace_back(c.name);
  }
  return header;
}

std::size_t columnPosition(std::span<const std::string> header, std::string_view name) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) {
    throw StateError("results::columnPosition", fmt::format("the header has no column '{}'", name));
  }
  return static_cast<std::size_t>(it - header.begin());
}

std::size_t columnPosition(std::string_view file, std::span<const std::string> header,
                           std::string_view name) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) {
    throw InputError(fmt::format("no column '{}'; not a depthcue session file", name),
                     SourceLocation{std::string(file), 1, 0, {}});
  }
  return static_cast<std::size_t>(it - header.begin());
}

} // namespace depthcue::results
