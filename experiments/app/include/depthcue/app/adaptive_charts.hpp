#pragma once

// The figures of `depthcue analyze --adaptive --plot DIR`: per replayed track, its level per
// trial with correct and wrong answers marked, reversals ringed and the final estimate with
// its interval as a band; for QUEST also the posterior after the last trial.

#include "depthcue/app/line_chart.hpp"
#include "depthcue/experiments/adaptive_report.hpp"

#include <string>
#include <vector>

namespace depthcue::app {

LineChart trackLevelChart(const experiments::ReplayedTrack& track);
// QUEST tracks only: the posterior over log10 threshold, its mean and 95 % credible interval.
LineChart questPosteriorChart(const experiments::ReplayedTrack& track);

// A file stem per track, "<session>_<track>" with characters outside [A-Za-z0-9._-] made '_'
// and "_2", "_3", ... appended where two tracks would share one; in report order.
std::vector<std::string> trackChartStems(const std::vector<experiments::ReplayedTrack>& tracks);

} // namespace depthcue::app
