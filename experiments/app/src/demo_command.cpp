#include "command_list.hpp"

#include "depthcue/app/data_paths.hpp"
#include "session_support.hpp"

#include "depthcue/app/build_info.hpp"
#include "depthcue/core/atomic_file.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/sha256.hpp"
#include "depthcue/reports/glmm.hpp"
#include "depthcue/reports/one_way.hpp"
#include "depthcue/reports/psychometric_fits.hpp"
#include "depthcue/reports/session_summary.hpp"
#include "depthcue/results/csv_reader.hpp"
#include "depthcue/results/pooling.hpp"
#include "depthcue/results/session_writer.hpp"

#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <ostream>

namespace depthcue::app {

namespace {

namespace fs = std::filesystem;

int runDemo(Args& args, Streams& io) {
  const std::string protocolFile =
      args.option("protocol").value_or(bundledFile("protocols/experiments/demo.xml").string());
  const std::string lightFieldFile =
      args.option("light-field")
          .value_or(bundledFile("protocols/displays/holovizio-96.xml").string());
  const std::string monitorFile =
      args.option("monitor").value_or(bundledFile("protocols/displays/monitor-2d.xml").string());
  const fs::path out = args.option("out").value_or("demo-results");
  const long long subjects = args.integer("subjects").value_or(4);
  args.finish();
  if (subjects < 1 || subjects > 99) {
    args.fail(fmt::format("--subjects {}: must be between 1 and 99", subjects));
  }
  const auto start = std::chrono::steady_clock::now();
  const protocols::Protocol base = protocols::loadProtocol(protocolFile);
  std::vector<std::string> files;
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
      files.push_back(result.resultsFile.string());
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  io.out << fmt::format("{} sessions in {:.1f} s\n\n", files.size(), seconds);

  const results::Table pooled = results::poolCsvFiles(files);
  io.out << reports::conditionText(reports::conditionSummaries(pooled));

  // The study's analysis: one score per session, one-way ANOVA over the display, of the
  // summary file as written.
  const fs::path summary = out / "sessions_summary.csv";
  const std::string summaryCsv = reports::sessionScoresCsv(reports::sessionScores(pooled));
  writeFileAtomically(summary, summaryCsv);
  io.out << fmt::format("\nproportion correct per session ({}), by display:\n", summary.string());
  const reports::OneWayReport anova =
      reports::oneWayReport(results::parseCsv(summaryCsv, summary.string()), "proportion_correct",
                            "display_kind", {}, reports::TestChoice{});
  io.out << reports::render(anova, reports::Format::Text);
  // Only the light field carries the depth cue; the 2D monitor's answers sit at chance, where
  // a psychometric function has nothing to fit.
  io.out << "\npsychometric fit on the light field (main trials pooled over subjects):\n";
  reports::FitRequest fit;
  fit.level = "stimulus_level";
  fit.correct = "correct";
  const reports::FitReport fits =
      reports::fitReport(pooled, fit, {{"practice", "0"}, {"display_kind", "light-field"}});
  io.out << reports::render(fits, reports::Format::Text);
  // The honest trial-level test: every answer, nested in its subject, who saw both displays.
  io.out << "\ntrial-level GLMM of the main trials (each subject on both displays):\n";
  reports::GlmmRequest glmm;
  glmm.correct = "correct";
  glmm.fixed = {"display_kind"};
  glmm.subject = "subject";
  glmm.options.quadraturePoints = 10;
  io.out << reports::render(reports::glmmReport(pooled, glmm, {{"practice", "0"}}),
                            reports::Format::Text);
  io.out << fmt::format("\nresult files: {}/<display kind>/*.csv; pool them with "
                        "'depthcue analyze'\n",
                        out.string());
  return 0;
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
