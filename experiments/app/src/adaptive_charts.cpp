#include "depthcue/app/adaptive_charts.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>

namespace depthcue::app {

namespace {

constexpr const char* kCorrectColor = "#2e7d32";
constexpr const char* kWrongColor = "#c62828";
constexpr const char* kLevelColor = "#9e9e9e";
constexpr const char* kEstimateColor = "#1f4e99";

double power10(double x) {
  return std::pow(10.0, x);
}

std::string fileSafe(const std::string& text) {
  std::string out = text;
  for (char& c : out) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '.' || c == '_' || c == '-';
    c = plain ? c : '_';
  }
  return out;
}

// The estimate and its interval (QUEST: 95 % credible interval; staircase: ± 1 SD of the
// last k reversals on its own scale); nothing for a staircase without an estimate.
struct Interval {
  double estimate = 0.0, low = 0.0, high = 0.0;
  std::string name;
};

std::optional<Interval> intervalOf(const experiments::TrackSummary& s) {
  if (const auto& q = s.quest) {
    return Interval{power10(q->meanLog10), power10(q->lowLog10), power10(q->highLog10),
                    "95% credible interval"};
  }
  const experiments::StaircaseEstimate& e = *s.staircase;
  if (!e.mean) {
    return std::nullopt;
  }
  const double sd = e.sd.value_or(0.0);
  const std::string name = fmt::format("±1 SD of the last {} reversals", e.k);
  if (e.logScale) {
    const double m = std::log10(*e.mean);
    return Interval{*e.mean, power10(m - sd), power10(m + sd), name + " (log10)"};
  }
  return Interval{*e.mean, *e.mean - sd, *e.mean + sd, name};
}

} // namespace

LineChart trackLevelChart(const experiments::ReplayedTrack& t) {
  const experiments::TrackSummary& s = t.summary;
  LineChart chart;
  chart.title = fmt::format("Session {}, track {} ({}): {}", t.session, s.id,
                            s.quest ? "QUEST" : "staircase", s.stopRule);
  chart.xTitle = "trial of the track";
  chart.yTitle = s.parameter;
  const auto n = t.levels.size();
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = static_cast<double>(i + 1);
  }
  const double xEnd = n > 1 ? static_cast<double>(n) : 2.0;
  // The band first, so the levels are drawn over it.
  if (const auto interval = intervalOf(s)) {
    chart.series.push_back({interval->name,
                            {1.0, xEnd},
                            {interval->low, interval->low},
                            SeriesStyle::Band,
                            {interval->high, interval->high},
                            kEstimateColor});
    chart.series.push_back({fmt::format("estimate {:.4g}", interval->estimate),
                            {1.0, xEnd},
                            {interval->estimate, interval->estimate},
                            SeriesStyle::Line,
                            {},
                            kEstimateColor,
                            true});
  }
  chart.series.push_back({"level", x, t.levels, SeriesStyle::Line, {}, kLevelColor});
  LineSeries correct{"correct", {}, {}, SeriesStyle::Dots, {}, kCorrectColor};
  LineSeries wrong{"wrong", {}, {}, SeriesStyle::Dots, {}, kWrongColor};
  LineSeries reversals{"reversal", {}, {}, SeriesStyle::Rings, {}, "#000000"};
  for (std::size_t i = 0; i < n; ++i) {
    LineSeries& answer = t.correct[i] ? correct : wrong;
    answer.x.push_back(x[i]);
    answer.y.push_back(t.levels[i]);
    if (t.reversal[i]) {
      reversals.x.push_back(x[i]);
      reversals.y.push_back(t.levels[i]);
    }
  }
  chart.series.push_back(std::move(correct));
  chart.series.push_back(std::move(wrong));
  if (s.staircase) {
    chart.series.push_back(std::move(reversals));
  }
  return chart;
}

LineChart questPosteriorChart(const experiments::ReplayedTrack& t) {
  const experiments::TrackSummary& s = t.summary;
  LineChart chart;
  chart.title = fmt::format("Session {}, track {}: QUEST posterior after {} trials", t.session,
                            s.id, s.trials);
  chart.xTitle = fmt::format("log10 {}", s.parameter);
  chart.yTitle = "posterior probability per grid point";
  if (!s.quest) {
    return chart;
  }
  const double top =
      t.posterior.empty() ? 1.0 : *std::max_element(t.posterior.begin(), t.posterior.end());
  const experiments::QuestEstimate& q = *s.quest;
  chart.series.push_back({"95% credible interval",
                          {q.lowLog10, q.highLog10},
                          {0.0, 0.0},
                          SeriesStyle::Band,
                          {top, top},
                          kEstimateColor});
  chart.series.push_back({fmt::format("mean {:.4g}", q.meanLog10),
                          {q.meanLog10, q.meanLog10},
                          {0.0, top},
                          SeriesStyle::Line,
                          {},
                          kEstimateColor,
                          true});
  // Only where the posterior is more than 1e-4 of its peak: the grid spans the prior's whole
  // range, on which a final posterior is a narrow spike.
  LineSeries posterior{"posterior", {}, {}, SeriesStyle::Line, {}, "#000000"};
  for (std::size_t i = 0; i < t.gridLog10.size() && i < t.posterior.size(); ++i) {
    const bool inInterval = t.gridLog10[i] >= q.lowLog10 && t.gridLog10[i] <= q.highLog10;
    if (t.posterior[i] > 1e-4 * top || inInterval) {
      posterior.x.push_back(t.gridLog10[i]);
      posterior.y.push_back(t.posterior[i]);
    }
  }
  chart.series.push_back(std::move(posterior));
  return chart;
}

std::vector<std::string> trackChartStems(const std::vector<experiments::ReplayedTrack>& tracks) {
  std::vector<std::string> stems;
  std::map<std::string, int> seen;
  for (const experiments::ReplayedTrack& t : tracks) {
    const std::string base = fileSafe(t.session) + "_" + fileSafe(t.summary.id);
    const int count = ++seen[base];
    stems.push_back(count == 1 ? base : fmt::format("{}_{}", base, count));
  }
  return stems;
}

} // namespace depthcue::app
