#pragma once

// The checks a session file passes before a session continues it (`depthcue run --resume`),
// beside the writer that then opens it: the header is this protocol's, every row is this
// subject's, protocol's and display's and follows the plan, and the sidecar (when there is one)
// names the same display file and refresh rate. All of it reads only: a refused resume leaves
// the file byte for byte as it was, torn tail included. What the session knows (the plan's
// seeds, the display) comes in as plain data, so results needs nothing of experiments.

#include "depthcue/results/session_writer.hpp"
#include "depthcue/results/trial_record.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace depthcue::results {

// What the resuming session expects of the file.
struct ResumeExpectation {
  std::vector<std::string> header; // this protocol's result columns (resultHeader)
  std::string subject;
  std::string protocolSha256;
  std::string displayName;
  std::string displayFile; // as the messages name it
  std::string displaySha256;
  double refreshHz = 0.0;                // the exposure frame rate
  std::vector<std::string> plannedSeeds; // trial_seed of planned trial i, in decimal
};

// A session file that passed the checks, and what the session goes on from.
struct ResumedSession {
  SessionFileContents contents; // for SessionWriter::resumeChecked
  std::vector<TrialRecord> records;
  std::optional<std::size_t> lastTrial; // the trial index of the last row; none without rows
  std::string adaptiveState;            // the last non-empty adaptive_state ("" when none)
  std::size_t adaptiveStateLine = 0;    // its line in the file (header: line 1)
  // When the session began: the sidecar's started_utc, else (no sidecar) the first row's, else
  // "" (neither).
  std::string startedUtc;
  std::vector<std::string> resumedUtc; // the sidecar's earlier resumes
};

// Reads `file` and its sidecar and checks them against `expected`; changes nothing. Throws
// IoError when the file cannot be read, and InputError with the file and line of the first
// problem:
//   "FILE: header differs from this protocol's result columns: column 3 is 'x', expected 'y'"
//   "FILE:LINE: the session is subject 'S02', not 'S05'"
//   "FILE:LINE: written by a protocol with SHA-256 ...; this protocol's is ... (resume with
//    the protocol file the session started with)"
//   "FILE:LINE: the session ran on display 'a', not 'b'"
//   "FILE:LINE: column 'trial': '7' is not the next trial of this session's plan"
//   "FILE:LINE: column 'trial_seed': '1' differs from the plan's seed 2 for trial 0"
//   "SIDECAR:LINE: the session ran on a display file with SHA-256 ...; FILE has ... (resume
//    with the display file the session started with)"
//   "SIDECAR:LINE: the session ran at 60 Hz; this display runs at 120 Hz"
// and a bad cell as fromRow reports it.
ResumedSession checkResume(const std::filesystem::path& file, const ResumeExpectation& expected);

// InputError "PATH: header differs from this protocol's result columns: ..." when the header
// read back is not `header`. Changes nothing.
void checkSessionHeader(const std::filesystem::path& path, const SessionFileContents& contents,
                        std::span<const std::string> header);

} // namespace depthcue::results
