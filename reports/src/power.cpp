#include "depthcue/reports/power.hpp"

#include "depthcue/analysis/power.hpp"

#include <fmt/format.h>

namespace depthcue::reports {

AnovaEffect effectFromAnova(double f, double df1, double df2) {
  AnovaEffect effect{f, df1, df2, analysis::eta2FromF(f, df1, df2), 0.0};
  effect.cohenF = analysis::cohenFFromEta2(effect.eta2);
  return effect;
}

PowerReport powerAtN(double cohenF, double alpha, std::size_t groups, std::size_t perGroup) {
  PowerReport report;
  report.cohenF = cohenF;
  report.alpha = alpha;
  report.groups = groups;
  report.perGroup = perGroup;
  report.power = analysis::anovaPower(cohenF, alpha, groups, perGroup);
  return report;
}

PowerReport nForPower(double cohenF, double alpha, std::size_t groups, double wantedPower) {
  // anovaSampleSize answers at most 10^7 per group, so perGroup * groups stays far from overflow.
  PowerReport report = powerAtN(cohenF, alpha, groups,
                                analysis::anovaSampleSize(cohenF, alpha, groups, wantedPower));
  report.wantedPower = wantedPower;
  return report;
}

std::string powerText(const PowerReport& r) {
  std::string out;
  if (r.from) {
    out = fmt::format(
        "effect: Cohen's f = {:.6g} (from F({:g}, {:g}) = {:g}: partial eta^2 = {:.6g})\n",
        r.cohenF, r.from->df1, r.from->df2, r.from->f, r.from->eta2);
  } else {
    out = fmt::format("effect: Cohen's f = {:.6g}\n", r.cohenF);
  }
  if (!r.wantedPower) {
    out += fmt::format("design: one-way ANOVA, {} groups of {}, alpha = {:g}\n", r.groups,
                       r.perGroup, r.alpha);
    return out + fmt::format("power: {:.7g}\n", r.power);
  }
  out += fmt::format("design: one-way ANOVA, {} groups, alpha = {:g}\n", r.groups, r.alpha);
  return out + fmt::format("n per group for {:g}% power: {} ({} in total; power {:.7g})\n",
                           *r.wantedPower * 100.0, r.perGroup, r.perGroup * r.groups, r.power);
}

std::string binomialText(const BinomialReport& r) {
  const analysis::BinomialTest& b = r.test;
  return fmt::format("binomial test: {} of {} (estimate {:.6g}) against p0 = {:g}, {}\n"
                     "p = {:.17g}\n"
                     "{:g}% Clopper-Pearson interval: [{:.7g}, {:.7g}]\n",
                     b.k, b.n, b.estimate, b.p0, r.alternative, b.p, r.confidence * 100.0, b.ciLow,
                     b.ciHigh);
}

Json toJson(const PowerReport& r) {
  Json from = nullptr;
  if (r.from) {
    from = Json{{"f", r.from->f},
                {"df1", r.from->df1},
                {"df2", r.from->df2},
                {"partial_eta2", r.from->eta2}};
  }
  return Json{{"computation", "power"},    {"cohen_f", r.cohenF},
              {"from_anova", from},        {"groups", r.groups},
              {"alpha", r.alpha},          {"wanted_power", orNull(r.wantedPower)},
              {"n_per_group", r.perGroup}, {"n_total", r.perGroup * r.groups},
              {"power", r.power}};
}

Json toJson(const BinomialReport& r) {
  const analysis::BinomialTest& b = r.test;
  return Json{{"computation", "binomial"},
              {"k", b.k},
              {"n", b.n},
              {"p0", b.p0},
              {"alternative", r.alternative},
              {"estimate", b.estimate},
              {"p", b.p},
              {"confidence", r.confidence},
              {"ci", Json::array({b.ciLow, b.ciHigh})}};
}

} // namespace depthcue::reports
