#include "depthcue/reports/focus_stack.hpp"

#include <cmath>
#include <fmt/format.h>

namespace depthcue::reports {

namespace {

using analysis::FocusStackAnalysis;
using analysis::MeasureFocus;

std::string peakFitName(analysis::PeakFit fit) {
  return fit == analysis::PeakFit::Gaussian ? "gaussian" : "parabola";
}

std::optional<double> finiteOrNone(double x) {
  return std::isnan(x) ? std::nullopt : std::optional<double>(x);
}

// "slope -0.92 [-1.10, -0.74], t(7) = -12.3, p = 3.2e-06" or the reason there is none.
std::string slopeLine(const MeasureFocus& measure) {
  const std::string leftOut = measure.peaksAtStackEnd == 0
                                  ? std::string()
                                  : fmt::format(" ({} at the stack's end left out)",
                                                counted(measure.peaksAtStackEnd, "peak"));
  if (!measure.peakOnDepth) {
    return "no regression (fewer than 3 peaks inside the stack, or a single depth)" + leftOut;
  }
  const analysis::LinearFit& f = *measure.peakOnDepth;
  return fmt::format("slope {} [{}, {}] mm/mm, t({}) = {}, p = {}, R^2 = {}{}", human(f.slope, 4),
                     human(f.slopeCiLow, 4), human(f.slopeCiHigh, 4), human(f.df), human(f.t, 4),
                     humanP(f.p), human(finiteOrNone(f.rSquared), 3), leftOut);
}

Rows squareRows(const FocusStackReport& r, const MeasureFocus& measure) {
  Rows rows{
      {"square", "depth_mm", "peak_focus_mm", "ci_low_mm", "ci_high_mm", "at_stack_end", "pixels"}};
  for (const auto& s : measure.squares) {
    const auto& outline = r.squares[s.square];
    rows.push_back({outline.label, human(outline.depthMm), human(s.peakFocusMm, 5),
                    human(finiteOrNone(s.ciLowMm), 5), human(finiteOrNone(s.ciHighMm), 5),
                    s.peakAtStackEnd ? "yes" : "no", std::to_string(s.pixels)});
  }
  return rows;
}

std::string renderText(const FocusStackReport& r, bool markdown) {
  const auto table = [&](const Rows& rows) {
    return markdown ? markdownTable(rows) : textTable(rows);
  };
  std::string out = fmt::format("{}focus stack of {}: {}, {} squares, camera at ({}, {}, {}) mm\n",
                                markdown ? "## " : "", r.session, counted(r.photos.size(), "photo"),
                                r.squares.size(), human(r.cameraMm[0]), human(r.cameraMm[1]),
                                human(r.cameraMm[2]));
  out += fmt::format("{} edges, band {} mm, tiles {} mm, peak by {} fit, {} bootstrap samples "
                     "(seed {}), {}% intervals\n\n",
                     analysis::edgeSelectionName(r.options.edges), human(r.options.bandMm),
                     human(r.options.tileMm), peakFitName(r.options.peakFit),
                     r.options.bootstrapSamples, r.options.bootstrapSeed,
                     human(100.0 * r.options.confidence));
  Rows photos{{"photo", "focus_mm", "focus_from"}};
  for (const std::size_t i : r.analysis.photoOrder) {
    photos.push_back({r.photos[i].file, human(r.photos[i].focusMm), r.photos[i].focusSource});
  }
  out += table(photos) + "\n";
  for (const auto& measure : r.analysis.measures) {
    out += fmt::format("{}{}\n", markdown ? "### " : "",
                       analysis::sharpnessMeasureName(measure.measure));
    out += table(squareRows(r, measure));
    out += fmt::format("{}peak focus on depth: {}\n\n", markdown ? "\n" : "", slopeLine(measure));
  }
  out += "A display that gives an accommodation cue has peak focus falling with depth (slope\n"
         "near -1: nearer squares focus nearer); a flat image has slope 0.\n";
  return out;
}

std::string renderCsv(const FocusStackReport& r) {
  // Long format, one section column: a row per square and measure with its curve's peak,
  // one per square, measure and photo with the normalised sharpness, one per measure with
  // the slope.
  std::string out = "section,measure,square,depth_mm,focus_mm,value,ci_low,ci_high,at_stack_end\n";
  for (const auto& measure : r.analysis.measures) {
    const std::string name(analysis::sharpnessMeasureName(measure.measure));
    for (const auto& s : measure.squares) {
      const auto& outline = r.squares[s.square];
      out += fmt::format("peak,{},{},{},{},{},{},{},{}\n", name, outline.label,
                         exactCsv(outline.depthMm), exactCsv(s.peakFocusMm),
                         exactCsv(s.peakFocusMm), exactCsv(finiteOrNone(s.ciLowMm)),
                         exactCsv(finiteOrNone(s.ciHighMm)), s.peakAtStackEnd ? 1 : 0);
      for (std::size_t p = 0; p < s.normalisedCurve.size(); ++p) {
        out += fmt::format("sharpness,{},{},{},{},{},,,\n", name, outline.label,
                           exactCsv(outline.depthMm), exactCsv(r.analysis.focusMm[p]),
                           exactCsv(s.normalisedCurve[p]));
      }
    }
    if (measure.peakOnDepth) {
      const auto& f = *measure.peakOnDepth;
      out += fmt::format("slope,{},,,,{},{},{},\n", name, exactCsv(f.slope), exactCsv(f.slopeCiLow),
                         exactCsv(f.slopeCiHigh));
      out += fmt::format("slope_p,{},,,,{},,,\n", name, exactCsv(f.p));
    }
  }
  return out;
}

} // namespace

Json toJson(const FocusStackReport& r) {
  Json photos = Json::array();
  for (const auto& p : r.photos) {
    photos.push_back({{"file", p.file}, {"focus_mm", p.focusMm}, {"focus_from", p.focusSource}});
  }
  Json measures = Json::array();
  for (const auto& measure : r.analysis.measures) {
    Json squares = Json::array();
    for (const auto& s : measure.squares) {
      const auto& outline = r.squares[s.square];
      squares.push_back({{"square", outline.label},
                         {"depth_mm", outline.depthMm},
                         {"peak_focus_mm", s.peakFocusMm},
                         {"ci_mm", Json::array({orNull(finiteOrNone(s.ciLowMm)),
                                                orNull(finiteOrNone(s.ciHighMm))})},
                         {"at_stack_end", s.peakAtStackEnd},
                         {"pixels", s.pixels},
                         {"tiles", s.tiles},
                         {"normalised_sharpness", s.normalisedCurve}});
    }
    Json slope = nullptr;
    if (measure.peakOnDepth) {
      const auto& f = *measure.peakOnDepth;
      slope = {{"slope", f.slope},
               {"ci", Json::array({f.slopeCiLow, f.slopeCiHigh})},
               {"se", f.slopeSe},
               {"t", f.t},
               {"df", f.df},
               {"p", f.p},
               {"intercept", f.intercept},
               {"r_squared", orNull(finiteOrNone(f.rSquared))}};
    }
    measures.push_back({{"measure", analysis::sharpnessMeasureName(measure.measure)},
                        {"squares", squares},
                        {"peak_on_depth", slope},
                        {"peaks_at_stack_end", measure.peaksAtStackEnd}});
  }
  return Json{{"analysis", "focus-stack"},
              {"session", r.session},
              {"camera_mm", r.cameraMm},
              {"edges", analysis::edgeSelectionName(r.options.edges)},
              {"band_mm", r.options.bandMm},
              {"tile_mm", r.options.tileMm},
              {"peak_fit", peakFitName(r.options.peakFit)},
              {"bootstrap_samples", r.options.bootstrapSamples},
              {"bootstrap_seed", r.options.bootstrapSeed},
              {"confidence", r.options.confidence},
              {"focus_mm", r.analysis.focusMm},
              {"photos", photos},
              {"measures", measures}};
}

std::string render(const FocusStackReport& report, Format format) {
  switch (format) {
  case Format::Text:
    return renderText(report, false);
  case Format::Markdown:
    return renderText(report, true);
  case Format::Csv:
    return renderCsv(report);
  case Format::Json:
    return jsonText(toJson(report), {"photos", "measures"});
  }
  return {};
}

} // namespace depthcue::reports
