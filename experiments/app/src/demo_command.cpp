#include "command_list.hpp"

#include "depthcue/app/data_paths.hpp"
#include "session_support.hpp"

#include "depthcue/app/build_info.hpp"
#include "depthcue/core/atomic_file.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/sha256.hpp"
#include "depthcue/results/csv_field.hpp"
#include "depthcue/results/pooling.hpp"
#include "depthcue/results/session_writer.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <map>
#include <ostream>

namespace depthcue::app {

namespace {

namespace fs = std::filesystem;

// The bundled files (data_paths.hpp: found at run time).
const fs::path kSource = repositoryDir();

struct SessionFile {
  std::string subject;
  std::string displayKind;
  fs::path file;
};

// Per-session scores (one row per session, as the study analysed them): proportion correct
// and median reaction time of the main trials.
std::string sessionSummaryCsv(const results::Table& pooled) {
  const std::size_t cSession = pooled.columnIndex("session");
  const std::size_t cSubject = pooled.columnIndex("subject");
  const std::size_t cKind = pooled.columnIndex("display_kind");
  const std::size_t cPractice = pooled.columnIndex("practice");
  const std::size_t cCorrect = pooled.columnIndex("correct");
  const std::size_t cRt = pooled.columnIndex("reaction_time_ms");
  struct Acc {
    std::string subject, kind;
    double correct = 0.0;
    std::size_t n = 0;
    std::vector<double> rts;
  };
  // Keyed by display and session: the same subject's sessions on two displays share a name.
  std::map<std::pair<std::string, std::string>, Acc> bySession;
  for (std::size_t r = 0; r < pooled.rowCount(); ++r) {
    if (pooled.cell(r, cPractice) == "1") {
      continue;
    }
    Acc& acc =
        bySession[{std::string(pooled.cell(r, cKind)), std::string(pooled.cell(r, cSession))}];
    acc.subject = pooled.cell(r, cSubject);
    acc.kind = pooled.cell(r, cKind);
    if (const auto c = pooled.number(r, cCorrect)) {
      acc.correct += *c;
      ++acc.n;
    }
    if (const auto rt = pooled.number(r, cRt)) {
      acc.rts.push_back(*rt);
    }
  }
  const std::vector<std::string> header = {"session", "subject", "display_kind",
                                           "proportion_correct", "median_rt_ms"};
  std::string csv = results::csvRecord(header);
  for (auto& [key, acc] : bySession) {
    std::string median;
    if (!acc.rts.empty()) {
      std::sort(acc.rts.begin(), acc.rts.end());
      const std::size_t m = acc.rts.size() / 2;
      median = fmt::format(
          "{:.17g}", acc.rts.size() % 2 == 1 ? acc.rts[m] : 0.5 * (acc.rts[m - 1] + acc.rts[m]));
    }
    const std::vector<std::string> row = {
        key.second, acc.subject, acc.kind,
        acc.n > 0 ? fmt::format("{:.17g}", acc.correct / static_cast<double>(acc.n)) : "", median};
    csv += results::csvRecord(row);
  }
  return csv;
}

// Per display and condition: main trials, proportion correct, median reaction time.
void printConditionSummary(const results::Table& pooled, std::ostream& out) {
  const std::size_t cKind = pooled.columnIndex("display_kind");
  const std::size_t cPractice = pooled.columnIndex("practice");
  const std::size_t cLevel = pooled.columnIndex("stimulus_level");
  const std::size_t cCorrect = pooled.columnIndex("correct");
  const std::size_t cRt = pooled.columnIndex("reaction_time_ms");
  struct Acc {
    double correct = 0.0;
    std::size_t n = 0;
    std::vector<double> rts;
  };
  std::map<std::pair<std::string, double>, Acc> cells;
  for (std::size_t r = 0; r < pooled.rowCount(); ++r) {
    if (pooled.cell(r, cPractice) == "1") {
      continue;
    }
    const double level = pooled.number(r, cLevel).value_or(-1.0);
    Acc& acc = cells[{std::string(pooled.cell(r, cKind)), level}];
    if (const auto c = pooled.number(r, cCorrect)) {
      acc.correct += *c;
      ++acc.n;
    }
    if (const auto rt = pooled.number(r, cRt)) {
      acc.rts.push_back(*rt);
    }
  }
  out << "per condition (main trials, all subjects):\n";
  out << fmt::format("  {:<14} {:>10} {:>7} {:>10} {:>14}\n", "display", "level", "trials",
                     "correct", "median rt ms");
  for (auto& [key, acc] : cells) {
    std::sort(acc.rts.begin(), acc.rts.end());
    const std::string level = key.second < 0 ? std::string("-") : fmt::format("{:.6g}", key.second);
    const std::string median =
        acc.rts.empty() ? std::string("NA") : fmt::format("{:.1f}", acc.rts[acc.rts.size() / 2]);
    out << fmt::format("  {:<14} {:>10} {:>7} {:>9.1f}% {:>14}\n", key.first, level, acc.n,
                       acc.n > 0 ? 100.0 * acc.correct / static_cast<double>(acc.n) : 0.0, median);
  }
}

int runAnalyzeInProcess(std::vector<std::string> tokens, Streams& io) {
  Args args("analyze", std::move(tokens));
  return analyzeCommand().run(args, io);
}

int runDemo(Args& args, Streams& io) {
  const std::string protocolFile =
      args.option("protocol").value_or((kSource / "protocols/experiments/demo.xml").string());
  const std::string lightFieldFile =
      args.option("light-field")
          .value_or((kSource / "protocols/displays/holovizio-96.xml").string());
  const std::string monitorFile =
      args.option("monitor").value_or((kSource / "protocols/displays/monitor-2d.xml").string());
  const fs::path out = args.option("out").value_or("demo-results");
  const long long subjects = args.integer("subjects").value_or(4);
  args.finish();
  if (subjects < 1 || subjects > 99) {
    args.fail(fmt::format("--subjects {}: must be between 1 and 99", subjects));
  }
  const auto start = std::chrono::steady_clock::now();
  const protocols::Protocol base = protocols::loadProtocol(protocolFile);
  std::vector<SessionFile> sessions;
  for (const std::string& displayFile : {lightFieldFile, monitorFile}) {
    const protocols::Protocol protocol =
        base.withDisplay(protocols::loadDisplay(displayFile), sha256FileHex(displayFile));
    const auto controller = configuredController(protocol);
    const std::string kind(protocols::displayKindName(protocol.display().kind()));
    for (long long s = 1; s <= subjects; ++s) {
      const std::string subject = fmt::format("S{:02d}", s);
      const auto observer = makeObserver(args, "model", protocol, *controller, subject, {});
      experiments::SessionOptions options;
      options.subjectId = subject;
      options.outDir = out / kind;
      options.depthcueVersion = std::string(versionString());
      options.gitSha = std::string(gitSha());
      const experiments::SessionResult result =
          experiments::runSession(protocol, *controller, *observer, options);
      io.out << fmt::format("{} on {}: {} trials -> {}\n", subject, protocol.display().name(),
                            result.rowsWritten, result.resultsFile.string());
      io.out.flush();
      sessions.push_back({subject, kind, result.resultsFile});
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  io.out << fmt::format("{} sessions in {:.1f} s\n\n", sessions.size(), seconds);

  std::vector<std::string> files;
  for (const SessionFile& s : sessions) {
    files.push_back(s.file.string());
  }
  const results::Table pooled = results::poolCsvFiles(files);
  printConditionSummary(pooled, io.out);

  // The study's analysis: one score per session, one-way ANOVA over the display.
  const fs::path summary = out / "sessions_summary.csv";
  writeFileAtomically(summary, sessionSummaryCsv(pooled));
  io.out << fmt::format("\nproportion correct per session ({}), by display:\n", summary.string());
  int rc = runAnalyzeInProcess(
      {summary.string(), "--dv", "proportion_correct", "--factor", "display_kind"}, io);
  if (rc != 0) {
    return rc;
  }
  // Only the light field carries the depth cue; the 2D monitor's answers sit at chance, where
  // a psychometric function has nothing to fit.
  io.out << "\npsychometric fit on the light field (main trials pooled over subjects):\n";
  std::vector<std::string> fit = files;
  for (const char* t :
       {"--fit", "psychometric", "--level", "stimulus_level", "--correct", "correct", "--where",
        "practice=0", "--where", "display_kind=light-field"}) {
    fit.emplace_back(t);
  }
  rc = runAnalyzeInProcess(fit, io);
  io.out << fmt::format("\nresult files: {}/<display kind>/*.csv; pool them with "
                        "'depthcue analyze'\n",
                        out.string());
  return rc;
}

} // namespace

const Command& demoCommand() {
  static const Command command{
      "demo", "run the demo protocol for model subjects on the light field and a 2D monitor",
      "usage: depthcue demo [--subjects N] [--out DIR] [--protocol FILE]\n"
      "                     [--light-field FILE] [--monitor FILE]\n\n"
      "Runs protocols/experiments/demo.xml headless for N model subjects (default 4: S01 ...)\n"
      "on the light field display (default protocols/displays/holovizio-96.xml) and on the 2D\n"
      "monitor (default protocols/displays/monitor-2d.xml), writes one CSV per session under\n"
      "DIR/<display kind>/ (default DIR: demo-results; existing files are kept, new ones get\n"
      "the next free name), then prints per-condition summaries, the one-way ANOVA of each\n"
      "session's proportion correct by display, and a psychometric fit on the light field.\n",
      runDemo};
  return command;
}

} // namespace depthcue::app
