#include "command_list.hpp"

#include "depthcue/analysis/distributions.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/reports/crosstab.hpp"
#include "depthcue/reports/json_layout.hpp"
#include "depthcue/reports/power.hpp"
#include "depthcue/reports/signal_detection.hpp"

#include <cmath>
#include <fmt/format.h>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace depthcue::app {

namespace {

namespace an = depthcue::analysis;

// A statistics error gets the command's prefix, like every other line the CLI prints.
// Call from the handler: rethrows `e` itself, so its type and location survive.
[[noreturn]] void rethrow(const std::string& what, DomainError& e) {
  e.withContext(fmt::format("depthcue stats {}", what));
  throw;
}

// --format text (the default) or json: the same numbers, JSON at full precision.
bool wantsJson(Args& args) {
  const std::string format = args.option("format").value_or("text");
  if (format != "text" && format != "json") {
    args.fail(fmt::format("--format {}: expected text or json", quotedText(format)));
  }
  return format == "json";
}

std::size_t toCount(Args& args, const std::string& text, std::string_view what) {
  const long long value = args.toInteger(text, what);
  if (value < 0) {
    args.fail(fmt::format("{} must be >= 0, got {}", what, value));
  }
  return static_cast<std::size_t>(value);
}

int fPValue(Args& args, Streams& io) {
  const bool json = wantsJson(args);
  const std::string fText = args.positional("F (usage: depthcue stats f-pvalue F DF1 DF2)");
  const std::string df1Text = args.positional("DF1 (usage: depthcue stats f-pvalue F DF1 DF2)");
  const std::string df2Text = args.positional("DF2 (usage: depthcue stats f-pvalue F DF1 DF2)");
  args.finish();
  const double f = args.toReal(fText, "F");
  const double df1 = args.toReal(df1Text, "DF1");
  const double df2 = args.toReal(df2Text, "DF2");
  try {
    const double p = an::fUpperTailP(f, df1, df2);
    if (json) {
      io.out << reports::jsonText(
          reports::Json{
              {"computation", "f-pvalue"}, {"f", f}, {"df1", df1}, {"df2", df2}, {"p", p}},
          {});
    } else {
      io.out << fmt::format("{:.17g}\n", p);
    }
  } catch (DomainError& e) {
    rethrow("f-pvalue", e);
  }
  return 0;
}

// Designs beyond this many groups are not one-way ANOVAs anyone runs; the bound keeps
// K - 1 = DF1 exact and the total N = K * n far from overflowing.
constexpr long long kMaxGroups = 1'000'000;

int power(Args& args, Streams& io) {
  const bool json = wantsJson(args);
  const auto cohenF = args.number("f");
  const auto fromAnova = args.option("from-anova");
  auto groups = args.integer("groups");
  const auto n = args.integer("n");
  auto wanted = args.number("power");
  const double alpha = args.number("alpha").value_or(0.05);
  args.finish();
  if (cohenF && fromAnova) {
    args.fail("give either --f or --from-anova, not both");
  }
  if (!cohenF && !fromAnova) {
    args.fail("the effect size is required: --f COHEN_F or --from-anova F,DF1,DF2");
  }
  if (n && wanted) {
    args.fail("give either --n (power for that n) or --power (n for that power), not both");
  }
  // Everything is checked and computed first and printed last, so a failure prints nothing
  // on stdout.
  try {
    double f = 0.0;
    std::optional<reports::AnovaEffect> effect;
    if (fromAnova) {
      const std::vector<double> v =
          args.toNumberList(*fromAnova, 3, "--from-anova", "F,DF1,DF2 (e.g. 2.485,1,17)");
      // A one-way ANOVA of k groups has df1 = k - 1.
      if (v[1] != std::floor(v[1])) {
        args.fail(fmt::format("--from-anova: DF1 must be a whole number for a one-way design, "
                              "got {:g}",
                              v[1]));
      }
      if (v[1] > static_cast<double>(kMaxGroups - 1)) {
        args.fail(fmt::format("--from-anova: DF1 = {:g} is too large: a one-way design of at "
                              "most {} groups has DF1 <= {}",
                              v[1], kMaxGroups, kMaxGroups - 1));
      }
      effect = reports::effectFromAnova(v[0], v[1], v[2]);
      f = effect->cohenF;
      const auto k = static_cast<long long>(v[1]) + 1; // v[1] in [1, kMaxGroups - 1] here
      if (groups && *groups != k) {
        args.fail(fmt::format("--groups {} does not match --from-anova DF1 = {:g} (a one-way "
                              "ANOVA of k groups has DF1 = k - 1)",
                              *groups, v[1]));
      }
      groups = k;
      if (!n && !wanted) {
        wanted = 0.8; // the question users ask: how many would have made it conclusive?
      }
    } else {
      f = *cohenF;
      if (!groups) {
        args.fail("--groups K is required");
      }
      if (!n && !wanted) {
        args.fail("give --n N (power for that n) or --power P (n for that power)");
      }
    }
    if (*groups < 0) {
      args.fail(fmt::format("--groups must be >= 0, got {}", *groups));
    }
    if (*groups > kMaxGroups) {
      args.fail(fmt::format("--groups {} is too many: at most {}", *groups, kMaxGroups));
    }
    const auto k = static_cast<std::size_t>(*groups);
    if (n && *n < 0) {
      args.fail(fmt::format("--n must be >= 0, got {}", *n));
    }
    reports::PowerReport report = n ? reports::powerAtN(f, alpha, k, static_cast<std::size_t>(*n))
                                    : reports::nForPower(f, alpha, k, *wanted);
    report.from = effect;
    io.out << (json ? reports::jsonText(reports::toJson(report), {}) : reports::powerText(report));
  } catch (DomainError& e) {
    rethrow("power", e);
  }
  return 0;
}

int binomial(Args& args, Streams& io) {
  const bool json = wantsJson(args);
  const auto p0 = args.number("p0");
  const std::string alternative = args.option("alternative").value_or("two-sided");
  const double confidence = args.number("confidence").value_or(0.95);
  const std::string kText = args.positional("K (usage: depthcue stats binomial K N --p0 P)");
  const std::string nText = args.positional("N (usage: depthcue stats binomial K N --p0 P)");
  args.finish();
  const std::size_t k = toCount(args, kText, "K");
  const std::size_t n = toCount(args, nText, "N");
  if (!p0) {
    args.fail("--p0 P is required (the chance rate, e.g. 0.5 for two alternatives)");
  }
  an::Alternative alt = an::Alternative::TwoSided;
  if (alternative == "greater") {
    alt = an::Alternative::Greater;
  } else if (alternative == "less") {
    alt = an::Alternative::Less;
  } else if (alternative != "two-sided") {
    args.fail(
        fmt::format("--alternative: '{}' is not one of two-sided, greater, less", alternative));
  }
  try {
    const reports::BinomialReport report{alternative, confidence,
                                         an::binomialTest(k, n, *p0, alt, confidence)};
    io.out << (json ? reports::jsonText(reports::toJson(report), {})
                    : reports::binomialText(report));
  } catch (DomainError& e) {
    rethrow("binomial", e);
  }
  return 0;
}

an::RateCorrection parseCorrection(Args& args) {
  const std::string text = args.option("correction").value_or("log-linear");
  if (text == "log-linear") {
    return an::RateCorrection::LogLinear;
  }
  if (text != "none") {
    args.fail(fmt::format("--correction {}: expected log-linear or none", quotedText(text)));
  }
  return an::RateCorrection::None;
}

int dPrime(Args& args, Streams& io) {
  const bool json = wantsJson(args);
  const an::RateCorrection correction = parseCorrection(args);
  const double confidence = args.number("confidence").value_or(0.95);
  const char* usage = " (usage: depthcue stats dprime HITS MISSES FALSE_ALARMS "
                      "CORRECT_REJECTIONS)";
  const std::string h = args.positional(std::string("HITS") + usage);
  const std::string m = args.positional(std::string("MISSES") + usage);
  const std::string f = args.positional(std::string("FALSE_ALARMS") + usage);
  const std::string c = args.positional(std::string("CORRECT_REJECTIONS") + usage);
  args.finish();
  reports::YesNoReport report;
  report.hits = toCount(args, h, "HITS");
  report.misses = toCount(args, m, "MISSES");
  report.falseAlarms = toCount(args, f, "FALSE_ALARMS");
  report.correctRejections = toCount(args, c, "CORRECT_REJECTIONS");
  report.correction = correction;
  report.confidence = confidence;
  try {
    report.result = an::yesNoDPrime(report.hits, report.misses, report.falseAlarms,
                                    report.correctRejections, correction, confidence);
  } catch (DomainError& e) {
    rethrow("dprime", e);
  }
  io.out << (json ? reports::jsonText(reports::toJson(report), {}) : reports::yesNoText(report));
  return 0;
}

int dPrime2afc(Args& args, Streams& io) {
  const bool json = wantsJson(args);
  const an::RateCorrection correction = parseCorrection(args);
  const double confidence = args.number("confidence").value_or(0.95);
  const std::string k = args.positional("K (usage: depthcue stats dprime-2afc K N)");
  const std::string n = args.positional("N (usage: depthcue stats dprime-2afc K N)");
  args.finish();
  reports::TwoAfcReport report;
  report.correct = toCount(args, k, "K");
  report.trials = toCount(args, n, "N");
  report.correction = correction;
  report.confidence = confidence;
  try {
    report.result = an::twoAfcDPrime(report.correct, report.trials, correction, confidence);
  } catch (DomainError& e) {
    rethrow("dprime-2afc", e);
  }
  io.out << (json ? reports::jsonText(reports::toJson(report), {}) : reports::twoAfcText(report));
  return 0;
}

// "12,4/5,9": rows separated by '/', counts by ','.
an::CountTable parseCounts(Args& args, const std::string& text) {
  an::CountTable table;
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = text.find('/', start);
    const std::string row = text.substr(start, slash == std::string::npos ? slash : slash - start);
    std::vector<std::size_t> counts;
    std::size_t from = 0;
    while (true) {
      const std::size_t comma = row.find(',', from);
      counts.push_back(toCount(
          args, row.substr(from, comma == std::string::npos ? comma : comma - from), "a count"));
      if (comma == std::string::npos) {
        break;
      }
      from = comma + 1;
    }
    table.push_back(std::move(counts));
    if (slash == std::string::npos) {
      return table;
    }
    start = slash + 1;
  }
}

std::vector<std::string> names(Args& args, const char* option, std::size_t count,
                               const char* fallback) {
  std::vector<std::string> out;
  if (const auto text = args.option(option)) {
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = text->find(',', start);
      out.push_back(text->substr(start, comma == std::string::npos ? comma : comma - start));
      if (comma == std::string::npos) {
        break;
      }
      start = comma + 1;
    }
    return out;
  }
  for (std::size_t i = 0; i < count; ++i) {
    out.push_back(fmt::format("{}{}", fallback, i + 1));
  }
  return out;
}

int crosstab(Args& args, Streams& io) {
  const reports::Format format = wantsJson(args) ? reports::Format::Json : reports::Format::Text;
  const bool yates = !args.flag("no-correction");
  const std::string text =
      args.positional("COUNTS (usage: depthcue stats crosstab A,B/C,D [--row-names ...])");
  const an::CountTable counts = parseCounts(args, text);
  const std::vector<std::string> rowNames = names(args, "row-names", counts.size(), "row");
  const std::vector<std::string> columnNames =
      names(args, "column-names", counts.front().size(), "column");
  args.finish();
  try {
    io.out << reports::render(reports::crosstabFromCounts(counts, rowNames, columnNames, yates),
                              format);
  } catch (DomainError& e) {
    rethrow("crosstab", e);
  }
  return 0;
}

int runStats(Args& args, Streams& io) {
  const std::string what =
      args.positional("computation (f-pvalue, power, binomial, crosstab, dprime or dprime-2afc)");
  if (what == "f-pvalue") {
    return fPValue(args, io);
  }
  if (what == "power") {
    return power(args, io);
  }
  if (what == "crosstab") {
    return crosstab(args, io);
  }
  if (what == "binomial") {
    return binomial(args, io);
  }
  if (what == "dprime") {
    return dPrime(args, io);
  }
  if (what == "dprime-2afc") {
    return dPrime2afc(args, io);
  }
  args.fail(
      fmt::format("unknown computation '{}' (known: f-pvalue, power, binomial, crosstab, dprime, "
                  "dprime-2afc)",
                  what));
}

} // namespace

const Command& statsCommand() {
  static const Command command{
      "stats", "p-values, power and sample size, exact binomial and count tests, d'",
      "usage: depthcue stats f-pvalue F DF1 DF2\n"
      "       depthcue stats power (--f COHEN_F --groups K | --from-anova F,DF1,DF2)\n"
      "                            [--n N | --power P] [--alpha A]\n"
      "       depthcue stats binomial K N --p0 P [--alternative two-sided|greater|less]\n"
      "                            [--confidence C]\n"
      "       depthcue stats dprime HITS MISSES FALSE_ALARMS CORRECT_REJECTIONS\n"
      "                            [--correction log-linear|none] [--confidence C]\n"
      "       depthcue stats dprime-2afc K N [--correction log-linear|none] [--confidence C]\n"
      "       depthcue stats crosstab A,B/C,D [--row-names R1,R2] [--column-names C1,C2]\n"
      "                            [--no-correction]\n"
      "       (each takes --format text|json: JSON holds every number at 17 digits)\n\n"
      "f-pvalue  upper-tail p of F(DF1, DF2) at F, 17 significant digits (non-integer df ok).\n"
      "power     power of a balanced one-way ANOVA with N per group (--n), or the smallest N\n"
      "          per group reaching power P (--power). --from-anova takes Cohen's f from an\n"
      "          observed result (partial eta^2 = F DF1 / (F DF1 + DF2)) with K = DF1 + 1 and,\n"
      "          unless --n or --power is given, answers for 80 % power. alpha defaults to 0.05.\n"
      "binomial  exact test of K successes in N trials against the rate P (as R's binom.test),\n"
      "          with the Clopper-Pearson interval (confidence 0.95 unless --confidence).\n"
      "dprime    yes/no d' = z(H) - z(F) and criterion c = -(z(H) + z(F))/2 with SEs and\n"
      "          intervals (Macmillan & Creelman); the log-linear correction (the default)\n"
      "          adds 0.5 to each count and 1 to each total, so no rate is 0 or 1.\n"
      "dprime-2afc  two-alternative forced choice d' = sqrt(2) z(K/N), same options.\n"
      "crosstab  counts already tabulated (rows split by '/', counts by ','): Pearson's\n"
      "          chi-squared (Yates for 2 x 2 unless --no-correction), Fisher's exact test and,\n"
      "          for 2 x 2, the two-proportion interval, as analyze --crosstab.\n"
      "Text prints power and the interval to 7 significant digits, as R does. JSON keys:\n"
      "docs/analyze-json.md.\n",
      runStats};
  return command;
}

} // namespace depthcue::app
