#include "depthcue/reports/psychometric_fits.hpp"

#include "depthcue/results/csv_field.hpp"

#include <cmath>
#include <fmt/format.h>

namespace depthcue::reports {

namespace {

using analysis::Interval;
using analysis::PsychometricFit;

Rows fitRows(const FitReport& r) {
  Rows rows = {{"group", "n", "mu", "sigma", "guess", "lapse", "threshold", "slope", "loglik",
                "deviance", "df", "p chisq", "p boot", "converged"}};
  for (const GroupFit& g : r.fits) {
    const PsychometricFit& f = g.fit;
    rows.push_back({g.group, std::to_string(f.trials), human(f.mu), human(f.sigma), human(f.guess),
                    human(f.lapse), human(f.threshold), human(f.slopeAtThreshold),
                    human(f.logLikelihood), human(f.deviance), human(f.devianceDf),
                    f.devianceChiSquareP ? humanP(*f.devianceChiSquareP) : "NA",
                    f.devianceBootstrapP ? human(*f.devianceBootstrapP) : "NA",
                    f.converged ? "yes" : "no"});
  }
  return rows;
}

Rows intervalRows(const FitReport& r) {
  const int percent = static_cast<int>(std::lround(r.request.options.ciLevel * 100));
  Rows rows = {{"group", fmt::format("mu {}% CI", percent), fmt::format("sigma {}% CI", percent),
                fmt::format("threshold {}% CI", percent)}};
  auto interval = [](const std::optional<Interval>& i) {
    return i ? fmt::format("[{}, {}]", human(i->low), human(i->high)) : std::string("NA");
  };
  for (const GroupFit& g : r.fits) {
    rows.push_back(
        {g.group, interval(g.fit.muCi), interval(g.fit.sigmaCi), interval(g.fit.thresholdCi)});
  }
  return rows;
}

std::string heading(const FitReport& r) {
  const analysis::PsychometricOptions& o = r.request.options;
  std::string line =
      fmt::format("psychometric fit ({}): {} ~ {}, {}; guess {}, lapse {}, threshold at {} correct",
                  shapeName(o.shape), r.request.correct, r.request.level, rowsFromFiles(r.source),
                  o.guessFree ? "free" : human(o.guess),
                  o.lapseFree ? fmt::format("free in [0, {}]", human(o.lapseMax)) : human(o.lapse),
                  human(o.thresholdProportion));
  if (r.request.total) {
    line += fmt::format("; counts of {} trials per row", *r.request.total);
  }
  if (r.request.by) {
    line += fmt::format("; groups by {}", *r.request.by);
  }
  if (!r.source.filters.empty()) {
    line += fmt::format("; where {}", filterText(r.source.filters));
  }
  return line;
}

std::string notes(const FitReport& r) {
  std::string out;
  for (const GroupFit& g : r.fits) {
    if (!g.fit.note.empty()) {
      out += fmt::format("{}: {}\n", g.group, g.fit.note);
    }
  }
  return out;
}

// Text and markdown differ only in how a table is drawn.
std::string tables(const FitReport& r, std::string (*table)(const Rows&)) {
  std::string out = fmt::format("{}\n\n{}", heading(r), table(fitRows(r)));
  if (r.request.options.bootstrapSamples > 0) {
    out += fmt::format("\nParametric bootstrap, {} samples, seed {}:\n",
                       r.request.options.bootstrapSamples, r.request.options.bootstrapSeed);
    out += table(intervalRows(r));
  }
  if (r.comparison) {
    const analysis::PsychometricComparison& c = *r.comparison;
    const analysis::PsychometricOptions& o = r.request.options;
    out += fmt::format("\nLikelihood-ratio tests across the {} groups (guess {}, lapse {} "
                       "fixed):\n",
                       *r.request.by, human(o.guess), human(o.lapse));
    const auto row = [](const char* model, double logLik, const analysis::LikelihoodRatioTest& t,
                        const std::string& shared) {
      return std::vector<std::string>{model,       human(logLik, 10), human(t.chiSquare),
                                      human(t.df), humanP(t.p),       shared};
    };
    const Rows rows = {{"model", "log L", "Chisq", "Df", "Pr(>Chisq)", "shared"},
                       {"separate", human(c.logLikSeparate, 10), "", "", "", ""},
                       row("equal threshold", c.logLikEqualThreshold, c.equalThreshold,
                           fmt::format("threshold {}", human(c.commonThreshold))),
                       row("equal slope", c.logLikEqualSlope, c.equalSlope,
                           fmt::format("sigma {}", human(c.commonSigma))),
                       row("identical", c.logLikIdentical, c.identical, "mu and sigma")};
    out += table(rows);
    out +=
        fmt::format("APA: equal thresholds: chi^2({}) = {:.2f}, {}\n", human(c.equalThreshold.df),
                    c.equalThreshold.chiSquare, apaP(c.equalThreshold.p));
  }
  if (r.perSubject) {
    const SubjectThresholds& s = *r.perSubject;
    out += fmt::format("\nThresholds per {} (one fit per subject and group, no bootstrap):\n",
                       *r.request.perSubject);
    Rows rows = {{*r.request.perSubject}};
    rows.front().insert(rows.front().end(), s.groups.begin(), s.groups.end());
    for (std::size_t i = 0; i < s.subjects.size(); ++i) {
      std::vector<std::string> row = {s.subjects[i]};
      for (const double t : s.thresholds[i]) {
        row.push_back(human(t));
      }
      rows.push_back(std::move(row));
    }
    out += table(rows);
    for (const std::string& e : s.excluded) {
      out += fmt::format("left out: {}\n", e);
    }
    if (s.paired) {
      const analysis::TTestResult& t = *s.paired;
      out += fmt::format("Paired t-test of the thresholds ({} - {}): mean difference {}, 95% CI "
                         "[{}, {}], t({}) = {:.2f}, {}, d = {}\n",
                         s.groups[0], s.groups[1], human(t.estimate), human(t.ciLow),
                         human(t.ciHigh), human(t.df), t.t, apaP(t.p), apaNumber(t.cohenD, 2));
    } else if (s.rm) {
      const analysis::RmAnova& a = *s.rm;
      out +=
          fmt::format("Repeated-measures ANOVA of the thresholds over the groups: F({}, {}) "
                      "= {:.2f}, {}, generalized eta^2 = {}{}\n",
                      human(a.df1), human(a.df2), a.f, apaP(a.p), apaNumber(a.generalizedEta2, 2),
                      a.ggEpsilon ? fmt::format("; Greenhouse-Geisser epsilon {}, p = {}",
                                                human(*a.ggEpsilon), humanP(*a.ggP))
                                  : "");
    }
  }
  if (const std::string text = notes(r); !text.empty()) {
    out += fmt::format("\n{}", text);
  }
  out += fmt::format("\n{}\n", excludedLine(r.excludedMissing));
  return out;
}

std::string csv(const FitReport& r) {
  const std::vector<std::string> header = {"group",
                                           "n",
                                           "mu",
                                           "sigma",
                                           "guess",
                                           "lapse",
                                           "threshold",
                                           "slope",
                                           "loglik",
                                           "deviance",
                                           "converged",
                                           "mu_ci_low",
                                           "mu_ci_high",
                                           "sigma_ci_low",
                                           "sigma_ci_high",
                                           "threshold_ci_low",
                                           "threshold_ci_high",
                                           "deviance_df",
                                           "deviance_p_chisq",
                                           "deviance_p_bootstrap"};
  // With --compare or --per-subject, eight columns more and rows of their own (the plain
  // table is unchanged without them).
  const bool extended = r.comparison.has_value() || r.perSubject.has_value();
  std::vector<std::string> fullHeader = header;
  if (extended) {
    for (const char* name : {"section", "subject", "model", "statistic", "test_df", "test_df2",
                             "test_p", "estimate"}) {
      fullHeader.push_back(name);
    }
  }
  std::string out = results::csvRecord(fullHeader);
  // A row of the extra sections: the group, threshold and loglik cells where given.
  const auto extra = [&](const std::string& group, const std::string& threshold,
                         const std::string& loglik, std::vector<std::string> tail) {
    std::vector<std::string> fields(header.size());
    fields[0] = group;
    fields[6] = threshold;
    fields[8] = loglik;
    fields.insert(fields.end(), tail.begin(), tail.end());
    return results::csvRecord(fields);
  };
  auto low = [](const std::optional<Interval>& i) { return i ? exactCsv(i->low) : std::string(); };
  auto high = [](const std::optional<Interval>& i) {
    return i ? exactCsv(i->high) : std::string();
  };
  for (const GroupFit& g : r.fits) {
    const PsychometricFit& p = g.fit;
    const std::vector<std::string> fields = {g.group,
                                             std::to_string(p.trials),
                                             exactCsv(p.mu),
                                             exactCsv(p.sigma),
                                             exactCsv(p.guess),
                                             exactCsv(p.lapse),
                                             exactCsv(p.threshold),
                                             exactCsv(p.slopeAtThreshold),
                                             exactCsv(p.logLikelihood),
                                             exactCsv(p.deviance),
                                             p.converged ? "true" : "false",
                                             low(p.muCi),
                                             high(p.muCi),
                                             low(p.sigmaCi),
                                             high(p.sigmaCi),
                                             low(p.thresholdCi),
                                             high(p.thresholdCi),
                                             exactCsv(p.devianceDf),
                                             exactCsv(p.devianceChiSquareP),
                                             exactCsv(p.devianceBootstrapP)};
    std::vector<std::string> row = fields;
    if (extended) {
      row.insert(row.end(), {"fit", "", "", "", "", "", "", ""});
    }
    out += results::csvRecord(row);
  }
  if (const auto& c = r.comparison) {
    out += extra("", "", exactCsv(c->logLikSeparate),
                 {"comparison", "", "separate", "", "", "", "", ""});
    const auto test = [&](const char* model, double logLik, const analysis::LikelihoodRatioTest& t,
                          double estimate) {
      out += extra("", "", exactCsv(logLik),
                   {"comparison", "", model, exactCsv(t.chiSquare), exactCsv(t.df), "",
                    exactCsv(t.p), exactCsv(estimate)});
    };
    test("equal_threshold", c->logLikEqualThreshold, c->equalThreshold, c->commonThreshold);
    test("equal_slope", c->logLikEqualSlope, c->equalSlope, c->commonSigma);
    out += extra("", "", exactCsv(c->logLikIdentical),
                 {"comparison", "", "identical", exactCsv(c->identical.chiSquare),
                  exactCsv(c->identical.df), "", exactCsv(c->identical.p), ""});
  }
  if (const auto& s = r.perSubject) {
    for (std::size_t i = 0; i < s->subjects.size(); ++i) {
      for (std::size_t g = 0; g < s->groups.size(); ++g) {
        out += extra(s->groups[g], exactCsv(s->thresholds[i][g]), "",
                     {"subject_threshold", s->subjects[i], "", "", "", "", "", ""});
      }
    }
    if (const auto& t = s->paired) {
      out += extra("", "", "",
                   {"within_subject_test", "", "paired-t", exactCsv(t->t), exactCsv(t->df), "",
                    exactCsv(t->p), exactCsv(t->estimate)});
    } else if (const auto& a = s->rm) {
      out += extra("", "", "",
                   {"within_subject_test", "", "rm-anova", exactCsv(a->f), exactCsv(a->df1),
                    exactCsv(a->df2), exactCsv(a->p), ""});
    }
  }
  return out;
}

Json intervalJson(const std::optional<Interval>& i) {
  return i ? Json::array({i->low, i->high}) : Json(nullptr);
}

Json orNull(const std::optional<std::string>& text) {
  return text ? Json(*text) : Json(nullptr);
}

} // namespace

namespace {

Json comparisonJson(const std::optional<analysis::PsychometricComparison>& c) {
  if (!c) {
    return nullptr;
  }
  const auto test = [](double logLik, const analysis::LikelihoodRatioTest& t) {
    return Json{{"loglik", logLik}, {"chi_squared", t.chiSquare}, {"df", t.df}, {"p", t.p}};
  };
  Json threshold = test(c->logLikEqualThreshold, c->equalThreshold);
  threshold["common_threshold"] = c->commonThreshold;
  Json slope = test(c->logLikEqualSlope, c->equalSlope);
  slope["common_sigma"] = c->commonSigma;
  return Json{{"loglik_separate", c->logLikSeparate},
              {"equal_threshold", threshold},
              {"equal_slope", slope},
              {"identical", test(c->logLikIdentical, c->identical)}};
}

Json perSubjectJson(const FitReport& r) {
  if (!r.perSubject) {
    return nullptr;
  }
  const SubjectThresholds& s = *r.perSubject;
  Json subjects = Json::array();
  for (std::size_t i = 0; i < s.subjects.size(); ++i) {
    subjects.push_back(Json{{"subject", s.subjects[i]}, {"thresholds", s.thresholds[i]}});
  }
  Json test = nullptr;
  if (s.paired) {
    const analysis::TTestResult& t = *s.paired;
    test = Json{{"test", "paired-t"}, {"estimate", t.estimate},
                {"ci_low", t.ciLow},  {"ci_high", t.ciHigh},
                {"t", t.t},           {"df", t.df},
                {"p", t.p},           {"cohen_d", t.cohenD}};
  } else if (s.rm) {
    const analysis::RmAnova& a = *s.rm;
    test = Json{{"test", "rm-anova"},
                {"f", a.f},
                {"df1", a.df1},
                {"df2", a.df2},
                {"p", a.p},
                {"generalized_eta2", a.generalizedEta2},
                {"gg_epsilon", reports::orNull(a.ggEpsilon)},
                {"gg_p", reports::orNull(a.ggP)}};
  }
  return Json{{"column", *r.request.perSubject},
              {"groups", s.groups},
              {"subjects", subjects},
              {"excluded", s.excluded},
              {"test", test}};
}

} // namespace

Json toJson(const FitReport& r) {
  const analysis::PsychometricOptions& o = r.request.options;
  Json fits = Json::array();
  for (const GroupFit& g : r.fits) {
    const PsychometricFit& p = g.fit;
    fits.push_back(Json{{"group", g.group},
                        {"n", p.trials},
                        {"mu", p.mu},
                        {"sigma", p.sigma},
                        {"guess", p.guess},
                        {"lapse", p.lapse},
                        {"threshold", reports::orNull(p.threshold)},
                        {"slope", reports::orNull(p.slopeAtThreshold)},
                        {"loglik", p.logLikelihood},
                        {"deviance", p.deviance},
                        {"deviance_df", p.devianceDf},
                        {"deviance_p_chisq", reports::orNull(p.devianceChiSquareP)},
                        {"deviance_p_bootstrap", reports::orNull(p.devianceBootstrapP)},
                        {"converged", p.converged},
                        {"note", p.note},
                        {"ci", Json{{"mu", intervalJson(p.muCi)},
                                    {"sigma", intervalJson(p.sigmaCi)},
                                    {"threshold", intervalJson(p.thresholdCi)}}}});
  }
  return Json{{"level", r.request.level},
              {"correct", r.request.correct},
              {"total", orNull(r.request.total)},
              {"by", orNull(r.request.by)},
              {"function", std::string(shapeName(o.shape))},
              {"files", r.source.files},
              {"guess_free", o.guessFree},
              {"lapse_free", o.lapseFree},
              {"lapse_max", o.lapseFree ? Json(o.lapseMax) : Json(nullptr)},
              {"threshold_proportion", o.thresholdProportion},
              {"bootstrap", o.bootstrapSamples},
              {"seed", o.bootstrapSeed},
              {"ci_level", o.ciLevel},
              {"rows", r.source.rows},
              {"excluded_missing", r.excludedMissing},
              {"fits", fits},
              {"comparison", comparisonJson(r.comparison)},
              {"per_subject", perSubjectJson(r)}};
}

std::string render(const FitReport& report, Format format) {
  if (format == Format::Json) {
    return jsonText(toJson(report), {"fits"});
  }
  if (format == Format::Csv) {
    return csv(report);
  }
  return tables(report, format == Format::Markdown ? markdownTable : textTable);
}

} // namespace depthcue::reports
