#pragma once

// Factorial ANOVA with any number of between-subject and within-subject factors, as R's
// car::Anova computes it on the multivariate linear model (and afex::aov_car reports it):
//
//   Y (units × within cells, one value per unit and cell) ~ between factors, sum-to-zero
//   coded with every interaction. For each within term T (the empty term included) the
//   columns of Y are projected on T's orthonormal contrasts P_T (Kronecker products of
//   normalised Helmert contrasts for T's factors and 1/√L for the others); for each between
//   term B the hypothesis SSP H of B on Y·P_T and the residual SSP E of the full model give
//   the univariate test of B:T:
//
//     F = (tr H / (df_B d_T)) / (tr E / (df_res d_T)).
//
// Type III: H is B's columns after every other column. Type II (car's Anova, type = 2): H is
// B after the terms that do not contain B. Every term contains the intercept, so in Type II
// it (which, crossed with a within term, is that term's main effect) is tested alone: the
// units' weighted mean, where Type III tests the unweighted mean of the between cells.
// With no within factors this is the ordinary between-subjects factorial ANOVA.
//
// Each H is a sum of squares of QR effects (the columns tested ordered last), never a
// difference of residual sums, so a small effect keeps its digits beside a large residual;
// values are shifted by the first one, so a shared offset (1e12 + O(1)) costs nothing.
//
// Sphericity for a within term of d_T > 1 contrasts, from E (car's summary.Anova.mlm):
//   Greenhouse–Geisser ε = (tr E)² / (d_T tr E²);
//   Huynh–Feldt ε = ((df_res + 1) d_T ε_GG − 2) / (d_T (df_res − d_T ε_GG)) (Lecoutre's
//   form), reported as computed and capped at 1 for its p;
//   Mauchly's W = det E / (tr E / d_T)^d_T, its p from Anderson's chi-squared series on
//   df_res (car and R's mauchly.test write the number of cells for d_T in one factor of the
//   second-order term; from d_T = 3 on their p differs in the fifth digit).
//
// Effect sizes: partial η² = SS / (SS + SS_error) with its interval by inverting the
// noncentral F (etaSquaredInterval); generalized η² (Olejnik & Algina 2003, afex's "ges",
// no factor observed) = SS / (SS + the sum of every error stratum's SS); with no within
// factors, partial ω² = (SS − df MS_error) / (SS + (N − df) MS_error), N the units, reported
// as computed (it is negative when F < 1).

#include "depthcue/analysis/anova.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace depthcue::analysis {

enum class SumOfSquaresType { II, III };

// Factor names name the terms and the errors; levels are counts (≥ 2 each).
struct FactorialDesign {
  std::vector<std::string> betweenNames, withinNames;
  std::vector<std::size_t> betweenLevels, withinLevels;
};

// One row per unit (a subject, or an observation when there are no within factors).
// between[u][f]: the unit's level of between factor f, in [0, betweenLevels[f]).
// values[u][c]: the unit's value in within cell c, cells in row-major order over the within
// factors (the first factor varies slowest); one value with no within factors.
struct FactorialData {
  std::vector<std::vector<std::size_t>> between;
  std::vector<std::vector<double>> values;
};

struct FactorialEffect {
  std::vector<std::size_t> between, within; // the term's factors, by index, ascending
  double df1 = 0.0, df2 = 0.0;
  double ss = 0.0, ssError = 0.0;
  double f = 0.0, p = 1.0;
  double partialEta2 = 0.0, generalizedEta2 = 0.0;
  std::optional<EtaSquaredInterval> partialEta2Interval; // none where F is too large to invert
  std::optional<double> partialOmega2;                   // designs without within factors
  // Within terms of more than one contrast; hf* and mauchlyP are none where undefined.
  std::optional<double> ggEpsilon, ggP, hfEpsilon, hfP, mauchlyW, mauchlyP;
};

struct FactorialAnova {
  SumOfSquaresType type = SumOfSquaresType::III;
  std::size_t units = 0;
  double residualDf = 0.0;   // units − between-model parameters
  double ssBetweenError = 0; // the units' error stratum (the between effects' error SS)
  // Between terms first (main effects, then interactions by order), then each within term
  // crossed with the intercept and every between term, as afex orders them.
  std::vector<FactorialEffect> effects;
};

// Throws DomainError for no factors, a factor with fewer than two levels, ragged or
// out-of-range data, non-finite values, an empty between cell (the model is then
// rank-deficient: names the first by its level numbers), no residual degrees of freedom, or an
// error stratum of zero up to rounding (F undefined).
FactorialAnova factorialAnova(const FactorialDesign& design, const FactorialData& data,
                              SumOfSquaresType type);

// The estimated marginal means of one factor's levels after the factorial ANOVA, and every
// pair of them compared, as emmeans computes them on afex's multivariate model: each level's
// mean averages the between cells with equal weights (and, for a within factor, the other
// within cells), its SE from the residual covariance S = E / df_res of the cell values,
//   var = (L'SL / C²) Σ_c 1 / n_c   (C between cells averaged, n_c units each),
// t on df_res. Pairs (i, j), i < j in level order, estimate mean_i − mean_j (emmeans'
// "i - j"); Tukey's p is the studentized range's for the factor's k levels on df_res, the
// others as adjustP.
enum class EmmAdjust { Tukey, Holm, Bonferroni, BenjaminiHochberg, None };

struct EmmPair {
  std::size_t first = 0, second = 0;
  double estimate = 0.0, se = 0.0, df = 0.0, t = 0.0;
  double p = 1.0;         // unadjusted two-sided
  double pAdjusted = 1.0; // by the family's method
};

struct FactorialMeans {
  bool within = false;
  std::size_t factor = 0;
  EmmAdjust adjust = EmmAdjust::Tukey;
  double confidence = 0.95;
  struct Level {
    double mean = 0.0, se = 0.0, df = 0.0, ciLow = 0.0, ciHigh = 0.0;
  };
  std::vector<Level> levels;
  std::vector<EmmPair> pairs;
};

// Throws as factorialAnova, and DomainError for a factor index out of range or a confidence
// outside (0, 1).
FactorialMeans factorialMeans(const FactorialDesign& design, const FactorialData& data, bool within,
                              std::size_t factor, EmmAdjust adjust, double confidence = 0.95);

// Every subset of the factors {0, …, count − 1}, the empty one (the intercept) first, then by
// size and lexicographically: the terms R's a * b * c has, in its order.
std::vector<std::vector<std::size_t>> factorialTerms(std::size_t count);

// "display:method": the term's factor names joined, between factors first.
std::string effectName(const FactorialEffect& effect, const FactorialDesign& design);

} // namespace depthcue::analysis
