// `depthcue display accommodation`: at which camera aperture and square depth does a display's
// accommodation cue become measurable in photographs?

#include "accommodation_command.hpp"

#include "display_rendering.hpp"
#include "focus_layout.hpp"

#include "depthcue/analysis/focus_stack.hpp"
#include "depthcue/app/front_ends.hpp"
#include "depthcue/app/line_chart.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/renderer/thin_lens_camera.hpp"
#include "depthcue/reports/format.hpp"
#include "depthcue/stimuli/focus_squares.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <ostream>

namespace depthcue::app {

const char* const kDisplayAccommodationUsage =
    "usage: depthcue display accommodation FILE [--camera X,Y,Z]\n"
    "                                      [--apertures-mm A1,A2,...] [--depths-mm D1,D2,...]\n"
    "                                      [--repeats R] [--noise-sd S] [--seed N]\n"
    "                                      [--edges vertical|horizontal|all]\n"
    "                                      [--measure tenengrad|laplacian_variance|\n"
    "                                                 normalised_brenner]\n"
    "                                      [--max-samples K] [--width W] [--height H]\n"
    "                                      [--plot DIR] [--format text|csv]\n\n"
    "The accommodation question as a grid: for each depth D (default 30, 60, 120 mm) the\n"
    "focus-squares scene with its squares at -D, 0 and +D (20 mm markers), photographed through\n"
    "display FILE by the thin-lens camera of 'display photograph' at each aperture A (default\n"
    "4, 8, 16, 25, 40, 60, 90 mm; K = (A / 3.5 mm)^2 aperture samples, at least 16 and at most\n"
    "--max-samples, default 256) at 13 focus settings from Z - 1.5 D to Z + 1.5 D. Each stack is\n"
    "exposed R times (default 5) with Gaussian sensor noise of S (default 0.01 of full scale)\n"
    "and 8-bit quantisation, and measured as 'analyze focus-stack' does (default: vertical\n"
    "edges, Tenengrad). Per depth and aperture: the slope of peak focus on depth over the\n"
    "repeats (mean, SD); significant: every repeat's 95% interval of the slope lies below 0;\n"
    "measurable: significant with a mean slope of -0.5 or steeper (the peaks follow depth at\n"
    "least halfway; a display that reconstructs depth exactly gives -1, a flat picture 0).\n"
    "--plot DIR draws the slope against the aperture per depth.\n";

namespace {

struct StudyCell {
  double depthMm = 0.0;
  double apertureMm = 0.0;
  int samples = 0;
  std::vector<analysis::LinearFit> repeats; // of the chosen measure
  double meanSlope = 0.0;
  double sdSlope = 0.0;
  bool significant = false; // every repeat's 95% interval of the slope lies below 0
  bool measurable = false;  // significant, and the peaks follow depth at least halfway
};

// A slope significantly below 0 can still be far too small to see: -0.02 moves the peak by
// 1 mm over 50 mm of depth. Half the slope of a display that reconstructs depth exactly is
// the line between "the squares come into focus at their depths" and "they barely move".
constexpr double kHalfwaySlope = -0.5;

LineChart slopeChart(const std::vector<StudyCell>& cells, std::string_view measure,
                     std::string_view edges) {
  LineChart chart;
  chart.title = fmt::format("Slope of peak focus on depth ({}, {} edges)", measure, edges);
  chart.xTitle = "camera aperture (mm)";
  chart.yTitle = "slope (mm of focus per mm of depth)";
  chart.yFromZero = false;
  std::vector<double> depths;
  double widest = 0.0;
  for (const auto& c : cells) {
    if (std::find(depths.begin(), depths.end(), c.depthMm) == depths.end()) {
      depths.push_back(c.depthMm);
    }
    widest = std::max(widest, c.apertureMm);
  }
  for (std::size_t d = 0; d < depths.size(); ++d) {
    LineSeries line;
    line.name = fmt::format("squares at z = ±{:g} mm", depths[d]);
    line.color = kSeriesColours[d % kSeriesColours.size()];
    LineSeries bars;
    bars.name = line.name + " (+-2 SD)";
    bars.style = SeriesStyle::ErrorBars;
    bars.color = line.color;
    bars.inLegend = false;
    for (const auto& c : cells) {
      if (c.depthMm == depths[d]) {
        line.x.push_back(c.apertureMm);
        line.y.push_back(c.meanSlope);
        bars.x.push_back(c.apertureMm);
        bars.y.push_back(c.meanSlope - 2.0 * c.sdSlope);
        bars.yHigh.push_back(c.meanSlope + 2.0 * c.sdSlope);
      }
    }
    chart.series.push_back(std::move(line));
    chart.series.push_back(std::move(bars));
  }
  LineSeries ideal;
  ideal.name = "a display that reconstructs depth exactly (-1)";
  ideal.emphasised = true;
  ideal.color = "#000000";
  ideal.x = {0.0, widest};
  ideal.y = {-1.0, -1.0};
  chart.series.push_back(std::move(ideal));
  LineSeries flat;
  flat.name = "a flat picture (0)";
  flat.emphasised = true;
  flat.color = "#999999";
  flat.x = {0.0, widest};
  flat.y = {0.0, 0.0};
  chart.series.push_back(std::move(flat));
  return chart;
}

} // namespace

int runDisplayAccommodation(Args& args, Streams& io) {
  const std::string file = args.positional("display FILE");
  const std::optional<glm::dvec3> cameraOption =
      optionalVec3(args, "camera", "X,Y,Z (numbers in mm)");
  // Increasing, so the first measurable aperture is the smallest.
  std::vector<double> apertures = positiveNumberList(
      args, "apertures-mm", args.option("apertures-mm").value_or("4,8,16,25,40,60,90"),
      "a number of mm > 0");
  std::sort(apertures.begin(), apertures.end());
  const std::vector<double> depths = positiveNumberList(
      args, "depths-mm", args.option("depths-mm").value_or("30,60,120"), "a number of mm > 0");
  const long long repeats = args.integer("repeats").value_or(5);
  const double noiseSd = args.number("noise-sd").value_or(0.01);
  const long long seed = args.integer("seed").value_or(1);
  const analysis::EdgeSelection edges = edgesOption(args, analysis::EdgeSelection::Vertical);
  const std::string measureName = args.option("measure").value_or("tenengrad");
  const long long maxSamples = args.integer("max-samples").value_or(kDefaultMaxSamples);
  renderer::SimulatorOptions grid;
  grid.widthPx = static_cast<int>(args.integer("width").value_or(grid.widthPx));
  grid.heightPx = static_cast<int>(args.integer("height").value_or(grid.heightPx));
  const auto plotDir = args.option("plot");
  const std::string format = args.option("format").value_or("text");
  args.finish();
  if (repeats < 2 || repeats > 1000) {
    args.fail(fmt::format("--repeats {}: must be between 2 and 1000", repeats));
  }
  if (!(noiseSd >= 0.0) || !std::isfinite(noiseSd)) {
    args.fail(fmt::format("--noise-sd {}: must be >= 0", noiseSd));
  }
  if (seed < 0) {
    args.fail(fmt::format("--seed {}: must be >= 0", seed));
  }
  analysis::FocusStackOptions options;
  options.bootstrapSamples = 0; // the repeats are the uncertainty here
  options.edges = edges;
  std::size_t measureIndex = analysis::kSharpnessMeasures.size();
  for (std::size_t m = 0; m < analysis::kSharpnessMeasures.size(); ++m) {
    if (analysis::sharpnessMeasureName(analysis::kSharpnessMeasures[m]) == measureName) {
      measureIndex = m;
    }
  }
  if (measureIndex == analysis::kSharpnessMeasures.size()) {
    args.fail(fmt::format("--measure {}: expected tenengrad, laplacian_variance or "
                          "normalised_brenner",
                          quotedText(measureName)));
  }
  if (maxSamples < 16 || maxSamples > 4096) {
    args.fail(fmt::format("--max-samples {}: must be between 16 and 4096", maxSamples));
  }
  if (grid.widthPx < 16 || grid.widthPx > 8192 || grid.heightPx < 16 || grid.heightPx > 8192) {
    args.fail("--width and --height must be between 16 and 8192 pixels");
  }
  if (format != "text" && format != "csv") {
    args.fail(fmt::format("--format {}: expected text or csv", quotedText(format)));
  }
  if (plotDir && frontEnds().writeChart == nullptr) {
    args.fail(builtWithoutGui("--plot"));
  }
  const protocols::DisplayDescription display = protocols::loadDisplay(file);
  const glm::dvec3 camera = cameraOption.value_or(designViewerOf(display));
  if (!(camera.z > 0.0)) {
    args.fail(fmt::format("--camera: z = {} mm is not in front of the screen (z > 0)", camera.z));
  }
  for (const double d : depths) {
    if (!(1.5 * d < camera.z)) {
      args.fail(fmt::format("--depths-mm {:g}: the nearest focus setting, {:g} mm, must be in "
                            "front of the camera; the camera is {:g} mm from the screen",
                            d, camera.z - 1.5 * d, camera.z));
    }
  }

  // Every depth's layout is checked before anything is rendered: one bad depth must not
  // discard the grid's other cells at the end.
  for (const double d : depths) {
    stimuli::FocusSquaresParams params;
    params.depthsMm = {-d, 0.0, d};
    params.markerSizeMm = 20.0;
    analysis::FocusStackInput input;
    try {
      placeLayout(squareLayoutOf(stimuli::makeFocusSquares(params), "the focus-squares scene"),
                  camera, input);
    } catch (const InputError& e) {
      args.fail(fmt::format("--depths-mm {:g}: {}", d, e.what()));
    }
  }
  renderer::GlContext context;
  std::vector<StudyCell> cells;
  for (std::size_t di = 0; di < depths.size(); ++di) {
    stimuli::FocusSquaresParams params;
    params.depthsMm = {-depths[di], 0.0, depths[di]};
    params.markerSizeMm = 20.0;
    const stimuli::Scene scene = stimuli::makeFocusSquares(params);
    const SquareLayout layout = squareLayoutOf(scene, "the focus-squares scene");
    const auto source = renderer::screenViewSource(display, scene, grid);
    std::vector<double> focus;
    for (int k = 0; k <= 12; ++k) {
      focus.push_back(camera.z - 1.5 * depths[di] + 0.25 * depths[di] * k);
    }
    for (std::size_t ai = 0; ai < apertures.size(); ++ai) {
      StudyCell cell;
      cell.depthMm = depths[di];
      cell.apertureMm = apertures[ai];
      cell.samples = apertureSamplesFor(apertures[ai], static_cast<int>(maxSamples));
      const auto eyes = renderer::apertureSamples(camera, apertures[ai], cell.samples);
      const std::vector<renderer::ImageF> photos =
          renderer::shiftAndAddPhotographs(*source, eyes, camera, focus);
      for (long long r = 0; r < repeats; ++r) {
        analysis::FocusStackInput input;
        placeLayout(layout, camera, input);
        for (std::size_t k = 0; k < focus.size(); ++k) {
          // Each exposure's noise from its own stream: depth, aperture, repeat and photo.
          const std::uint64_t stream =
              ((di * apertures.size() + ai) * static_cast<std::uint64_t>(repeats) +
               static_cast<std::uint64_t>(r)) *
                  focus.size() +
              k;
          input.photos.push_back(greyOf(exposed(
              photos[k], noiseSd, deriveStreamSeed(static_cast<std::uint64_t>(seed), stream))));
          input.focusMm.push_back(focus[k]);
        }
        const analysis::FocusStackAnalysis analysis = analysis::analyzeFocusStack(input, options);
        cell.repeats.push_back(*analysis.measures[measureIndex].peakOnDepth);
      }
      double sum = 0.0;
      cell.significant = true;
      for (const auto& fit : cell.repeats) {
        sum += fit.slope;
        cell.significant = cell.significant && fit.slopeCiHigh < 0.0;
      }
      cell.meanSlope = sum / static_cast<double>(cell.repeats.size());
      cell.measurable = cell.significant && cell.meanSlope <= kHalfwaySlope;
      double squares = 0.0;
      for (const auto& fit : cell.repeats) {
        squares += (fit.slope - cell.meanSlope) * (fit.slope - cell.meanSlope);
      }
      cell.sdSlope = std::sqrt(squares / static_cast<double>(cell.repeats.size() - 1));
      cells.push_back(std::move(cell));
    }
  }

  if (format == "csv") {
    io.out << "depth_mm,aperture_mm,samples,repeat,slope,ci_low,ci_high,significant,measurable\n";
    for (const auto& c : cells) {
      for (std::size_t r = 0; r < c.repeats.size(); ++r) {
        io.out << fmt::format("{},{},{},{},{},{},{},{},{}\n", reports::exactCsv(c.depthMm),
                              reports::exactCsv(c.apertureMm), c.samples, r + 1,
                              reports::exactCsv(c.repeats[r].slope),
                              reports::exactCsv(c.repeats[r].slopeCiLow),
                              reports::exactCsv(c.repeats[r].slopeCiHigh), c.significant ? 1 : 0,
                              c.measurable ? 1 : 0);
      }
    }
  } else {
    io.out << fmt::format(
        "accommodation cue of {}: camera at ({:g}, {:g}, {:g}) mm, {} edges, {}, sensor noise "
        "sd {:g}, {} repeats, 13 focus settings over +-1.5 depth\n\n",
        display.name(), camera.x, camera.y, camera.z, analysis::edgeSelectionName(edges),
        measureName, noiseSd, repeats);
    reports::Rows rows{{"depth_mm", "aperture_mm", "samples", "spacing_mm", "slope_mean",
                        "slope_sd", "ci_high_max", "significant", "measurable"}};
    for (const auto& c : cells) {
      double ciHighMax = -1e300;
      for (const auto& fit : c.repeats) {
        ciHighMax = std::max(ciHighMax, fit.slopeCiHigh);
      }
      // The mean distance between aperture samples: the disc's area shared out.
      const double spacing = c.apertureMm * std::sqrt(M_PI / 4.0 / c.samples);
      rows.push_back({reports::human(c.depthMm), reports::human(c.apertureMm),
                      std::to_string(c.samples), reports::human(spacing, 2),
                      reports::human(c.meanSlope, 3), reports::human(c.sdSlope, 2),
                      reports::human(ciHighMax, 3), c.significant ? "yes" : "no",
                      c.measurable ? "yes" : "no"});
    }
    io.out << reports::textTable(rows) << "\n";
    for (const double d : depths) {
      std::string smallest = "none up to the widest aperture";
      for (const auto& c : cells) {
        if (c.depthMm == d && c.measurable) {
          smallest = fmt::format("{:g} mm", c.apertureMm);
          break;
        }
      }
      io.out << fmt::format("squares at +-{:g} mm: smallest aperture with a measurable cue: {}\n",
                            d, smallest);
    }
  }
  if (plotDir) {
    for (const auto& path :
         frontEnds().writeChart(slopeChart(cells, measureName, analysis::edgeSelectionName(edges)),
                                *plotDir, "accommodation_slope", 900, 600)) {
      io.err << fmt::format("wrote {}\n", path.string());
    }
  }
  return 0;
}

} // namespace depthcue::app
