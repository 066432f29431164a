#include "bench_analyze_models.hpp"

#include "depthcue/app/bench_support.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/reports/factorial_anova.hpp"
#include "depthcue/reports/glmm.hpp"
#include "depthcue/results/csv_reader.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
#include <unistd.h>

namespace depthcue::app {

namespace {

// A within-subject study: `subjects` subjects each see display (2) x method (2) in equal
// shares of `rows` trials; rt_ms carries a subject offset and both effects, correct a
// subject's logit offset (SD 0.8) and both effects. No missing cells, so R's afex reads it as
// we do.
void writeWithinStudy(const std::filesystem::path& path, long long rows, long long subjects,
                      std::uint64_t seed) {
  static constexpr std::array<const char*, 2> displays = {"light_field", "monitor_2d"};
  static constexpr std::array<const char*, 2> methods = {"xray", "mip"};
  Random random(seed);
  std::vector<double> rtOffset, logitOffset;
  for (long long s = 0; s < subjects; ++s) {
    rtOffset.push_back(80.0 * random.normal());
    logitOffset.push_back(0.8 * random.normal());
  }
  std::string text = "subject,display,method,trial,correct,rt_ms\n";
  text.reserve(static_cast<std::size_t>(rows) * 44);
  for (long long i = 0; i < rows; ++i) {
    const auto s = static_cast<std::size_t>(i % subjects);
    const auto d = static_cast<std::size_t>((i / subjects) % 2);
    const auto m = static_cast<std::size_t>((i / subjects / 2) % 2);
    const double rtMs = 500.0 + rtOffset[s] - 40.0 * static_cast<double>(d) +
                        15.0 * static_cast<double>(m) + 120.0 * random.normal();
    const double eta =
        0.9 + logitOffset[s] - 0.7 * static_cast<double>(d) + 0.2 * static_cast<double>(m);
    const bool correct = random.chance(1.0 / (1.0 + std::exp(-eta)));
    text += fmt::format("p{:03},{},{},{},{},{:.3f}\n", s, displays[d], methods[m], i / subjects,
                        correct ? 1 : 0, rtMs);
  }
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) {
    throw IoError(fmt::format("{}: cannot write the benchmark file", path.string()));
  }
}

// Rscript on PATH, or none.
std::optional<std::string> findRscript() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::filesystem::path candidate = std::filesystem::path(dir) / "Rscript";
    if (!dir.empty() && ::access(candidate.c_str(), X_OK) == 0) {
      return candidate.string();
    }
  }
  return std::nullopt;
}

// Runs the peer script; its stdout's "key value" lines, or the reason there are none.
struct PeerRun {
  std::map<std::string, std::string> values;
  std::string failure;
};

PeerRun runPeer(const std::string& rscript, const std::filesystem::path& script,
                const std::filesystem::path& data, long long repeats) {
  PeerRun run;
  const std::string command = fmt::format("'{}' --vanilla '{}' '{}' {} 2>/dev/null", rscript,
                                          script.string(), data.string(), repeats);
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  if (!pipe) {
    run.failure = "could not start Rscript";
    return run;
  }
  std::string output;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe.get())) {
    output += buffer.data();
  }
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t space = line.find(' ');
    if (space != std::string::npos) {
      run.values[line.substr(0, space)] = line.substr(space + 1);
    }
  }
  if (!run.values.count("median_ms")) {
    run.failure = "Rscript ran but printed no timing (are r-cran-afex and r-cran-lme4 installed?)";
  }
  return run;
}

// The R side of each case: the same file, the same model, timed inside R (its start-up and
// package loading excluded), one warm-up run, then the median of `repeats`.
constexpr const char* kRmPeer = R"(suppressMessages(library(afex))
args <- commandArgs(TRUE); reps <- as.integer(args[2]); times <- c()
for (i in seq_len(reps + 1)) {
  t0 <- proc.time()[["elapsed"]]
  d <- read.csv(args[1])
  a <- suppressMessages(aov_car(rt_ms ~ Error(subject / (display * method)), data = d,
                                fun_aggregate = mean))
  times <- c(times, proc.time()[["elapsed"]] - t0)
}
cat("version", R.version.string, "afex", as.character(packageVersion("afex")), "\n")
cat("median_ms", 1000 * median(times[-1]), "\n")
cat("value", sprintf("%.17g", a$anova_table["display", "F"]), "\n")
)";

constexpr const char* kGlmmPeer = R"(suppressMessages(library(lme4))
args <- commandArgs(TRUE); reps <- as.integer(args[2]); times <- c()
for (i in seq_len(reps + 1)) {
  t0 <- proc.time()[["elapsed"]]
  d <- read.csv(args[1])
  m <- glmer(correct ~ display * method + (1 | subject), data = d, family = binomial,
             nAGQ = 10)
  times <- c(times, proc.time()[["elapsed"]] - t0)
}
cat("version", R.version.string, "lme4", as.character(packageVersion("lme4")), "\n")
cat("median_ms", 1000 * median(times[-1]), "\n")
cat("value", sprintf("%.17g", as.numeric(logLik(m))), "\n")
)";

} // namespace

int runModelBench(Streams& io, ModelCase which, long long rows, long long subjects,
                  long long repeats, bool peer) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / fmt::format("depthcue-bench-models-{}", getpid());
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "within.csv";
  struct Cleanup {
    std::filesystem::path dir;
    ~Cleanup() {
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
    }
  } cleanup{dir};
  writeWithinStudy(file, rows, subjects, 20261222);

  const bool rm = which == ModelCase::RmAnova;
  double value = 0.0; // display's F, or the GLMM's log-likelihood
  auto work = [&] {
    const results::Table table = results::readCsvFile(file);
    if (rm) {
      reports::FactorialRequest request;
      request.dv = "rt_ms";
      request.within = {"display", "method"};
      request.subject = "subject";
      const reports::FactorialReport r = reports::factorialReport(table, request, {});
      value = r.anova.effects.front().f;
    } else {
      reports::GlmmRequest request;
      request.correct = "correct";
      request.fixed = {"display", "method"};
      request.subject = "subject";
      request.options.quadraturePoints = 10;
      request.likelihoodRatioTests = false;
      value = reports::glmmReport(table, request, {}).fit.logLikelihood;
    }
  };
  const Timing timing = timeRuns(static_cast<int>(repeats), work);
  const char* what = rm ? "read + aggregate + display x method RM ANOVA"
                        : "read + cells + GLMM correct ~ display * method + (1 | subject), "
                          "10-point AGQ";
  io.out << fmt::format("file: {} trials of {} subjects\n", rows, subjects);
  io.out << fmt::format("depthcue {}: median {:.1f} ms (min {:.1f}, max {:.1f}) over {} runs; "
                        "{} = {:.17g}\n",
                        what, timing.medianMs(), timing.minMs(), timing.maxMs(), repeats,
                        rm ? "display F" : "log L", value);
  if (!peer) {
    io.out << "peer: not run (--no-peer)\n";
    return 0;
  }
  const std::optional<std::string> rscript = findRscript();
  if (!rscript) {
    io.out << "peer: Rscript is not on PATH; no peer measured on this machine\n";
    return 0;
  }
  const std::filesystem::path script = dir / "peer.R";
  std::ofstream(script) << (rm ? kRmPeer : kGlmmPeer);
  const PeerRun run = runPeer(*rscript, script, file, repeats);
  if (!run.failure.empty()) {
    io.out << fmt::format("peer: {}\n", run.failure);
    return 0;
  }
  const double peerMs = std::stod(run.values.at("median_ms"));
  const double peerValue = std::stod(run.values.at("value"));
  io.out << fmt::format("peer {} ({}): median {:.1f} ms; {} = {:.17g} (relative difference "
                        "{:.2g})\n",
                        rm ? "afex::aov_car" : "lme4::glmer(nAGQ = 10)",
                        run.values.count("version") ? run.values.at("version") : "R", peerMs,
                        rm ? "display F" : "log L", peerValue,
                        std::abs(peerValue - value) / std::abs(value));
  io.out << fmt::format("ratio: the peer's median / depthcue's = {:.2f}\n",
                        peerMs / timing.medianMs());
  return 0;
}

} // namespace depthcue::app
