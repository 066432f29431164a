#include "command_list.hpp"
#include "command_prefix.hpp"
#include "focus_stack_command.hpp"

#include "depthcue/analysis/comparisons.hpp"
#include "depthcue/app/adaptive_charts.hpp"
#include "depthcue/app/analysis_charts.hpp"
#include "depthcue/app/front_ends.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/experiments/adaptive_report.hpp"
#include "depthcue/reports/crosstab.hpp"
#include "depthcue/reports/factorial_anova.hpp"
#include "depthcue/reports/glmm.hpp"
#include "depthcue/reports/one_way.hpp"
#include "depthcue/reports/psychometric_fits.hpp"
#include "depthcue/reports/rank_test.hpp"
#include "depthcue/reports/rm_anova.hpp"
#include "depthcue/reports/t_test.hpp"
#include "depthcue/results/pooling.hpp"

#include <cmath>
#include <fmt/format.h>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace depthcue::app {

namespace {

using reports::FitRequest;

reports::Format parseFormat(Args& args) {
  const std::string text = args.option("format").value_or("text");
  if (const auto format = reports::parseFormat(text)) {
    return *format;
  }
  args.fail(fmt::format("--format {}: expected text, json, csv or markdown", quotedText(text)));
}

std::vector<results::RowFilter> parseFilters(Args& args) {
  std::vector<results::RowFilter> filters;
  for (const std::string& text : args.options("where")) {
    try {
      filters.push_back(results::parseRowFilter(text));
    } catch (const UsageError& e) {
      args.fail(e.what());
    }
  }
  return filters;
}

reports::TestChoice parseTest(Args& args) {
  const std::string text = args.option("test").value_or("anova");
  if (const auto choice = reports::testChoiceNamed(text)) {
    return *choice;
  }
  args.fail(fmt::format("--test {}: expected anova, welch, levene, brown-forsythe or all",
                        quotedText(text)));
}

// --post-hoc METHOD [--adjust METHOD]: pairwise comparisons after the one-way ANOVA.
void parsePostHoc(Args& args, reports::TestChoice& choice) {
  const auto method = args.option("post-hoc");
  const auto adjust = args.option("adjust");
  if (method) {
    choice.postHoc = analysis::pairwiseMethodNamed(*method);
    if (!choice.postHoc) {
      args.fail(fmt::format("--post-hoc {}: expected tukey, games-howell, pooled-t or welch-t",
                            quotedText(*method)));
    }
  }
  if (!adjust) {
    return;
  }
  if (!choice.postHoc || *choice.postHoc == analysis::PairwiseMethod::Tukey ||
      *choice.postHoc == analysis::PairwiseMethod::GamesHowell) {
    args.fail(fmt::format("--adjust {}: only with --post-hoc pooled-t or welch-t (tukey and "
                          "games-howell control the family-wise error by the studentized range)",
                          quotedText(*adjust)));
  }
  if (const auto named = analysis::pAdjustNamed(*adjust)) {
    choice.adjust = *named;
  } else {
    args.fail(
        fmt::format("--adjust {}: expected holm, bonferroni, bh or none", quotedText(*adjust)));
  }
}

FitRequest parseFitRequest(Args& args) {
  FitRequest request;
  auto level = args.option("level");
  auto correct = args.option("correct");
  if (!level) {
    args.fail("missing --level COLUMN (the stimulus level of each trial)");
  }
  if (!correct) {
    args.fail("missing --correct COLUMN (1 for a correct answer, 0 otherwise)");
  }
  request.level = *level;
  request.correct = *correct;
  request.total = args.option("total");
  request.by = args.option("by");
  request.compare = args.flag("compare");
  request.perSubject = args.option("per-subject");
  analysis::PsychometricOptions& o = request.options;
  const std::string function = args.option("function").value_or("gauss");
  if (const auto shape = reports::shapeNamed(function)) {
    o.shape = *shape;
  } else {
    args.fail(
        fmt::format("--function {}: expected gauss, logistic or weibull", quotedText(function)));
  }
  auto rate = [&](std::string_view name, double& value, bool& isFree) {
    if (auto text = args.option(name)) {
      if (*text == "free") {
        isFree = true;
      } else {
        value = args.toReal(*text, fmt::format("--{}", name));
        if (value < 0.0 || value >= 1.0) {
          args.fail(fmt::format("--{} {}: expected a rate in [0, 1) or 'free'", name, *text));
        }
      }
    }
  };
  rate("guess", o.guess, o.guessFree);
  rate("lapse", o.lapse, o.lapseFree);
  if (auto text = args.option("lapse-max")) {
    if (!o.lapseFree) {
      args.fail(
          fmt::format("--lapse-max {}: only with --lapse free (it bounds the free lapse)", *text));
    }
    o.lapseMax = args.toReal(*text, "--lapse-max");
    if (!(o.lapseMax > 0.0 && o.lapseMax < 1.0)) {
      args.fail(fmt::format("--lapse-max {}: expected a rate in (0, 1)", *text));
    }
  }
  if (o.lapseFree && o.lapse > o.lapseMax) {
    o.lapse = 0.0;
  }
  if (auto n = args.integer("bootstrap")) {
    if (*n < 0 || *n == 1) {
      args.fail(fmt::format("--bootstrap {}: expected 0 (none) or at least 2 samples", *n));
    }
    o.bootstrapSamples = static_cast<std::size_t>(*n);
  }
  if (auto seed = args.integer("seed")) {
    if (*seed < 0) {
      args.fail(fmt::format("--seed {}: expected a non-negative integer", *seed));
    }
    o.bootstrapSeed = static_cast<std::uint64_t>(*seed);
  }
  if (auto p = args.number("threshold")) {
    if (*p <= 0.0 || *p >= 1.0) {
      args.fail(fmt::format("--threshold {}: expected a proportion correct in (0, 1)", *p));
    }
    o.thresholdProportion = *p;
  }
  return request;
}

// analyze's messages: located errors as they are, the others prefixed "depthcue analyze: ".
template <typename Work>
auto withCommandPrefix(Work&& work) -> decltype(work()) {
  return app::withCommandPrefix("depthcue analyze", std::forward<Work>(work));
}

constexpr int kChartWidthPx = 900;
constexpr int kChartHeightPx = 600;

// "subject,display" -> {"subject", "display"}; an empty name is an error.
std::vector<std::string> parseByList(Args& args, const std::string& text,
                                     std::string_view option = "--by") {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    std::string name = text.substr(start, comma == std::string::npos ? comma : comma - start);
    if (name.empty()) {
      args.fail(fmt::format("{} {}: expected column names separated by commas", option,
                            quotedText(text)));
    }
    names.push_back(std::move(name));
    if (comma == std::string::npos) {
      return names;
    }
    start = comma + 1;
  }
}

int runAdaptive(Args& args, Streams& io, reports::Format format,
                const std::vector<results::RowFilter>& filters) {
  experiments::AdaptiveRequest request;
  if (const auto by = args.option("by")) {
    request.by = parseByList(args, *by);
  }
  for (const std::string& p : args.options("protocol")) {
    request.protocols.emplace_back(p);
  }
  const auto plotDir = args.option("plot");
  if (plotDir && frontEnds().writeChart == nullptr) {
    args.fail(builtWithoutGui("--plot"));
  }
  const std::vector<std::string> files = args.positionals();
  args.finish();
  if (files.empty()) {
    args.fail("missing result FILE (one or more CSV files)");
  }
  const experiments::AdaptiveReport report = withCommandPrefix(
      [&] { return experiments::adaptiveReport(results::poolCsvFiles(files), request, filters); });
  if (plotDir) {
    // Plots first, so a plotting failure leaves nothing printed as if it had worked.
    const std::vector<std::string> stems = trackChartStems(report.tracks);
    for (std::size_t i = 0; i < report.tracks.size(); ++i) {
      const experiments::ReplayedTrack& track = report.tracks[i];
      std::vector<std::filesystem::path> written = frontEnds().writeChart(
          trackLevelChart(track), *plotDir, stems[i] + "_levels", kChartWidthPx, kChartHeightPx);
      if (track.summary.quest) {
        const auto more =
            frontEnds().writeChart(questPosteriorChart(track), *plotDir, stems[i] + "_posterior",
                                   kChartWidthPx, kChartHeightPx);
        written.insert(written.end(), more.begin(), more.end());
      }
      for (const auto& path : written) {
        io.err << fmt::format("wrote {}\n", path.string());
      }
    }
  }
  io.out << experiments::render(report, format);
  return 0;
}

int runTTest(Args& args, Streams& io, reports::Format format,
             const std::vector<results::RowFilter>& filters, const std::string& kindText) {
  const auto kind = reports::tTestKindNamed(kindText);
  if (!kind) {
    args.fail(fmt::format("--t-test {}: expected one-sample, paired, student or welch",
                          quotedText(kindText)));
  }
  reports::TTestRequest request;
  request.kind = *kind;
  const auto dv = args.option("dv");
  request.factor = args.option("factor");
  request.subject = args.option("subject");
  const auto mu = args.number("mu");
  request.confidence = args.number("confidence").value_or(0.95);
  const std::vector<std::string> files = args.positionals();
  args.finish();
  if (!dv) {
    args.fail("missing --dv COLUMN (the values to test)");
  }
  request.dv = *dv;
  const bool oneSample = *kind == analysis::TTestKind::OneSample;
  if (oneSample && request.factor) {
    args.fail("--t-test one-sample takes no --factor (it tests every kept value against --mu)");
  }
  if (!oneSample && !request.factor) {
    args.fail(
        fmt::format("--t-test {} needs --factor COLUMN (its two levels are compared)", kindText));
  }
  if (!oneSample && mu) {
    args.fail("--mu is the one-sample test's reference value; two-level tests take none");
  }
  if (*kind == analysis::TTestKind::Paired && !request.subject) {
    args.fail("--t-test paired needs --subject COLUMN (whose values pair the levels)");
  }
  if (*kind != analysis::TTestKind::Paired && request.subject) {
    args.fail("--subject pairs the levels of --t-test paired; other tests take none");
  }
  request.mu = mu.value_or(0.0);
  if (files.empty()) {
    args.fail("missing result FILE (one or more CSV files)");
  }
  io.out << withCommandPrefix([&] {
    return reports::render(reports::tTestReport(results::poolCsvFiles(files), request, filters),
                           format);
  });
  return 0;
}

int runRankTest(Args& args, Streams& io, reports::Format format,
                const std::vector<results::RowFilter>& filters, const std::string& kindText) {
  const auto kind = reports::rankTestKindNamed(kindText);
  if (!kind) {
    args.fail(fmt::format("--rank-test {}: expected rank-sum, signed-rank, kruskal-wallis or "
                          "friedman",
                          quotedText(kindText)));
  }
  reports::RankTestRequest request;
  request.kind = *kind;
  const auto dv = args.option("dv");
  const auto factor = args.option("factor");
  request.subject = args.option("subject");
  const std::vector<std::string> files = args.positionals();
  args.finish();
  if (!dv) {
    args.fail("missing --dv COLUMN (the values to rank)");
  }
  if (!factor) {
    args.fail(
        fmt::format("--rank-test {} needs --factor COLUMN (its levels are compared)", kindText));
  }
  if (reports::withinSubjects(*kind) && !request.subject) {
    args.fail(fmt::format("--rank-test {} needs --subject COLUMN (whose values pair the levels)",
                          kindText));
  }
  if (!reports::withinSubjects(*kind) && request.subject) {
    args.fail("--subject pairs the levels of --rank-test signed-rank and friedman; rank-sum and "
              "kruskal-wallis take none");
  }
  if (files.empty()) {
    args.fail("missing result FILE (one or more CSV files)");
  }
  request.dv = *dv;
  request.factor = *factor;
  io.out << withCommandPrefix([&] {
    return reports::render(reports::rankTestReport(results::poolCsvFiles(files), request, filters),
                           format);
  });
  return 0;
}

// --plot DIR: where the figures go; refused where depthcue was built without Qt.
std::optional<std::string> plotOption(Args& args) {
  const auto dir = args.option("plot");
  if (dir && frontEnds().writeChart == nullptr) {
    args.fail(builtWithoutGui("--plot"));
  }
  return dir;
}

// Writes one figure (PNG and SVG) and says where on stderr.
void writePlot(Streams& io, const LineChart& chart, const std::string& dir,
               const std::string& stem) {
  for (const auto& path : frontEnds().writeChart(chart, dir, stem, kChartWidthPx, kChartHeightPx)) {
    io.err << fmt::format("wrote {}\n", path.string());
  }
}

// --between A,B [--within C,D --subject S] (or two or more --within factors): the factorial,
// mixed or repeated-measures ANOVA.
int runFactorial(Args& args, Streams& io, reports::Format format,
                 const std::vector<results::RowFilter>& filters,
                 const std::optional<std::string>& between,
                 const std::optional<std::string>& within,
                 const std::optional<std::string>& ssType) {
  reports::FactorialRequest request;
  if (between) {
    request.between = parseByList(args, *between, "--between");
  }
  if (within) {
    request.within = parseByList(args, *within, "--within");
  }
  const auto dv = args.option("dv");
  request.subject = args.option("subject");
  const std::string type = ssType.value_or("3");
  if (type == "2" || type == "II") {
    request.type = analysis::SumOfSquaresType::II;
  } else if (type != "3" && type != "III") {
    args.fail(fmt::format("--ss-type {}: expected 2 or 3 (Type II or III sums of squares)",
                          quotedText(type)));
  }
  request.emmeans = args.option("emmeans");
  const auto plotDir = plotOption(args);
  if (const auto adjust = args.option("adjust")) {
    if (!request.emmeans) {
      args.fail(fmt::format("--adjust {}: only with --emmeans FACTOR (the pairs it adjusts)",
                            quotedText(*adjust)));
    }
    if (const auto named = reports::emmAdjustNamed(*adjust)) {
      request.adjust = *named;
    } else {
      args.fail(fmt::format("--adjust {}: expected tukey, holm, bonferroni, bh or none",
                            quotedText(*adjust)));
    }
  }
  const std::vector<std::string> files = args.positionals();
  args.finish();
  if (!dv) {
    args.fail("missing --dv COLUMN (the dependent variable)");
  }
  if (!request.within.empty() && !request.subject) {
    args.fail("--within needs --subject COLUMN (whose rows are one subject's)");
  }
  if (files.empty()) {
    args.fail("missing result FILE (one or more CSV files)");
  }
  request.dv = *dv;
  const reports::FactorialReport report = withCommandPrefix(
      [&] { return reports::factorialReport(results::poolCsvFiles(files), request, filters); });
  if (plotDir) {
    // Plots first, so a plotting failure leaves nothing printed as if it had worked.
    writePlot(io, conditionMeansChart(report), *plotDir, "condition_means");
  }
  io.out << reports::render(report, format);
  return 0;
}

// --glmm --correct COLUMN --fixed A[,B...] --subject COLUMN: the trial-level binomial GLMM.
int runGlmm(Args& args, Streams& io, reports::Format format,
            const std::vector<results::RowFilter>& filters) {
  reports::GlmmRequest request;
  const auto correct = args.option("correct");
  const auto fixed = args.option("fixed");
  const auto subject = args.option("subject");
  request.total = args.option("total");
  const std::string link = args.option("link").value_or("logit");
  if (const auto named = reports::glmmLinkNamed(link)) {
    request.options.link = *named;
  } else {
    args.fail(fmt::format("--link {}: expected logit or probit", quotedText(link)));
  }
  request.options.randomSlopes = args.flag("random-slopes");
  if (const auto points = args.option("nagq")) {
    const double n = args.toReal(*points, "--nagq");
    if (!(n >= 1.0 && n <= 25.0 && n == std::floor(n))) {
      args.fail(fmt::format("--nagq {}: expected a whole number of quadrature points from 1 "
                            "(Laplace) to 25",
                            quotedText(*points)));
    }
    request.options.quadraturePoints = static_cast<int>(n);
  } else if (!request.options.randomSlopes) {
    request.options.quadraturePoints = 10;
  }
  if (request.options.randomSlopes && request.options.quadraturePoints > 1) {
    args.fail("--nagq above 1 needs a single random effect; --random-slopes takes the Laplace "
              "approximation (--nagq 1), as lme4");
  }
  const std::vector<std::string> files = args.positionals();
  args.finish();
  if (!correct) {
    args.fail("missing --correct COLUMN (1 for a correct answer, 0 otherwise)");
  }
  if (!subject) {
    args.fail("--glmm needs --subject COLUMN (whose trials share a random effect)");
  }
  if (files.empty()) {
    args.fail("missing result FILE (one or more CSV files)");
  }
  request.correct = *correct;
  request.subject = *subject;
  if (fixed) {
    request.fixed = parseByList(args, *fixed, "--fixed");
  }
  if (request.options.randomSlopes && request.fixed.empty()) {
    args.fail("--random-slopes needs --fixed factors to vary by subject");
  }
  io.out << withCommandPrefix([&] {
    return reports::render(reports::glmmReport(results::poolCsvFiles(files), request, filters),
                           format);
  });
  return 0;
}

int runAnalyze(Args& args, Streams& io) {
  if (args.leadingWord("focus-stack")) {
    return runAnalyzeFocusStack(args, io);
  }
  const reports::Format format = parseFormat(args);
  const std::vector<results::RowFilter> filters = parseFilters(args);
  if (args.flag("adaptive")) {
    return runAdaptive(args, io, format, filters);
  }
  if (args.flag("glmm")) {
    return runGlmm(args, io, format, filters);
  }
  if (const auto kind = args.option("t-test")) {
    return runTTest(args, io, format, filters, *kind);
  }
  if (const auto kind = args.option("rank-test")) {
    return runRankTest(args, io, format, filters, *kind);
  }
  if (const std::optional<std::string> fit = args.option("fit")) {
    if (*fit != "psychometric") {
      args.fail(fmt::format("--fit {}: expected psychometric", quotedText(*fit)));
    }
    const FitRequest request = parseFitRequest(args);
    const auto plotDir = plotOption(args);
    const std::vector<std::string> files = args.positionals();
    args.finish();
    if (files.empty()) {
      args.fail("missing result FILE (one or more CSV files)");
    }
    const reports::FitReport report = withCommandPrefix(
        [&] { return reports::fitReport(results::poolCsvFiles(files), request, filters); });
    if (plotDir) {
      writePlot(io, psychometricCurvesChart(report), *plotDir, "psychometric_curves");
    }
    io.out << reports::render(report, format);
    return 0;
  }

  if (const auto crosstab = args.option("crosstab")) {
    const std::vector<std::string> names = parseByList(args, *crosstab, "--crosstab");
    if (names.size() != 2) {
      args.fail(
          fmt::format("--crosstab {}: expected two columns, ROWS,COLUMNS", quotedText(*crosstab)));
    }
    reports::CrosstabRequest request;
    request.rows = names[0];
    request.columns = names[1];
    request.yates = !args.flag("no-correction");
    const std::vector<std::string> files = args.positionals();
    args.finish();
    if (files.empty()) {
      args.fail("missing result FILE (one or more CSV files)");
    }
    io.out << withCommandPrefix([&] {
      return reports::render(
          reports::crosstabReport(results::poolCsvFiles(files), request, filters), format);
    });
    return 0;
  }
  const auto between = args.option("between");
  const auto withinList = args.option("within");
  const auto ssType = args.option("ss-type");
  if (between || ssType || (withinList && withinList->find(',') != std::string::npos)) {
    return runFactorial(args, io, format, filters, between, withinList, ssType);
  }
  if (const auto within = withinList) {
    reports::RmAnovaRequest request;
    request.within = *within;
    const auto dv = args.option("dv");
    const auto subject = args.option("subject");
    const std::vector<std::string> files = args.positionals();
    args.finish();
    if (!dv) {
      args.fail("missing --dv COLUMN (the dependent variable)");
    }
    if (!subject) {
      args.fail("--within needs --subject COLUMN (whose rows are one subject's)");
    }
    if (files.empty()) {
      args.fail("missing result FILE (one or more CSV files)");
    }
    request.dv = *dv;
    request.subject = *subject;
    io.out << withCommandPrefix([&] {
      return reports::render(reports::rmAnovaReport(results::poolCsvFiles(files), request, filters),
                             format);
    });
    return 0;
  }
  reports::TestChoice choice = parseTest(args);
  parsePostHoc(args, choice);
  const auto dv = args.option("dv");
  const auto factor = args.option("factor");
  const std::vector<std::string> files = args.positionals();
  args.finish();
  if (!dv) {
    args.fail("missing --dv COLUMN (the dependent variable)");
  }
  if (!factor) {
    args.fail("missing --factor COLUMN (the column whose values form the groups)");
  }
  if (files.empty()) {
    args.fail("missing result FILE (one or more CSV files)");
  }
  io.out << withCommandPrefix([&] {
    return reports::render(
        reports::oneWayReport(results::poolCsvFiles(files), *dv, *factor, filters, choice), format);
  });
  return 0;
}

} // namespace

constexpr const char* kAnalyzeUsage =
    "usage: depthcue analyze FILE... --dv COLUMN --factor COLUMN [--where COLUMN=VALUE ...]\n"
    "                        [--test anova|welch|levene|brown-forsythe|all]\n"
    "                        [--post-hoc tukey|games-howell|pooled-t|welch-t]\n"
    "                        [--adjust holm|bonferroni|bh|none]\n"
    "                        [--format text|json|csv|markdown]\n"
    "       depthcue analyze FILE... --dv COLUMN --within COLUMN --subject COLUMN\n"
    "                        [--where COLUMN=VALUE ...] [--format ...]\n"
    "       depthcue analyze FILE... --dv COLUMN [--between COLUMN,...]\n"
    "                        [--within COLUMN,... --subject COLUMN] [--ss-type 2|3]\n"
    "                        [--emmeans FACTOR [--adjust tukey|holm|bonferroni|bh|none]]\n"
    "                        [--plot DIR]\n"
    "                        [--where COLUMN=VALUE ...] [--format ...]\n"
    "       depthcue analyze FILE... --glmm --correct COLUMN --subject COLUMN\n"
    "                        [--fixed COLUMN,...] [--total COLUMN] [--link logit|probit]\n"
    "                        [--nagq N] [--random-slopes] [--where ...] [--format ...]\n"
    "       depthcue analyze FILE... --fit psychometric --level COLUMN --correct COLUMN\n"
    "                        [--by COLUMN] [--function gauss|logistic|weibull]\n"
    "                        [--total COLUMN] [--guess G|free] [--lapse L|free]\n"
    "                        [--lapse-max L] [--bootstrap N] [--seed S]\n"
    "                        [--threshold P] [--compare] [--per-subject COLUMN]\n"
    "                        [--plot DIR]\n"
    "                        [--where COLUMN=VALUE ...]\n"
    "                        [--format ...]\n"
    "       depthcue analyze FILE... --t-test one-sample|paired|student|welch --dv COLUMN\n"
    "                        [--factor COLUMN] [--subject COLUMN] [--mu M]\n"
    "                        [--confidence C] [--where COLUMN=VALUE ...] [--format ...]\n"
    "       depthcue analyze FILE... --rank-test rank-sum|signed-rank|kruskal-wallis|friedman\n"
    "                        --dv COLUMN --factor COLUMN [--subject COLUMN] [--where ...]\n"
    "                        [--format ...]\n"
    "       depthcue analyze FILE... --crosstab ROWS,COLUMNS [--no-correction]\n"
    "                        [--where COLUMN=VALUE ...] [--format ...]\n"
    "       depthcue analyze FILE... --adaptive [--by COLUMN,...] [--protocol FILE ...]\n"
    "                        [--plot DIR] [--where COLUMN=VALUE ...] [--format ...]\n\n"
    "Pools the rows of every FILE (their headers must hold the same columns) and keeps those\n"
    "matching every --where. The first form groups the --dv values by the --factor column\n"
    "and prints group descriptives and the one-way ANOVA table; --test adds Welch's ANOVA,\n"
    "Levene's or the Brown-Forsythe test (all: every one); --post-hoc adds the estimated\n"
    "marginal means and every pair of levels compared: Tukey HSD or Games-Howell with\n"
    "simultaneous intervals, or t-tests (pooled SD or Welch) with --adjust'ed p (default\n"
    "holm), as R's TukeyHSD and pairwise.t.test. --within runs the one-way\n"
    "repeated-measures ANOVA on each --subject's mean per level (as R's aov with Error()),\n"
    "with Mauchly's test, the Greenhouse-Geisser and Huynh-Feldt corrections and\n"
    "generalized eta^2. --between (any number of factors, with or without --within) and\n"
    "two or more --within factors run the factorial, mixed or repeated-measures ANOVA with\n"
    "every interaction, Type III (default) or II sums of squares as car::Anova and afex\n"
    "(Mauchly's p by Anderson's series, which car and afex shorten from 3 contrasts on):\n"
    "each subject's rows averaged per within cell, sphericity per within term, partial and\n"
    "generalized eta^2 (partial omega^2 without within factors); --emmeans adds a factor's\n"
    "estimated marginal means and every pair of levels compared, as emmeans (default\n"
    "--adjust tukey); --plot DIR draws the condition means with 95% CIs and each subject's\n"
    "line (condition_means.png/.svg). --glmm fits the binomial\n"
    "GLMM of 0/1 --correct trials (or --total counts) on the --fixed factors (every\n"
    "interaction, treatment coding) with a random intercept per --subject (or\n"
    "--random-slopes on every fixed column) by maximum likelihood, as lme4's glmer:\n"
    "adaptive Gauss-Hermite quadrature (--nagq, default 10; 1: Laplace, the only choice\n"
    "with random slopes), Wald z per coefficient and likelihood-ratio tests per term. The\n"
    "--fit form fits\n"
    "psi(x) = guess + (1 - guess - lapse) F(x) by maximum likelihood to trial rows (level,\n"
    "0/1 correct) or, with --total, to count rows (level, correct trials, trials), one fit\n"
    "per --by group; defaults: gauss, guess 0.5, lapse 0 (free: in [0, --lapse-max], 0.1\n"
    "unless given), threshold 0.75, no bootstrap, seed 1. --compare adds\n"
    "likelihood-ratio tests of equal thresholds, equal slopes and identical functions\n"
    "across the --by groups (fixed guess and lapse); --plot DIR draws the data (dot area:\n"
    "trials), the fits and the thresholds (psychometric_curves.png/.svg); --per-subject\n"
    "COLUMN fits each subject in each group and tests the thresholds within subjects\n"
    "(paired t for two groups, RM ANOVA for more). A group whose\n"
    "fitted free\n"
    "asymptotes exclude the threshold proportion reports it as NA. --adaptive replays\n"
    "every adaptive track (staircase, QUEST) from its rows' levels and answers, checks each\n"
    "row's adaptive_state against the replay, and prints each track's threshold and its\n"
    "uncertainty, then the thresholds' mean, SD and 95% CI per --by group and track; the\n"
    "protocols are found by SHA-256 among the --protocol files or at the path the file's\n"
    "sidecar records; --plot writes each track's levels (and QUEST posterior) as PNG and\n"
    "SVG into DIR. --t-test tests --dv against --mu (one-sample, default 0), or between the\n"
    "two levels of --factor (student, welch; first level minus second), or within\n"
    "--subject (paired: each subject's trials at a level averaged first), with Cohen's d,\n"
    "Hedges' g and their noncentral-t intervals and an APA line. --rank-test runs R's\n"
    "wilcox.test (exact below 50 values without ties), kruskal.test or friedman.test\n"
    "(signed-rank and friedman within --subject). --crosstab counts the rows by the\n"
    "levels of two columns and runs R's chisq.test (Yates's correction for 2 x 2 unless\n"
    "--no-correction) and fisher.test, and for 2 x 2 prop.test's interval of the\n"
    "difference in the proportion of the last column level. Empty cells and NA are\n"
    "missing: excluded and counted, never read as 0. Messages about a place in a FILE start\n"
    "with it; the others with 'depthcue analyze:'. JSON keys: docs/analyze-json.md.\n";

const Command& analyzeCommand() {
  static const std::string usage = std::string(kAnalyzeUsage) + "\n" + kAnalyzeFocusStackUsage;
  static const Command command{
      "analyze",
      "pool result CSV files: ANOVAs, comparisons, t, rank and count tests, fits, thresholds",
      usage, runAnalyze};
  return command;
}

} // namespace depthcue::app
