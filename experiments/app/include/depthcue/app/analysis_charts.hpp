#pragma once

// The figures of `depthcue analyze --plot DIR` for the ANOVA and the psychometric fits:
//   condition means: each cell's mean over its units with a 95 % t interval of those units'
//     values (descriptive, not the model's), one line per level of the trace factor across
//     the levels of the x factor, and for a within x factor every subject's own line behind;
//   psychometric curves: each group's proportion correct per level as dots whose area grows
//     with the trials there, the fitted function, and the threshold with its bootstrap
//     interval where there is one.

#include "depthcue/app/line_chart.hpp"
#include "depthcue/reports/factorial_anova.hpp"
#include "depthcue/reports/psychometric_fits.hpp"

namespace depthcue::app {

// x: the first within factor, or the first between factor without any; trace: the first
// between factor, or the second within factor (none: one line). Other factors are averaged
// over (each unit's mean of its cells).
LineChart conditionMeansChart(const reports::FactorialReport& report);

LineChart psychometricCurvesChart(const reports::FitReport& report);

} // namespace depthcue::app
