#pragma once

// The sidecar JSON of a session (SESSION.json next to SESSION.csv): where the data came from.
// Written atomically (core's writeFileAtomically) when the session starts, and rewritten when it
// ends, is aborted, or is resumed; a reader never sees half a file.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace depthcue::results {

struct Provenance {
  std::string session; // the CSV's stem
  std::string subject;
  std::string resultsFile;
  std::string depthcueVersion; // passed in by the application layer (build_info.hpp)
  std::string gitSha;
  std::string protocolPath;
  std::string protocolSha256;
  std::string experiment;
  std::string displayPath;
  std::string displaySha256;
  std::string displayName;
  std::string displayKind;
  std::string glVendor;
  std::string glRenderer;
  std::string glVersion;
  double refreshHz = 0.0;
  // Presentation timing: the clock every timestamp in the CSV is on, the refresh rate
  // measured by timing swaps at session start (empty for a virtual clock), whether the
  // platform reports vertical-blank timing, the screen the subject saw, and every warning the
  // session raised about them (display file vs screen, nominal vs measured rate).
  std::string clock;
  std::optional<double> measuredRefreshHz;
  std::string vblankTiming;
  std::string screen;
  std::vector<std::string> warnings;
  std::uint64_t sessionSeed = 0;
  std::string observer; // "model (seed 12345)", later "gui"
  std::string host;
  std::string startedUtc;
  std::string endedUtc;                // empty while running
  std::string status;                  // "running", "complete", "aborted"
  std::vector<std::string> resumedUtc; // start time of every --resume
  std::size_t trialsPlanned = 0;
  std::size_t trialsCompleted = 0;
  // The adaptive tracks' estimates at the end or abort, one JSON object per track as
  // experiments::trackSummaryJson writes it (this module does not know the procedures);
  // written as "adaptive_tracks": [...] on one line, [] while running or without tracks.
  std::vector<std::string> adaptiveTracks;
};

// The JSON text: one key per line, keys in the order of the struct, snake_case; strings
// escaped per RFC 8259; refresh_hz with 17 significant digits; the seed as a decimal string
// (a JSON number cannot hold every 64-bit value exactly).
std::string provenanceJson(const Provenance& provenance);

// SESSION.csv -> SESSION.json.
std::filesystem::path sidecarPath(const std::filesystem::path& resultsFile);

void writeProvenance(const std::filesystem::path& path, const Provenance& provenance);

// Reads back the fields written by provenanceJson that a resumed session keeps (started_utc,
// resumed_utc) or checks (display_sha256, refresh_hz, with the sidecar's line of each for
// error messages); nullopt when the file is missing or empty (created with the session file,
// never written). InputError when a line is not ours.
struct KeptProvenance {
  std::string startedUtc;
  std::vector<std::string> resumedUtc;
  std::optional<std::string> displaySha256;
  std::size_t displaySha256Line = 0;
  std::optional<double> refreshHz;
  std::size_t refreshHzLine = 0;
  std::string protocolPath; // the protocol as the session was given it ("" when absent)
  std::string displayPath;  // the display file it ran on ("" when absent)
  std::string status;       // "running", "complete", "aborted" ("" when absent)
};
std::optional<KeptProvenance> readKeptProvenance(const std::filesystem::path& path);

// Now as ISO 8601 UTC with milliseconds, e.g. "2024-05-01T12:34:56.789Z".
std::string utcNow();
// This machine's host name ("unknown" when the system does not say).
std::string hostName();

} // namespace depthcue::results
