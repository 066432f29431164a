#pragma once

// A general derivative-free minimiser for small problems (a handful of parameters).

#include <functional>
#include <span>
#include <vector>

namespace depthcue::analysis {

struct NelderMeadOptions {
  int maxIterations = 2000;
  // Stop when the simplex's values span less than this (absolute + relative to |f|) and its
  // vertices lie within xTolerance of the best one in every coordinate.
  double fTolerance = 1e-12;
  double xTolerance = 1e-10;
};

struct NelderMeadResult {
  std::vector<double> x;
  double value = 0.0;
  int iterations = 0;
  bool converged = false; // false when maxIterations ran out
};

// Minimises f from `start` with an initial simplex of start + step[i] * e_i, using the
// standard coefficients (reflection 1, expansion 2, contraction 1/2, shrink 1/2). f may
// return +inf to reject a point. Deterministic: ties keep the earlier vertex.
NelderMeadResult nelderMead(const std::function<double(std::span<const double>)>& f,
                            std::vector<double> start, std::span<const double> step,
                            const NelderMeadOptions& options = {});

} // namespace depthcue::analysis
