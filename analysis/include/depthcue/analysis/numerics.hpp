#pragma once

// General numerics for small problems, used by the model fits: a Cholesky solve, a bounded
// Newton minimiser with an analytic Hessian, sample quantiles, and the logit pair that maps a
// bounded interval onto the real line.

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace depthcue::analysis {

using Matrix = std::vector<std::vector<double>>; // row-major, square where a solve needs it

// Solves A x = b for symmetric A (small: the fits use n <= 4) by Cholesky, leaving x in `b`;
// false, with `b` unspecified, where A is not positive definite.
bool choleskySolve(Matrix a, std::vector<double>& b);

// The sample quantile of type 7 (Hyndman & Fan; R's default): linear between the order
// statistics around (n - 1) * probability. `values` must not be empty.
double quantileType7(std::vector<double> values, double probability);

// log(t / (1 - t)) for t in (0, 1), and its inverse 1 / (1 + exp(-w)).
double logit(double t);
double logistic(double w);

// A point of a twice-differentiable objective: its value, gradient and Hessian.
struct NewtonPoint {
  double value = 0.0;
  std::vector<double> gradient;
  Matrix hessian;
};

// The box a bounded minimiser keeps to; a parameter that is not free stays where it starts.
struct Box {
  std::vector<double> low;
  std::vector<double> high;
  std::vector<bool> free;
};

struct BoundedNewtonResult {
  std::vector<double> x;
  NewtonPoint at;                  // the objective at x
  std::vector<std::size_t> active; // the free parameters not held on a bound at the end
  bool positiveDefinite = false;   // the last step's Hessian needed no damping
  bool smallStep = false;          // stopped because no step was left to take
  double lastStep = 0.0;           // the last Newton step's largest relative size (inf: none)
  int iterations = 0;
};

// Projected Newton (Bertsekas' epsilon-active set): a free parameter within eps of a bound
// that its gradient pushes against is put onto the bound and held; the others take a Newton
// step (Levenberg-damped where the Hessian is not positive definite), truncated where it
// would leave the box and backtracked until the objective decreases. `start` must lie in the
// box.
BoundedNewtonResult boundedNewton(const std::function<NewtonPoint(std::span<const double>)>& f,
                                  std::vector<double> start, const Box& box,
                                  int maxIterations = 200);

} // namespace depthcue::analysis
