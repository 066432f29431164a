#pragma once

// `depthcue analyze FILE... --glmm --correct COLUMN --fixed A[,B...] --subject COLUMN`: the
// trial-level binomial GLMM (analysis/glmm.hpp) of 0/1 answers on factors, every
// interaction (R's a * b), treatment-coded against each factor's first level: numeric order
// when every level is a number, else byte order (R's in the C locale; R's default locale
// collation can differ, e.g. for "Mono" and "lf"), with a random intercept per subject
// or random slopes on every fixed column; Wald z tests per coefficient and likelihood-ratio
// tests per term (each term after the terms that do not contain it, Type II style).

#include "depthcue/analysis/glmm.hpp"
#include "depthcue/reports/format.hpp"
#include "depthcue/reports/json_layout.hpp"
#include "depthcue/reports/row_source.hpp"
#include "depthcue/results/table.hpp"

#include <optional>
#include <string>
#include <vector>

namespace depthcue::reports {

struct GlmmRequest {
  std::string correct;
  std::optional<std::string> total; // with it, `correct` counts the correct trials of a row
  std::vector<std::string> fixed;
  std::string subject;
  analysis::GlmmOptions options;
  bool likelihoodRatioTests = true; // false: the one fit alone (benchmarks)
};

struct GlmmTermTest {
  std::string term; // "display", "display:method"
  double df = 0.0, chiSquare = 0.0, p = 1.0;
  bool trustworthy = true; // both fits converged and the larger one fits no worse
};

struct GlmmReport {
  GlmmRequest request;
  RowSource source;
  std::size_t excludedMissing = 0;
  std::vector<std::vector<std::string>> levels; // per fixed factor, the reference first
  std::vector<std::string> columns;             // "(Intercept)", "displaymonitor", ...
  std::size_t cells = 0;
  analysis::GlmmFit fit;
  std::vector<GlmmTermTest> tests;
};

// Throws InputError for unknown columns, a cell that is not a 0/1 answer (or a whole count
// with --total) located in its file and line, a factor with fewer than two levels, and the
// analysis's DomainErrors.
GlmmReport glmmReport(const results::Table& table, const GlmmRequest& request,
                      const std::vector<results::RowFilter>& filters);

Json toJson(const GlmmReport& report);
std::string render(const GlmmReport& report, Format format);

// "logit", "probit".
std::optional<analysis::GlmmLink> glmmLinkNamed(std::string_view name);

} // namespace depthcue::reports
