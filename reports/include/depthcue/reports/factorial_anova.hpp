#pragma once

// `depthcue analyze FILE... --dv COLUMN [--between A,B] [--within C,D --subject COLUMN]
// [--ss-type 2|3]`: the factorial, repeated-measures or mixed ANOVA
// (analysis/factorial_anova.hpp) on pooled rows. With within factors (or a --subject), each
// subject's rows are averaged to one value per within cell first, and the report says how
// many rows that took; without, every row is one observation.

#include "depthcue/analysis/factorial_anova.hpp"
#include "depthcue/reports/format.hpp"
#include "depthcue/reports/json_layout.hpp"
#include "depthcue/reports/row_source.hpp"
#include "depthcue/results/table.hpp"

#include <optional>
#include <string>
#include <vector>

namespace depthcue::reports {

struct FactorialRequest {
  std::string dv;
  std::vector<std::string> between, within;
  std::optional<std::string> subject;
  analysis::SumOfSquaresType type = analysis::SumOfSquaresType::III;
  // --emmeans FACTOR: its estimated marginal means and every pair compared (emmeans' way).
  std::optional<std::string> emmeans;
  analysis::EmmAdjust adjust = analysis::EmmAdjust::Tukey;
};

struct FactorialReport {
  FactorialRequest request;
  RowSource source;
  std::size_t excludedMissing = 0;
  // Each factor's levels in order of first appearance, between factors first.
  std::vector<std::vector<std::string>> betweenLevels, withinLevels;
  std::vector<std::size_t> unitsPerBetweenCell; // row-major over the between factors
  std::size_t rowsUsed = 0;
  bool aggregated = false; // rows were averaged to one value per unit and cell
  analysis::FactorialDesign design;
  analysis::FactorialData data;       // the units' values, as the ANOVA took them (for plots)
  std::vector<std::string> unitNames; // subjects (empty names without --subject)
  analysis::FactorialAnova anova;
  std::optional<analysis::FactorialMeans> means; // with --emmeans
};

// "tukey", "holm", "bonferroni", "bh", "none".
std::optional<analysis::EmmAdjust> emmAdjustNamed(std::string_view name);

// Throws InputError for unknown columns, --emmeans naming no factor of the design, a factor
// named twice, a factor with fewer than two
// levels, a subject at two levels of a between factor, a subject missing a within cell, or
// an empty between cell (each naming the subject, factor and levels), and the analysis's
// DomainErrors.
FactorialReport factorialReport(const results::Table& table, const FactorialRequest& request,
                                const std::vector<results::RowFilter>& filters);

Json toJson(const FactorialReport& report);
std::string render(const FactorialReport& report, Format format);

// One effect in APA style: "F(1, 9) = 20.69, p = .001, eta^2_p = .70, 95% CI [.25, .83],
// eta^2_G = .45"; a within term of more than one contrast uses the Greenhouse–Geisser
// corrected df and p, and says so.
std::string apaLine(const analysis::FactorialEffect& effect);

} // namespace depthcue::reports
