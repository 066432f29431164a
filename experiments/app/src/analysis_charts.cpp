#include "depthcue/app/analysis_charts.hpp"

#include "depthcue/analysis/distributions.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace depthcue::app {

namespace {

// Distinct colours for the trace levels, and a light version of each for subjects' lines.
constexpr const char* kPalette[] = {"#1f4e99", "#c62828", "#2e7d32", "#ef6c00",
                                    "#6a1b9a", "#00838f", "#5d4037", "#455a64"};
constexpr const char* kLightPalette[] = {"#a9bddf", "#ebaaaa", "#a8d5aa", "#f8c99a",
                                         "#cfa8dc", "#99d5db", "#c4b1aa", "#b3c0c6"};
constexpr std::size_t kColors = 8;

// A factor of the design: whether within, its index, levels and name.
struct Axis {
  bool within = false;
  std::size_t index = 0;
  std::string name;
  std::vector<std::string> levels;
};

// Unit u's mean over the within cells where the x (and trace, when within) factors take
// these levels; the between factors are the unit's own.
double unitMean(const reports::FactorialReport& r, std::size_t u, const Axis& x, std::size_t xi,
                const std::optional<Axis>& trace, std::size_t ti) {
  const std::vector<std::size_t>& counts = r.design.withinLevels;
  const std::vector<double>& values = r.data.values[u];
  double sum = 0.0;
  int n = 0;
  for (std::size_t c = 0; c < values.size(); ++c) {
    std::size_t rest = c;
    std::vector<std::size_t> levels(counts.size());
    for (std::size_t f = counts.size(); f-- > 0;) {
      levels[f] = rest % counts[f];
      rest /= counts[f];
    }
    if (x.within && levels[x.index] != xi) {
      continue;
    }
    if (trace && trace->within && levels[trace->index] != ti) {
      continue;
    }
    sum += values[c];
    ++n;
  }
  return sum / n;
}

bool unitIn(const reports::FactorialReport& r, std::size_t u, const Axis& a, std::size_t level) {
  return a.within || r.data.between[u][a.index] == level;
}

} // namespace

LineChart conditionMeansChart(const reports::FactorialReport& r) {
  const auto axisOf = [&](bool within, std::size_t i) {
    return Axis{within, i, within ? r.design.withinNames[i] : r.design.betweenNames[i],
                within ? r.withinLevels[i] : r.betweenLevels[i]};
  };
  const bool anyWithin = !r.design.withinNames.empty();
  const Axis x = anyWithin ? axisOf(true, 0) : axisOf(false, 0);
  std::optional<Axis> trace;
  if (anyWithin && !r.design.betweenNames.empty()) {
    trace = axisOf(false, 0);
  } else if (anyWithin && r.design.withinNames.size() > 1) {
    trace = axisOf(true, 1);
  } else if (!anyWithin && r.design.betweenNames.size() > 1) {
    trace = axisOf(false, 1);
  }
  LineChart chart;
  chart.title = fmt::format("{}: mean by {}{} (95% CI of the {}' values)", r.request.dv, x.name,
                            trace ? " and " + trace->name : "",
                            r.request.subject ? "subjects" : "observations");
  chart.xTitle = x.name;
  chart.yTitle = r.request.dv;
  chart.xLabels = x.levels;
  chart.yFromZero = false;
  const std::size_t units = r.data.values.size();
  const std::size_t traces = trace ? trace->levels.size() : 1;
  // Horizontal offsets keep the traces' bars apart.
  const auto offset = [&](std::size_t t) {
    return traces == 1 ? 0.0
                       : 0.12 * (static_cast<double>(t) - 0.5 * static_cast<double>(traces - 1));
  };
  // Subjects' own lines first, behind the means: only where x varies within subjects.
  if (x.within && r.request.subject) {
    bool first = true;
    for (std::size_t u = 0; u < units; ++u) {
      for (std::size_t t = 0; t < traces; ++t) {
        if (trace && !trace->within && !unitIn(r, u, *trace, t)) {
          continue;
        }
        LineSeries line;
        line.name = "each subject";
        line.style = SeriesStyle::Line;
        line.color = kLightPalette[t % kColors];
        line.inLegend = first;
        line.widthPx = 1.0;
        first = false;
        for (std::size_t xi = 0; xi < x.levels.size(); ++xi) {
          line.x.push_back(static_cast<double>(xi) + 1.0 + offset(t));
          line.y.push_back(unitMean(r, u, x, xi, trace, t));
        }
        chart.series.push_back(std::move(line));
      }
    }
  }
  for (std::size_t t = 0; t < traces; ++t) {
    LineSeries means, bars, dots;
    const std::string label = trace ? fmt::format("{} {}", trace->name, trace->levels[t]) : "mean";
    means.name = label;
    means.style = SeriesStyle::Line;
    means.color = kPalette[t % kColors];
    means.widthPx = 2.5;
    bars.name = "95% CI";
    bars.style = SeriesStyle::ErrorBars;
    bars.color = kPalette[t % kColors];
    bars.inLegend = t == 0;
    bars.widthPx = 1.5;
    dots.name = label;
    dots.style = SeriesStyle::Dots;
    dots.color = kPalette[t % kColors];
    dots.inLegend = false;
    for (std::size_t xi = 0; xi < x.levels.size(); ++xi) {
      std::vector<double> v;
      for (std::size_t u = 0; u < units; ++u) {
        if (!unitIn(r, u, x, xi) || (trace && !unitIn(r, u, *trace, t))) {
          continue;
        }
        v.push_back(unitMean(r, u, x, xi, trace, t));
      }
      if (v.empty()) {
        continue;
      }
      double mean = 0.0;
      for (const double value : v) {
        mean += value / static_cast<double>(v.size());
      }
      double ss = 0.0;
      for (const double value : v) {
        ss += (value - mean) * (value - mean);
      }
      const double position = static_cast<double>(xi) + 1.0 + offset(t);
      means.x.push_back(position);
      means.y.push_back(mean);
      dots.x.push_back(position);
      dots.y.push_back(mean);
      if (v.size() > 1) {
        const double n = static_cast<double>(v.size());
        const double half =
            analysis::studentTQuantile(0.975, n - 1.0) * std::sqrt(ss / (n - 1.0) / n);
        bars.x.push_back(position);
        bars.y.push_back(mean - half);
        bars.yHigh.push_back(mean + half);
      }
    }
    chart.series.push_back(std::move(bars));
    chart.series.push_back(std::move(means));
    chart.series.push_back(std::move(dots));
  }
  return chart;
}

LineChart psychometricCurvesChart(const reports::FitReport& r) {
  const analysis::PsychometricOptions& o = r.request.options;
  LineChart chart;
  chart.title = fmt::format("Psychometric fits: proportion correct by {}{} (dot area: trials)",
                            r.request.level, r.request.by ? " per " + *r.request.by : "");
  chart.xTitle = r.request.level;
  chart.yTitle = "proportion correct";
  chart.yLow = 0.0;
  chart.yHigh = 1.0;
  double low = INFINITY, high = -INFINITY;
  std::size_t most = 1;
  for (const reports::GroupFit& g : r.fits) {
    for (const analysis::LevelCount& c : g.counts) {
      low = std::min(low, c.level);
      high = std::max(high, c.level);
      most = std::max(most, c.total);
    }
  }
  for (std::size_t gi = 0; gi < r.fits.size(); ++gi) {
    const reports::GroupFit& g = r.fits[gi];
    const std::string color = kPalette[gi % kColors];
    LineSeries dots{g.group, {}, {}, SeriesStyle::Dots, {}, color};
    for (const analysis::LevelCount& c : g.counts) {
      dots.x.push_back(c.level);
      dots.y.push_back(static_cast<double>(c.correct) / static_cast<double>(c.total));
      // Area in proportion to the trials: diameter 4 to 22 pixels.
      dots.sizes.push_back(
          4.0 + 18.0 * std::sqrt(static_cast<double>(c.total) / static_cast<double>(most)));
    }
    LineSeries curve{fmt::format("{}: fit", g.group), {}, {}, SeriesStyle::Line, {}, color};
    curve.widthPx = 2.0;
    const analysis::PsychometricFit& f = g.fit;
    const double from =
        o.shape == analysis::PsychometricShape::Weibull ? std::max(low, 1e-9 * high) : low;
    for (int i = 0; i <= 200; ++i) {
      const double x = from + (high - from) * i / 200.0;
      curve.x.push_back(x);
      curve.y.push_back(analysis::psychometricValue(o.shape, x, f.mu, f.sigma, f.guess, f.lapse));
    }
    chart.series.push_back(std::move(curve));
    chart.series.push_back(std::move(dots));
    if (f.threshold) {
      const double p = o.thresholdProportion;
      if (f.thresholdCi) {
        LineSeries interval{fmt::format("{}: threshold 95% CI", g.group),
                            {f.thresholdCi->low, f.thresholdCi->high},
                            {p, p},
                            SeriesStyle::Line,
                            {},
                            color,
                            true};
        chart.series.push_back(std::move(interval));
      }
      LineSeries mark{fmt::format("{}: threshold {:.4g}", g.group, *f.threshold),
                      {*f.threshold},
                      {p},
                      SeriesStyle::Rings,
                      {},
                      color};
      chart.series.push_back(std::move(mark));
    }
  }
  return chart;
}

} // namespace depthcue::app
