#include "bench_analyze_models.hpp"
#include "benchmark_list.hpp"

#include "depthcue/analysis/anova.hpp"
#include "depthcue/app/bench_support.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/results/csv_reader.hpp"
#include "depthcue/results/row_selection.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <ostream>
#include <unistd.h>

namespace depthcue::app {

namespace {

// Writes a long-format result file like a pooled study: `rows` trials of several subjects on
// four displays, with a reaction time that is missing in about 2 % of the rows.
std::uintmax_t writeResults(const std::filesystem::path& path, long long rows, std::uint64_t seed) {
  static constexpr const char* displays[] = {"light_field", "monitor_2d", "stereo", "\"hmd, v2\""};
  Random random(seed);
  std::string text = "session,subject,display,trial,correct,rt_ms\n";
  text.reserve(static_cast<std::size_t>(rows) * 48);
  for (long long i = 0; i < rows; ++i) {
    const std::size_t display = static_cast<std::size_t>(random.below(4));
    const double rtMs = 450.0 + 60.0 * static_cast<double>(display) + 120.0 * random.normal();
    const bool missing = random.chance(0.02);
    text += fmt::format("s{:04},p{:03},{},{},{},", i / 500, (i / 500) % 40, displays[display],
                        i % 500, random.chance(0.7) ? 1 : 0);
    if (!missing) {
      text += fmt::format("{:.3f}", rtMs);
    }
    text += '\n';
  }
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) {
    throw IoError(fmt::format("{}: cannot write the benchmark file", path.string()));
  }
  return std::filesystem::file_size(path);
}

int runBenchAnalyze(Args& args, Streams& io) {
  const std::string which = args.option("case").value_or("oneway");
  if (which == "rm-anova" || which == "glmm") {
    const long long modelRows = args.integer("rows").value_or(100'000);
    const long long subjects = args.integer("subjects").value_or(40);
    const long long modelRepeats = args.integer("repeats").value_or(5);
    const bool peer = !args.flag("no-peer");
    args.finish();
    if (subjects < 2 || modelRows < 4 * subjects || modelRepeats < 1) {
      args.fail("--subjects must be at least 2, --rows at least 4 per subject and --repeats at "
                "least 1");
    }
    return runModelBench(io, which == "glmm" ? ModelCase::Glmm : ModelCase::RmAnova, modelRows,
                         subjects, modelRepeats, peer);
  }
  if (which != "oneway") {
    args.fail(fmt::format("--case {}: expected oneway, rm-anova or glmm", which));
  }
  const long long rows = args.integer("rows").value_or(1'000'000);
  const long long repeats = args.integer("repeats").value_or(5);
  args.finish();
  if (rows < 10 || repeats < 1) {
    args.fail("--rows must be at least 10 and --repeats at least 1");
  }
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / fmt::format("depthcue-bench-analyze-{}", getpid());
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "results.csv";
  const std::uintmax_t bytes = writeResults(file, rows, 20240611);

  double f = 0.0;
  std::size_t missing = 0;
  // One run: read and parse the file, group rt_ms by display, exclude missing, run the ANOVA.
  auto work = [&] {
    const results::Table table = results::readCsvFile(file);
    std::vector<std::size_t> all(table.rowCount());
    for (std::size_t i = 0; i < all.size(); ++i) {
      all[i] = i;
    }
    const results::Grouping grouping = results::groupRows(table, all, table.columnIndex("display"));
    std::vector<analysis::Group> groups;
    missing = 0;
    for (const results::RowGroup& g : grouping.groups) {
      results::NumericColumn column =
          results::numericColumn(table, g.rows, table.columnIndex("rt_ms"));
      missing += column.missing;
      groups.push_back(analysis::Group{g.level, std::move(column.values)});
    }
    f = analysis::oneWayAnova(groups).f;
  };
  Timing timing;
  try {
    timing = timeRuns(static_cast<int>(repeats), work);
  } catch (...) {
    std::filesystem::remove_all(dir);
    throw;
  }
  std::filesystem::remove_all(dir);

  const double medianS = timing.medianMs() / 1000.0;
  io.out << fmt::format("file: {} rows, {:.1f} MB ({} missing rt_ms), F = {:.6g}\n", rows,
                        static_cast<double>(bytes) / 1e6, missing, f);
  io.out << fmt::format("read + one-way ANOVA: median {:.1f} ms, min {:.1f} ms, max {:.1f} ms "
                        "over {} runs\n",
                        timing.medianMs(), timing.minMs(), timing.maxMs(), repeats);
  io.out << fmt::format("throughput: {:.3g} rows/s, {:.1f} MB/s (target: 1e6 rows under 2 s)\n",
                        static_cast<double>(rows) / medianS,
                        static_cast<double>(bytes) / 1e6 / medianS);
  return 0;
}

} // namespace

const Benchmark& analyzeBenchmark() {
  static const Benchmark benchmark{
      "analyze",
      "read a 1,000,000-row result CSV and run a one-way ANOVA [--rows N --repeats R]; "
      "--case rm-anova|glmm: a 100,000-trial within-subject file (--subjects 40) through the "
      "display x method RM ANOVA or the GLMM, with R's afex / lme4 on the same file as the "
      "peer where Rscript is installed [--no-peer]",
      runBenchAnalyze};
  return benchmark;
}

} // namespace depthcue::app
