#include "depthcue/results/resume.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/results/provenance.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace depthcue::results {

namespace fs = std::filesystem;

namespace {

std::string headerDifference(std::span<const std::string> found,
                             std::span<const std::string> wanted) {
  for (std::size_t i = 0; i < std::max(found.size(), wanted.size()); ++i) {
    const std::string f = i < found.size() ? found[i] : std::string("(none)");
    const std::string w = i < wanted.size() ? wanted[i] : std::string("(none)");
    if (f != w) {
      return fmt::format("column {} is '{}', expected '{}'", i + 1, f, w);
    }
  }
  return {};
}

SourceLocation lineOf(const fs::path& file, std::size_t line, std::string field = {}) {
  return SourceLocation{file.string(), static_cast<int>(line), 0, std::move(field)};
}

// One row: this subject's, protocol's and display's, and the plan's next trial after
// `lastTrial`.
void checkRow(const TrialRecord& row, const SourceLocation& where,
              const ResumeExpectation& expected, const std::optional<std::size_t>& lastTrial) {
  if (row.subject != expected.subject) {
    throw InputError(fmt::format("the session is subject {}, not {}", quotedText(row.subject),
                                 quotedText(expected.subject)),
                     where);
  }
  if (row.protocolSha256 != expected.protocolSha256) {
    throw InputError(fmt::format("written by a protocol with SHA-256 {}; this protocol's is {} "
                                 "(resume with the protocol file the session started with)",
                                 row.protocolSha256, expected.protocolSha256),
                     where);
  }
  if (row.display != expected.displayName) {
    throw InputError(fmt::format("the session ran on display {}, not '{}'", quotedText(row.display),
                                 expected.displayName),
                     where);
  }
  SourceLocation cell = where;
  if (row.trial >= expected.plannedSeeds.size() || (lastTrial && row.trial <= *lastTrial)) {
    cell.field = "column 'trial'";
    throw InputError(fmt::format("{} is not the next trial of this session's plan",
                                 quotedText(std::to_string(row.trial))),
                     cell);
  }
  if (row.trialSeed != expected.plannedSeeds[row.trial]) {
    cell.field = "column 'trial_seed'";
    throw InputError(fmt::format("{} differs from the plan's seed {} for trial {}",
                                 quotedText(row.trialSeed), expected.plannedSeeds[row.trial],
                                 row.trial),
                     cell);
  }
}

// The sidecar names the display file's SHA-256 and the refresh rate the session ran at; a
// display file edited in place keeps its name, so the name check alone would let a resumed
// session go on with other stimuli.
void checkSidecar(const fs::path& sidecar, const KeptProvenance& kept,
                  const ResumeExpectation& expected) {
  if (kept.displaySha256 && *kept.displaySha256 != expected.displaySha256) {
    throw InputError(fmt::format("the session ran on a display file with SHA-256 {}; {} has {} "
                                 "(resume with the display file the session started with)",
                                 *kept.displaySha256, expected.displayFile, expected.displaySha256),
                     lineOf(sidecar, kept.displaySha256Line));
  }
  if (kept.refreshHz && *kept.refreshHz != expected.refreshHz) {
    throw InputError(fmt::format("the session ran at {:.17g} Hz; this display runs at {:.17g} Hz",
                                 *kept.refreshHz, expected.refreshHz),
                     lineOf(sidecar, kept.refreshHzLine));
  }
}

} // namespace

void checkSessionHeader(const fs::path& path, const SessionFileContents& contents,
                        std::span<const std::string> header) {
  const std::string difference = headerDifference(contents.header, header);
  if (!difference.empty()) {
    throw InputError(
        fmt::format("header differs from this protocol's result columns: {}", difference),
        SourceLocation{path.string(), 0, 0, ""});
  }
}

ResumedSession checkResume(const fs::path& file, const ResumeExpectation& expected) {
  ResumedSession resumed;
  resumed.contents = readSessionFile(file);
  const SessionFileContents& contents = resumed.contents;
  checkSessionHeader(file, contents, expected.header);
  for (std::size_t r = 0; r < contents.rows.size(); ++r) {
    const std::size_t line = r + 2; // the header is line 1
    TrialRecord row = fromRow(contents.header, contents.rows[r], file.string(), line);
    checkRow(row, lineOf(file, line), expected, resumed.lastTrial);
    resumed.lastTrial = row.trial;
    if (!row.adaptiveState.empty()) {
      resumed.adaptiveState = row.adaptiveState;
      resumed.adaptiveStateLine = line;
    }
    resumed.records.push_back(std::move(row));
  }
  const fs::path sidecar = sidecarPath(file);
  if (const std::optional<KeptProvenance> kept = readKeptProvenance(sidecar)) {
    checkSidecar(sidecar, *kept, expected);
    resumed.startedUtc = kept->startedUtc;
    resumed.resumedUtc = kept->resumedUtc;
  } else if (!resumed.records.empty()) {
    // No sidecar (lost, or killed before it was written): the session began with its first
    // trial, whose start the file holds.
    resumed.startedUtc = resumed.records.front().startedUtc;
  }
  return resumed;
}

} // namespace depthcue::results
