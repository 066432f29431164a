#include "focus_stack_command.hpp"

#include "command_prefix.hpp"
#include "display_rendering.hpp"
#include "focus_layout.hpp"
#include "photo_files.hpp"

#include "depthcue/analysis/focus_stack.hpp"
#include "depthcue/app/front_ends.hpp"
#include "depthcue/app/line_chart.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/experiments/session_runner.hpp"
#include "depthcue/experiments/session_setup.hpp"
#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/renderer/image.hpp"
#include "depthcue/renderer/thin_lens_camera.hpp"
#include "depthcue/reports/focus_stack.hpp"
#include "depthcue/results/provenance.hpp"
#include "depthcue/results/result_schema.hpp"
#include "depthcue/results/session_writer.hpp"
#include "depthcue/results/trial_record.hpp"
#include "depthcue/stimuli/digest.hpp"
#include "depthcue/stimuli/scene_json.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <ostream>

namespace depthcue::app {

namespace fs = std::filesystem;

const char* const kDisplayPhotographUsage =
    "usage: depthcue display photograph FILE --scene SCENE.json --aperture-mm A --focus-mm F\n"
    "                                   --out FILE.png [--camera X,Y,Z] [--samples K]\n"
    "                                   [--width W] [--height H]\n\n"
    "A thin-lens camera centred at (X,Y,Z) mm (default: the display's design viewer) looking\n"
    "at display FILE, aperture diameter A mm, focused at F mm (the plane z = Z - F): the mean,\n"
    "over K points of the aperture disc (default 16), of what the viewer simulator shows each\n"
    "point, reprojected through the focal plane. Its pixels are the screen plane seen from the\n"
    "aperture centre (a light field at W x H, default 1000 x 800; a monitor at its own\n"
    "resolution). A point the display reconstructs at depth z is sharp only when focused at\n"
    "it; a 2D monitor is sharp at the screen; a stereo monitor shows both eye images.\n";

const char* const kDisplayFocusStackUsage =
    "usage: depthcue display focus-stack PROTOCOL.xml --aperture-mm A --focus-mm F1,F2,...\n"
    "                                    --out DIR [--display FILE] [--camera X,Y,Z]\n"
    "                                    [--samples K] [--noise-sd S] [--seed N]\n"
    "                                    [--width W] [--height H]\n\n"
    "Photographs the focus-squares scene of PROTOCOL (on its display, or --display) with the\n"
    "camera of 'display photograph' at every focus setting F (mm) and writes what a session\n"
    "at a real camera would: DIR/photos/trial_NNN_<F>mm.png and the session DIR/focus_stack.csv\n"
    "with its sidecar (the focus setting in 'response'), so 'depthcue analyze focus-stack\n"
    "DIR/focus_stack.csv --photos DIR/photos' runs on it unchanged. --noise-sd adds Gaussian\n"
    "sensor noise of S (on the 0..1 scale) to each channel before the 8-bit quantisation,\n"
    "seeded by N (default 1) and the photo's index.\n";

const char* const kAnalyzeFocusStackUsage =
    "usage: depthcue analyze focus-stack SESSION.csv --photos DIR [--protocol FILE]\n"
    "                        [--display FILE] [--scene SCENE.json] [--camera X,Y,Z]\n"
    "                        [--edges all|vertical|horizontal] [--band-mm B] [--tile-mm T]\n"
    "                        [--peak-fit gaussian|parabola]\n"
    "                        [--bootstrap N] [--seed S] [--confidence C] [--plot DIR]\n"
    "                        [--format text|json|csv|markdown]\n\n"
    "Does the display give an accommodation cue? For each row of a focus-squares session, the\n"
    "photo DIR/trial_NNN*.png|jpg|jpeg|tif|tiff (NNN: the row's trial, three digits) taken at\n"
    "the focus distance in its 'response' (a number in mm, or with mm, cm or m). The four\n"
    "corner markers locate each photo (a homography to the screen plane); each square's\n"
    "band of +-B mm around its outline (default 4, corners left out) as seen from the camera\n"
    "(default: the display's design viewer) is measured by the variance of the Laplacian,\n"
    "Tenengrad and the normalised Brenner gradient. Per square: the focus of peak sharpness\n"
    "(a Gaussian or parabola through the top three photos) with a bootstrap interval over\n"
    "tiles of T mm (default 8; N = 1000 samples, seed 1); then the regression of peak focus\n"
    "on the square's depth: slope near -1 where the display reconstructs depth, 0 for a flat\n"
    "image. The scene comes from --scene, or from the session's protocol (--protocol, or the\n"
    "path its sidecar records) on its display (--display, or the sidecar's). --plot DIR draws\n"
    "the sharpness curves and peak focus against depth (PNG and SVG). --edges vertical\n"
    "measures only the squares' vertical edges: a light field with horizontal parallax only\n"
    "puts horizontal edges at the screen for every eye height, so they peak at the screen\n"
    "whatever the depth. A photo's EXIF SubjectDistance wins over the row's value (a note on\n"
    "stderr where they differ by more than 2%). A session whose sidecar is not 'complete' is\n"
    "analysed with a note saying so.\n";

namespace {

constexpr int kChartWidthPx = 900;
constexpr int kChartHeightPx = 600;

struct CameraOptions {
  std::optional<glm::dvec3> centreMm;
  double apertureMm = 0.0;
  int samples = 0; // set from the aperture (apertureSamplesFor) unless --samples gives it
  renderer::SimulatorOptions grid;
};

CameraOptions cameraOptions(Args& args) {
  CameraOptions camera;
  camera.centreMm = optionalVec3(args, "camera", "X,Y,Z (numbers in mm)");
  const auto aperture = args.number("aperture-mm");
  if (!aperture) {
    args.fail("--aperture-mm A is required (the lens's aperture diameter)");
  }
  camera.apertureMm = *aperture;
  camera.samples = static_cast<int>(
      args.integer("samples").value_or(apertureSamplesFor(*aperture, kDefaultMaxSamples)));
  if (auto w = args.integer("width")) {
    camera.grid.widthPx = static_cast<int>(*w);
  }
  if (auto h = args.integer("height")) {
    camera.grid.heightPx = static_cast<int>(*h);
  }
  return camera;
}

void checkCamera(const Args& args, const CameraOptions& camera) {
  if (!(camera.apertureMm >= 0.0) || !std::isfinite(camera.apertureMm)) {
    args.fail(fmt::format("--aperture-mm {}: must be >= 0", camera.apertureMm));
  }
  if (camera.samples < 1 || camera.samples > 4096) {
    args.fail(fmt::format("--samples {}: must be between 1 and 4096", camera.samples));
  }
  if (camera.grid.widthPx < 16 || camera.grid.widthPx > 4096 || camera.grid.heightPx < 16 ||
      camera.grid.heightPx > 4096) {
    args.fail("--width and --height must be between 16 and 4096 pixels");
  }
  if (camera.centreMm && !(camera.centreMm->z > 0.0)) {
    args.fail(fmt::format("--camera: z = {} mm is not in front of the screen (z > 0)",
                          camera.centreMm->z));
  }
}

void checkFocus(const Args& args, const glm::dvec3& centre, double focusMm) {
  if (!(focusMm > 0.0) || !(focusMm <= 100.0 * centre.z)) {
    args.fail(fmt::format("--focus-mm {:g}: must be > 0 and at most 100 times the camera's "
                          "distance ({:g} mm)",
                          focusMm, 100.0 * centre.z));
  }
}

std::string focusLabel(double focusMm) {
  return fmt::format("{:g}mm", focusMm);
}

} // namespace

int runDisplayPhotograph(Args& args, Streams& io) {
  const std::string file = args.positional("display FILE");
  const auto scenePath = args.option("scene");
  if (!scenePath) {
    args.fail("--scene FILE.json is required");
  }
  CameraOptions camera = cameraOptions(args);
  const auto focus = args.number("focus-mm");
  if (!focus) {
    args.fail("--focus-mm F is required (the focus distance)");
  }
  const auto out = args.option("out");
  if (!out) {
    args.fail("--out FILE.png is required");
  }
  args.finish();
  checkCamera(args, camera);
  const protocols::DisplayDescription display = protocols::loadDisplay(file);
  const glm::dvec3 centre = camera.centreMm.value_or(designViewerOf(display));
  checkFocus(args, centre, *focus);
  const stimuli::LoadedScene loaded = stimuli::readSceneJson(*scenePath);
  const auto eyes = renderer::apertureSamples(centre, camera.apertureMm, camera.samples);
  renderer::GlContext context;
  const auto source = renderer::screenViewSource(display, loaded.scene, camera.grid);
  const std::vector<renderer::ImageF> photo =
      renderer::shiftAndAddPhotographs(*source, eyes, centre, std::span<const double>(&*focus, 1));
  renderer::writePng(*out, exposed(photo.front(), 0.0, 1));
  io.out << fmt::format("wrote {} (camera at {}, {}, {} mm, aperture {} mm, focus {} mm, {} "
                        "samples)\n",
                        *out, centre.x, centre.y, centre.z, camera.apertureMm, *focus,
                        camera.samples);
  return 0;
}

int runDisplayFocusStack(Args& args, Streams& io) {
  const std::string protocolFile = args.positional("PROTOCOL.xml");
  const auto displayFile = args.option("display");
  CameraOptions camera = cameraOptions(args);
  const auto focusText = args.option("focus-mm");
  if (!focusText) {
    args.fail("--focus-mm F1,F2,... is required (the focus settings)");
  }
  const std::vector<double> focus =
      positiveNumberList(args, "focus-mm", *focusText, "a focus distance (a number of mm > 0)");
  const double noiseSd = args.number("noise-sd").value_or(0.0);
  const auto seed = args.integer("seed").value_or(1);
  const auto outText = args.option("out");
  if (!outText) {
    args.fail("--out DIR is required");
  }
  args.finish();
  checkCamera(args, camera);
  if (focus.size() < 3 || focus.size() > 100) {
    args.fail(fmt::format("--focus-mm: {} setting(s); a focus stack needs 3 to 100", focus.size()));
  }
  if (!(noiseSd >= 0.0) || !std::isfinite(noiseSd)) {
    args.fail(fmt::format("--noise-sd {}: must be >= 0", noiseSd));
  }
  if (seed < 0) {
    args.fail(fmt::format("--seed {}: must be >= 0", seed));
  }
  const protocols::Protocol protocol = experiments::loadProtocolOn(protocolFile, displayFile);
  const stimuli::Scene scene = focusSquaresScene(protocol);
  squareLayoutOf(scene, protocolFile); // refuse a scene the analysis could not measure
  const protocols::DisplayDescription& display = protocol.display();
  const glm::dvec3 centre = camera.centreMm.value_or(designViewerOf(display));
  for (const double f : focus) {
    checkFocus(args, centre, f);
  }

  for (std::size_t i = 0; i < focus.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (focus[i] == focus[j]) {
        args.fail(fmt::format("--focus-mm: {:g} mm is given twice", focus[i]));
      }
    }
  }
  // Refused before anything is rendered or written: a stack is never mixed with another.
  const fs::path out(*outText);
  const fs::path photos = out / "photos";
  const fs::path csv = out / "focus_stack.csv";
  for (const fs::path& existing : {csv, results::sidecarPath(csv)}) {
    if (fs::exists(existing)) {
      throw IoError(fmt::format("{}: already exists; a focus stack is never overwritten (choose "
                                "another --out)",
                                existing.string()));
    }
  }
  if (fs::exists(photos) && !fs::is_empty(photos)) {
    throw IoError(fmt::format("{}: already holds files; a focus stack is never mixed with "
                              "another (choose another --out)",
                              photos.string()));
  }

  // Every photo is made before the session file exists, so a failure leaves nothing behind.
  renderer::GlContext context;
  const auto started = std::chrono::steady_clock::now();
  const auto eyes = renderer::apertureSamples(centre, camera.apertureMm, camera.samples);
  const auto source = renderer::screenViewSource(display, scene, camera.grid);
  const std::vector<renderer::ImageF> shots =
      renderer::shiftAndAddPhotographs(*source, eyes, centre, focus);
  // The stack is rendered in one pass over the aperture: each row gets an equal share.
  const double renderMsPerPhoto =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
          .count() /
      static_cast<double>(focus.size());
  const std::string digest = stimuli::digestHex(stimuli::sceneDigest(scene));

  std::error_code ec;
  fs::create_directories(photos, ec);
  if (ec) {
    throw IoError(fmt::format("{}: cannot create directory: {}", photos.string(), ec.message()));
  }
  std::vector<std::string> factorNames;
  for (const auto& factor : protocol.factors()) {
    factorNames.push_back(factor.name);
  }
  const std::vector<std::string> header = results::resultHeader(factorNames);
  results::SessionWriter writer = results::SessionWriter::create(csv, header);

  results::Provenance provenance;
  provenance.session = "focus_stack";
  provenance.subject = "camera";
  provenance.resultsFile = csv.string();
  provenance.protocolPath = protocolFile;
  provenance.protocolSha256 = protocol.sha256();
  provenance.experiment = "focus-squares";
  provenance.displayPath = protocol.displayFile().string();
  provenance.displaySha256 = protocol.displaySha256();
  provenance.displayName = display.name();
  provenance.displayKind = std::string(protocols::displayKindName(display.kind()));
  provenance.glVendor = context.info().vendor;
  provenance.glRenderer = context.info().renderer;
  provenance.glVersion = context.info().version;
  provenance.clock = "virtual";
  provenance.sessionSeed = protocol.seed();
  provenance.observer = fmt::format(
      "simulated camera at ({:g}, {:g}, {:g}) mm, aperture {:g} mm, {} samples, noise sd {:g} "
      "(seed {})",
      centre.x, centre.y, centre.z, camera.apertureMm, camera.samples, noiseSd, seed);
  provenance.startedUtc = results::utcNow();
  provenance.status = "running";
  provenance.trialsPlanned = focus.size();
  results::writeProvenance(results::sidecarPath(csv), provenance);

  try {
    for (std::size_t i = 0; i < focus.size(); ++i) {
      const fs::path png = photos / fmt::format("trial_{:03d}_{}.png", i, focusLabel(focus[i]));
      renderer::writePng(
          png, exposed(shots[i], noiseSd, deriveStreamSeed(static_cast<std::uint64_t>(seed), i)));
      results::TrialRecord record;
      record.session = provenance.session;
      record.subject = provenance.subject;
      record.protocol = fs::path(protocolFile).filename().string();
      record.protocolSha256 = protocol.sha256();
      record.display = display.name();
      record.displayKind = provenance.displayKind;
      record.experiment = "focus-squares";
      record.block = 1;
      record.trial = i;
      record.trialSeed = std::to_string(deriveTrialSeed(protocol.seed(), i));
      record.stimulusDigest = digest;
      for (const auto& name : factorNames) {
        record.conditions.emplace_back(name, fmt::format("{:g} mm", focus[i]));
      }
      record.response = fmt::format("{:g} mm", focus[i]);
      record.renderMs = renderMsPerPhoto;
      record.startedUtc = results::utcNow();
      writer.append(record);
      io.out << fmt::format("wrote {} (focus {:g} mm)\n", png.string(), focus[i]);
      provenance.trialsCompleted = i + 1;
    }
  } catch (...) {
    // The rows written stay (each was synced); the sidecar says the stack is incomplete.
    provenance.status = "aborted";
    provenance.endedUtc = results::utcNow();
    results::writeProvenance(results::sidecarPath(csv), provenance);
    throw;
  }
  provenance.trialsCompleted = focus.size();
  provenance.status = "complete";
  provenance.endedUtc = results::utcNow();
  results::writeProvenance(results::sidecarPath(csv), provenance);
  io.out << fmt::format("wrote {} ({} photos; camera at {:g}, {:g}, {:g} mm, aperture {:g} mm)\n",
                        csv.string(), focus.size(), centre.x, centre.y, centre.z,
                        camera.apertureMm);
  return 0;
}

namespace {

analysis::PeakFit peakFitOption(Args& args) {
  const std::string text = args.option("peak-fit").value_or("gaussian");
  if (text == "gaussian") {
    return analysis::PeakFit::Gaussian;
  }
  if (text == "parabola") {
    return analysis::PeakFit::Parabola;
  }
  args.fail(fmt::format("--peak-fit {}: expected gaussian or parabola", quotedText(text)));
}

reports::Format formatOption(Args& args) {
  const std::string text = args.option("format").value_or("text");
  if (const auto format = reports::parseFormat(text)) {
    return *format;
  }
  args.fail(fmt::format("--format {}: expected text, json, csv or markdown", quotedText(text)));
}

LineChart sharpnessChart(const reports::FocusStackReport& report,
                         const analysis::MeasureFocus& measure) {
  LineChart chart;
  chart.title = fmt::format("Sharpness across the focus stack ({})",
                            analysis::sharpnessMeasureName(measure.measure));
  chart.xTitle = "focus distance (mm)";
  chart.yTitle = "sharpness / its maximum";
  chart.yLow = 0.0;
  chart.yHigh = 1.05;
  // One colour per depth, so the squares that share a depth read as one family of curves.
  std::vector<double> depths;
  for (const auto& outline : report.squares) {
    if (std::find(depths.begin(), depths.end(), outline.depthMm) == depths.end()) {
      depths.push_back(outline.depthMm);
    }
  }
  std::sort(depths.begin(), depths.end());
  for (const auto& s : measure.squares) {
    const auto& outline = report.squares[s.square];
    LineSeries line;
    line.name = fmt::format("{} (z {:g} mm)", outline.label, outline.depthMm);
    line.x = report.analysis.focusMm;
    line.y = s.normalisedCurve;
    const auto depthIndex = static_cast<std::size_t>(
        std::find(depths.begin(), depths.end(), outline.depthMm) - depths.begin());
    line.color = kSeriesColours[depthIndex % kSeriesColours.size()];
    chart.series.push_back(std::move(line));
  }
  return chart;
}

LineChart peakChart(const reports::FocusStackReport& report) {
  LineChart chart;
  chart.title = "Focus of peak sharpness against square depth";
  chart.xTitle = "square depth z (mm, + towards the camera)";
  chart.yTitle = "focus distance of peak sharpness (mm)";
  chart.yFromZero = false;
  double minDepth = report.squares.front().depthMm;
  double maxDepth = minDepth;
  for (const auto& s : report.squares) {
    minDepth = std::min(minDepth, s.depthMm);
    maxDepth = std::max(maxDepth, s.depthMm);
  }
  for (std::size_t m = 0; m < report.analysis.measures.size(); ++m) {
    const auto& measure = report.analysis.measures[m];
    const std::string name(analysis::sharpnessMeasureName(measure.measure));
    const std::string colour = kSeriesColours[m % kSeriesColours.size()];
    LineSeries dots;
    dots.name = name;
    dots.style = SeriesStyle::Dots;
    dots.color = colour;
    LineSeries bars;
    bars.name = name + " interval";
    bars.style = SeriesStyle::ErrorBars;
    bars.color = colour;
    bars.inLegend = false;
    for (const auto& s : measure.squares) {
      dots.x.push_back(report.squares[s.square].depthMm);
      dots.y.push_back(s.peakFocusMm);
      if (!std::isnan(s.ciLowMm)) {
        bars.x.push_back(report.squares[s.square].depthMm);
        bars.y.push_back(s.ciLowMm);
        bars.yHigh.push_back(s.ciHighMm);
      }
    }
    chart.series.push_back(std::move(dots));
    if (!bars.x.empty()) {
      chart.series.push_back(std::move(bars));
    }
    if (measure.peakOnDepth) {
      const auto& f = *measure.peakOnDepth;
      LineSeries fit;
      fit.name = fmt::format("{} fit, slope {:.3g}", name, f.slope);
      fit.color = colour;
      fit.x = {minDepth, maxDepth};
      fit.y = {f.intercept + f.slope * minDepth, f.intercept + f.slope * maxDepth};
      chart.series.push_back(std::move(fit));
    }
  }
  // What a display that reconstructs depth exactly would give: focus at the square.
  LineSeries ideal;
  ideal.name = "focus at the square (camera z - depth)";
  ideal.emphasised = true;
  ideal.x = {minDepth, maxDepth};
  ideal.y = {report.cameraMm[2] - minDepth, report.cameraMm[2] - maxDepth};
  chart.series.push_back(std::move(ideal));
  return chart;
}

} // namespace

namespace {
// What `analyze focus-stack` was asked, its flags read and checked.
struct FocusStackRequest {
  std::string session;
  std::string photoDir;
  std::optional<std::string> protocol;
  std::optional<std::string> display;
  std::optional<std::string> scene;
  std::optional<glm::dvec3> camera;
  analysis::FocusStackOptions options;
  std::optional<std::string> plotDir;
  reports::Format format = reports::Format::Text;
};

int analyzeFocusStackFiles(Streams& io, const FocusStackRequest& request);
} // namespace

int runAnalyzeFocusStack(Args& args, Streams& io) {
  const std::string session = args.positional("SESSION.csv");
  const auto photoDir = args.option("photos");
  if (!photoDir) {
    args.fail("--photos DIR is required (the folder of the session's photos)");
  }
  const auto protocolOption = args.option("protocol");
  const auto displayFile = args.option("display");
  const auto scenePath = args.option("scene");
  const std::optional<glm::dvec3> cameraOption =
      optionalVec3(args, "camera", "X,Y,Z (numbers in mm)");
  analysis::FocusStackOptions options;
  options.bandMm = args.number("band-mm").value_or(options.bandMm);
  options.tileMm = args.number("tile-mm").value_or(options.tileMm);
  options.peakFit = peakFitOption(args);
  options.edges = edgesOption(args, analysis::EdgeSelection::All);
  const auto bootstrap = args.integer("bootstrap").value_or(1000);
  const auto seed = args.integer("seed").value_or(1);
  options.confidence = args.number("confidence").value_or(options.confidence);
  const auto plotDir = args.option("plot");
  const reports::Format format = formatOption(args);
  args.finish();
  if (plotDir && frontEnds().writeChart == nullptr) {
    args.fail(builtWithoutGui("--plot"));
  }
  if (!(options.bandMm > 0.0) || !(options.tileMm > 0.0)) {
    args.fail("--band-mm and --tile-mm must be > 0");
  }
  if (bootstrap < 0 || bootstrap == 1 || bootstrap > 1000000) {
    args.fail(fmt::format("--bootstrap {}: must be 0 (none) or 2 to 1000000", bootstrap));
  }
  if (seed < 0) {
    args.fail(fmt::format("--seed {}: must be >= 0", seed));
  }
  if (!(options.confidence > 0.0 && options.confidence < 1.0)) {
    args.fail(fmt::format("--confidence {}: must be in (0, 1)", options.confidence));
  }
  options.bootstrapSamples = static_cast<std::size_t>(bootstrap);
  options.bootstrapSeed = static_cast<std::uint64_t>(seed);
  if (cameraOption && !(cameraOption->z > 0.0)) {
    args.fail(
        fmt::format("--camera: z = {} mm is not in front of the screen (z > 0)", cameraOption->z));
  }

  return withCommandPrefix("depthcue analyze", [&] {
    return analyzeFocusStackFiles(io, {session, *photoDir, protocolOption, displayFile, scenePath,
                                       cameraOption, options, plotDir, format});
  });
}

namespace {

int analyzeFocusStackFiles(Streams& io, const FocusStackRequest& request) {
  const std::string& session = request.session;
  const std::optional<std::string>& protocolOption = request.protocol;
  const std::optional<std::string>& displayFile = request.display;
  const std::optional<std::string>& scenePath = request.scene;
  const std::optional<glm::dvec3>& cameraOption = request.camera;
  const analysis::FocusStackOptions& options = request.options;
  const std::optional<std::string>& plotDir = request.plotDir;
  const SessionPhotos rows = sessionPhotos(session, request.photoDir);
  for (const std::string& note : rows.notes) {
    io.err << note << "\n";
  }
  // The scene: given, or regenerated from the session's protocol.
  std::optional<protocols::Protocol> protocol;
  std::string protocolPath = protocolOption.value_or("");
  const auto kept = results::readKeptProvenance(results::sidecarPath(session));
  if (kept && !kept->status.empty() && kept->status != "complete") {
    io.err << fmt::format("{}: its sidecar says the session is {}; analysing the {} it holds\n",
                          session, quotedText(kept->status),
                          reports::counted(rows.photos.size(), "row"));
  }
  if (protocolPath.empty() && !scenePath) {
    if (!kept || kept->protocolPath.empty()) {
      throw InputError(fmt::format("{}: its sidecar names no protocol; pass --protocol FILE or "
                                   "--scene SCENE.json",
                                   session));
    }
    protocolPath = kept->protocolPath;
  }
  // The display the session ran on (its sidecar's), unless --display says otherwise.
  std::optional<std::string> sessionDisplay = displayFile;
  if (!sessionDisplay && kept && !kept->displayPath.empty()) {
    sessionDisplay = kept->displayPath;
  }
  if (!protocolPath.empty()) {
    protocol.emplace(experiments::loadProtocolOn(protocolPath, sessionDisplay));
    if (protocol->sha256() != rows.protocolSha256) {
      throw InputError(fmt::format("written by a protocol with SHA-256 {}; {}'s is {} (pass the "
                                   "protocol file the session ran)",
                                   rows.protocolSha256, protocolPath, protocol->sha256()),
                       SourceLocation{session, 2, 0, "column 'protocol_sha256'"});
    }
  }
  const stimuli::Scene scene =
      scenePath ? stimuli::readSceneJson(*scenePath).scene : focusSquaresScene(*protocol);
  const SquareLayout layout = squareLayoutOf(scene, scenePath.value_or(protocolPath));
  glm::dvec3 camera{0.0};
  if (cameraOption) {
    camera = *cameraOption;
  } else if (protocol) {
    camera = designViewerOf(protocol->display());
  } else if (sessionDisplay) {
    camera = designViewerOf(protocols::loadDisplay(*sessionDisplay));
  } else {
    throw InputError("--camera X,Y,Z is required with --scene and no --display or protocol");
  }

  reports::FocusStackReport report;
  report.session = session;
  report.cameraMm = {camera.x, camera.y, camera.z};
  report.options = options;
  analysis::FocusStackInput input;
  for (const auto& photo : rows.photos) {
    input.photos.push_back(readPhotoGrey(photo.path));
    input.focusMm.push_back(photo.focusMm);
    input.photoNames.push_back(photo.path.string());
    report.photos.push_back({photo.path.string(), photo.focusMm, photo.focusSource});
  }
  placeLayout(layout, camera, input);
  report.squares = input.squares;
  report.analysis = analysis::analyzeFocusStack(input, options);
  if (plotDir) {
    const auto write = [&](const LineChart& chart, const std::string& stem) {
      for (const auto& path :
           frontEnds().writeChart(chart, *plotDir, stem, kChartWidthPx, kChartHeightPx)) {
        io.err << fmt::format("wrote {}\n", path.string());
      }
    };
    for (const auto& measure : report.analysis.measures) {
      write(sharpnessChart(report, measure),
            fmt::format("sharpness_{}", analysis::sharpnessMeasureName(measure.measure)));
    }
    write(peakChart(report), "peak_focus_vs_depth");
  }
  io.out << reports::render(report, request.format);
  return 0;
}

} // namespace

} // namespace depthcue::app
