#include "depthcue/analysis/optimize.hpp"

#include "depthcue/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>

namespace depthcue::analysis {

NelderMeadResult nelderMead(const std::function<double(std::span<const double>)>& f,
                            std::vector<double> start, std::span<const double> step,
                            const NelderMeadOptions& options) {
  const std::size_t n = start.size();
  requireState(step.size() == n, "nelderMead", "give one step per coordinate of the start");
  std::vector<std::vector<double>> vertex(n + 1, start);
  std::vector<double> value(n + 1);
  for (std::size_t i = 0; i < n; ++i) {
    vertex[i + 1][i] += step[i];
  }
  for (std::size_t i = 0; i <= n; ++i) {
    value[i] = f(vertex[i]);
  }
  std::vector<std::size_t> order(n + 1);
  std::vector<double> centroid(n), trial(n), trial2(n);
  const auto pointAlong = [&](double t, std::vector<double>& out, std::size_t worst) {
    // centroid + t * (centroid - worst)
    for (std::size_t j = 0; j < n; ++j) {
      out[j] = centroid[j] + t * (centroid[j] - vertex[worst][j]);
    }
  };
  NelderMeadResult result;
  int iteration = 0;
  for (; iteration < options.maxIterations; ++iteration) {
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return value[a] < value[b]; });
    const std::size_t best = order.front();
    const std::size_t worst = order.back();
    const std::size_t secondWorst = order[n - 1];
    // Convergence: values and vertices both collapsed onto the best vertex.
    const double spread = value[worst] - value[best];
    bool small =
        std::isfinite(spread) && spread <= options.fTolerance * (1.0 + std::abs(value[best]));
    for (std::size_t i = 0; small && i <= n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        if (std::abs(vertex[i][j] - vertex[best][j]) >
            options.xTolerance * (1.0 + std::abs(vertex[best][j]))) {
          small = false;
          break;
        }
      }
    }
    if (small) {
      result.converged = true;
      break;
    }
    std::fill(centroid.begin(), centroid.end(), 0.0);
    for (std::size_t i = 0; i <= n; ++i) {
      if (i == worst) {
        continue;
      }
      for (std::size_t j = 0; j < n; ++j) {
        centroid[j] += vertex[i][j] / static_cast<double>(n);
      }
    }
    pointAlong(1.0, trial, worst);
    const double reflected = f(trial);
    if (reflected < value[best]) {
      pointAlong(2.0, trial2, worst);
      const double expanded = f(trial2);
      if (expanded < reflected) {
        vertex[worst] = trial2;
        value[worst] = expanded;
      } else {
        vertex[worst] = trial;
        value[worst] = reflected;
      }
      continue;
    }
    if (reflected < value[secondWorst]) {
      vertex[worst] = trial;
      value[worst] = reflected;
      continue;
    }
    // Contraction: outside when the reflected point beat the worst, inside otherwise.
    const bool outside = reflected < value[worst];
    pointAlong(outside ? 0.5 : -0.5, trial2, worst);
    const double contracted = f(trial2);
    if (contracted < (outside ? reflected : value[worst])) {
      vertex[worst] = trial2;
      value[worst] = contracted;
      continue;
    }
    for (std::size_t i = 0; i <= n; ++i) {
      if (i == best) {
        continue;
      }
      for (std::size_t j = 0; j < n; ++j) {
        vertex[i][j] = vertex[best][j] + 0.5 * (vertex[i][j] - vertex[best][j]);
      }
      value[i] = f(vertex[i]);
    }
  }
  const auto bestIt = std::min_element(value.begin(), value.end());
  const auto bestIndex = static_cast<std::size_t>(bestIt - value.begin());
  result.x = vertex[bestIndex];
  result.value = *bestIt;
  result.iterations = iteration;
  return result;
}

} // namespace depthcue::analysis
