// `depthcue display info|project|analytics`: inspect a display description and its model.

#include "command_list.hpp"

#include "accommodation_command.hpp"
#include "depthcue/app/front_ends.hpp"
#include "depthcue/app/line_chart.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/json_text.hpp"
#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/display_analytics.hpp"
#include "depthcue/renderer/display_analytics_tables.hpp"
#include "depthcue/renderer/light_field_projection.hpp"
#include "depthcue/renderer/monitor_viewing.hpp"
#include "depthcue/renderer/scene_rendering.hpp"
#include "display_rendering.hpp"
#include "focus_stack_command.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace depthcue::app {

namespace {

namespace pr = depthcue::protocols;
namespace rd = depthcue::renderer;

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// --plot's figures: a size that reads well in a paper column and on screen.
constexpr int kChartWidthPx = 900;
constexpr int kChartHeightPx = 600;

// Round-trip number for JSON; adding 0.0 turns -0 (the depth of a point on the screen) into 0.
std::string num(double value) {
  return fmt::format("{:.17g}", value + 0.0);
}

const pr::LightFieldDisplay& needLightField(const Args& args, const pr::DisplayDescription& d) {
  const pr::LightFieldDisplay* lf = d.lightField();
  if (lf == nullptr) {
    args.fail(fmt::format("{} is a {} display; this needs a light-field display", d.sourceName(),
                          pr::displayKindName(d.kind())));
  }
  return *lf;
}

void printMonitor(const pr::MonitorDisplay& m, std::ostream& out) {
  out << fmt::format("screen: {:.6g} x {:.6g} mm, {} x {} px at {:.6g} Hz\n", m.widthMm, m.heightMm,
                     m.widthPx, m.heightPx, m.refreshHz);
  const rd::MonitorViewing viewing = rd::monitorViewing(m);
  out << fmt::format("pixel pitch: {:.6g} x {:.6g} mm\n", viewing.pixelPitchMm.x,
                     viewing.pixelPitchMm.y);
  out << fmt::format("viewing distance: {:.6g} mm, projection {}\n", m.viewingDistanceMm,
                     pr::monitorProjectionName(m.projection));
  out << fmt::format("screen angle at the eye: {:.6g} x {:.6g} deg\n",
                     viewing.screenAngleRad.x * kDegPerRad, viewing.screenAngleRad.y * kDegPerRad);
  out << fmt::format("pixel angle at the eye (centre): {:.6g} arcmin\n",
                     viewing.centrePixelAngleRad * kDegPerRad * 60.0);
}

void printLightField(const pr::LightFieldDisplay& lf, std::ostream& out) {
  out << fmt::format("screen: {:.6g} x {:.6g} mm\n", lf.screenWidthMm, lf.screenHeightMm);
  out << fmt::format("angular spread: {:.6g} deg\n", lf.angularSpreadRad * kDegPerRad);
  out << fmt::format("field of view: {:.6g} deg\n", lf.fieldOfViewRad * kDegPerRad);
  out << fmt::format("point size on the screen: {:.6g} mm\n", lf.pointSizeMm);
  out << fmt::format("design viewer: y = {:.6g} mm, z = {:.6g} mm\n", lf.viewer.yMm, lf.viewer.zMm);
  const pr::FrameletLayout& f = lf.framelets;
  out << fmt::format("projectors: {} of {} x {} px\n", lf.projectors.size(), f.viewWidthPx,
                     f.viewHeightPx);
  out << fmt::format("framelets: {} of {} x {} px at {:.6g} Hz, {} views each ({} x {}), "
                     "header {} px\n",
                     lf.frameletCount(), f.widthPx, f.heightPx, f.refreshHz, f.viewsPerFramelet(),
                     f.columns, f.rows, f.headerHeightPx());
  out << fmt::format("closest viewing distance N: {:.6g} mm\n", rd::closestViewingDistanceMm(lf));
  const double pitch = rd::largestEmitterPitchRad(lf);
  out << fmt::format("largest emitter pitch seen from the screen centre: {:.6g} deg ({})\n",
                     pitch * kDegPerRad,
                     pitch < lf.angularSpreadRad ? "below the angular spread: views blend"
                                                 : "not below the angular spread: views "
                                                   "do not blend");
  const glm::dvec2 pixel = rd::projectorPixelSizeMm(rd::lightFieldProjectionParams(lf, 0));
  out << fmt::format("projector 0 pixel on the screen: {:.6g} x {:.6g} mm\n", pixel.x, pixel.y);
  out << fmt::format("point size at 100 mm from the screen: {:.6g} mm\n",
                     rd::pointSizeMm(lf, 100.0));
}

int runInfo(Args& args, Streams& io) {
  const std::string file = args.positional("display file");
  args.finish();
  const pr::DisplayDescription d = pr::loadDisplay(file);
  io.out << fmt::format("display: {}\n", d.name());
  io.out << fmt::format("file: {}\n", d.sourceName());
  io.out << fmt::format("kind: {}\n", pr::displayKindName(d.kind()));
  if (const auto* lf = d.lightField()) {
    printLightField(*lf, io.out);
  } else if (const auto* m = d.monitor2d()) {
    printMonitor(*m, io.out);
  } else if (const auto* s = d.stereoMonitor()) {
    printMonitor(s->monitor, io.out);
    io.out << fmt::format("eye separation: {:.6g} mm\n", s->eyeSeparationMm);
    io.out << fmt::format("stereo output: {}\n", pr::stereoOutputName(s->output));
  }
  return 0;
}

glm::dvec3 parsePoint(const Args& args, const std::string& text) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string part = text.substr(start, comma == std::string::npos ? comma : comma - start);
    const auto value = Args::parseDouble(part);
    if (!value) {
      values.clear();
      break;
    }
    values.push_back(*value);
    if (comma == std::string::npos) {
      break;
    }
    start = comma + 1;
  }
  if (values.size() != 3) {
    args.fail(fmt::format("--point: '{}' is not X,Y,Z (three numbers in mm)", text));
  }
  return {values[0], values[1], values[2]};
}

int runProject(Args& args, Streams& io) {
  const auto projector = args.integer("projector");
  const auto pointText = args.option("point");
  const std::string file = args.positional("display file");
  args.finish();
  if (!projector) {
    args.fail("missing option --projector");
  }
  if (!pointText) {
    args.fail("missing option --point");
  }
  const glm::dvec3 point = parsePoint(args, *pointText);
  const pr::DisplayDescription d = pr::loadDisplay(file);
  const pr::LightFieldDisplay& lf = needLightField(args, d);
  const long long count = static_cast<long long>(lf.projectors.size());
  if (*projector < 0 || *projector >= count) {
    args.fail(fmt::format("--projector: {} is out of range (the display has projectors 0..{})",
                          *projector, count - 1));
  }
  const rd::LightFieldProjectionParams params =
      rd::lightFieldProjectionParams(lf, static_cast<int>(*projector));
  if (!rd::isProjectable(params, point)) {
    throw DomainError(fmt::format("depthcue display project: point z = {} mm is not between the "
                                  "emitter plane z = {} mm and the design viewer plane z = {} "
                                  "mm of projector {}",
                                  point.z, params.emitterMm.z, params.viewerYZMm.y, *projector));
  }
  const rd::LightFieldProjection p = rd::projectLightField(params, point);
  io.out << "{\n";
  io.out << fmt::format("  \"display\": {},\n", jsonString(d.name()));
  io.out << fmt::format("  \"projector\": {},\n", *projector);
  io.out << fmt::format("  \"point_mm\": [{}, {}, {}],\n", num(point.x), num(point.y),
                        num(point.z));
  io.out << fmt::format("  \"x_s_mm\": {},\n", num(p.screenMm.x));
  io.out << fmt::format("  \"y_s_mm\": {},\n", num(p.screenMm.y));
  io.out << fmt::format("  \"ndc_x\": {},\n", num(p.ndc.x));
  io.out << fmt::format("  \"ndc_y\": {},\n", num(p.ndc.y));
  io.out << fmt::format("  \"depth\": {},\n", num(p.depth));
  io.out << fmt::format("  \"inside_rectangle\": {}\n", rd::insideRectangle(p.ndc));
  io.out << "}\n";
  return 0;
}

int runAnalytics(Args& args, Streams& io) {
  const bool json = args.flag("json");
  const double wanted = args.number("point-size-mm").value_or(rd::kStudyWantedPointSizeMm);
  const auto plotDir = args.option("plot");
  if (plotDir && frontEnds().writeChart == nullptr) {
    args.fail(builtWithoutGui("--plot"));
  }
  std::optional<rd::BoxMm> box;
  if (const auto boxText = args.option("box")) {
    const auto v = args.toNumberList(*boxText, 6, "--box", "X0,Y0,Z0,X1,Y1,Z1 (numbers in mm)");
    box = rd::BoxMm{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
    if (v[0] > v[3] || v[1] > v[4] || v[2] > v[5]) {
      args.fail(fmt::format("--box: the first corner ({}, {}, {}) must not exceed the second "
                            "({}, {}, {}) in any coordinate",
                            v[0], v[1], v[2], v[3], v[4], v[5]));
    }
  }
  const std::string file = args.positional("display file");
  args.finish();
  const pr::DisplayDescription d = pr::loadDisplay(file);
  const pr::LightFieldDisplay& lf = needLightField(args, d);
  const rd::AnalyticsTables tables = rd::analyticsTables(lf, wanted, box);
  const double n = tables.closestViewingDistanceMm;
  const rd::DistortionGrid& grid = tables.grid;
  const rd::DepthBudget& budget = grid.budget;
  const rd::ViewerDistortion& worst = grid.largest();
  if (plotDir) {
    // Plots first, so a plotting failure leaves nothing printed as if it had worked.
    const ChartWriter write = frontEnds().writeChart;
    std::vector<std::filesystem::path> written =
        write(distortionChart(grid), *plotDir, "distortion_angle", kChartWidthPx, kChartHeightPx);
    const auto more = write(pointSizeChart(lf, 2.0 * budget.depthMm), *plotDir, "point_size",
                            kChartWidthPx, kChartHeightPx);
    written.insert(written.end(), more.begin(), more.end());
    for (const auto& path : written) {
      io.err << fmt::format("wrote {}\n", path.string());
    }
  }

  if (json) {
    std::string out = "{\n";
    out += fmt::format("  \"display\": {},\n", jsonString(d.name()));
    out += fmt::format("  \"closest_viewing_distance_mm\": {},\n", num(n));
    out += "  \"point_size\": [";
    for (std::size_t i = 0; i < tables.pointSizes.size(); ++i) {
      out += fmt::format("{}{{\"depth_mm\": {}, \"point_size_mm\": {}}}", i == 0 ? "" : ", ",
                         num(tables.pointSizes[i].depthMm), num(tables.pointSizes[i].pointSizeMm));
    }
    out += "],\n";
    out +=
        fmt::format("  \"depth_budget\": {{\"point_size_mm\": {}, \"depth_mm\": {}, "
                    "\"usable_height_mm\": {}}},\n",
                    num(budget.wantedPointSizeMm), num(budget.depthMm), num(budget.usableHeightMm));
    out += "  \"distortion\": {\n";
    out += fmt::format("    \"design_viewer_mm\": {{\"y\": {}, \"z\": {}}},\n", num(lf.viewer.yMm),
                       num(lf.viewer.zMm));
    out += fmt::format("    \"point_mm\": {{\"y\": {}, \"z\": {}}},\n", num(budget.usableHeightMm),
                       num(budget.depthMm));
    const auto list = [](const auto& values) {
      std::string s;
      for (double v : values) {
        s += s.empty() ? num(v) : ", " + num(v);
      }
      return "[" + s + "]";
    };
    out += fmt::format("    \"viewer_y_mm\": {},\n", list(grid.viewerYMm));
    out += fmt::format("    \"viewer_z_mm\": {},\n", list(grid.viewerZMm));
    out += "    \"angle_deg\": [";
    for (std::size_t iz = 0; iz < grid.viewerZMm.size(); ++iz) {
      std::vector<double> row;
      for (std::size_t iy = 0; iy < grid.viewerYMm.size(); ++iy) {
        row.push_back(grid.cell(iy, iz).angleRad * kDegPerRad);
      }
      out += (iz == 0 ? "" : ", ") + list(row);
    }
    out += "],\n";
    out += fmt::format("    \"largest\": {{\"viewer_y_mm\": {}, \"viewer_z_mm\": {}, "
                       "\"screen_error_mm\": {}, \"angle_deg\": {}}}\n",
                       num(worst.viewerYMm), num(worst.viewerZMm), num(worst.screenErrorMm),
                       num(worst.angleRad * kDegPerRad));
    out += box ? "  },\n" : "  }\n";
    if (box) {
      out += fmt::format("  \"projectors_out_of_range\": {}\n",
                         rd::projectorIdsJson(*tables.outOfRange));
    }
    out += "}\n";
    io.out << out;
    return 0;
  }

  io.out << fmt::format("display: {}\n", d.name());
  io.out << fmt::format("closest viewing distance N: {:.6g} mm\n", n);
  io.out << "point size over depth (either side of the screen):\n";
  io.out << "  depth_mm  point_size_mm\n";
  for (const rd::PointSizeAtDepth& row : tables.pointSizes) {
    io.out << fmt::format("  {:>8.6g}  {:.6g}\n", row.depthMm, row.pointSizeMm);
  }
  io.out << fmt::format("depth budget for a point size of {:.6g} mm: D = {:.6g} mm, usable height "
                        "H = {:.6g} mm\n",
                        budget.wantedPointSizeMm, budget.depthMm, budget.usableHeightMm);
  io.out << fmt::format("fixed-viewer distortion angle (deg) at P_y = H, P_z = D, design viewer "
                        "y = {:.6g} mm, z = {:.6g} mm:\n",
                        lf.viewer.yMm, lf.viewer.zMm);
  std::string header = "  viewer z \\ y (mm)";
  for (double y : grid.viewerYMm) {
    header += fmt::format(" {:>8.6g}", y);
  }
  io.out << header << '\n';
  for (std::size_t iz = 0; iz < grid.viewerZMm.size(); ++iz) {
    std::string row = fmt::format("  {:>17.6g}", grid.viewerZMm[iz]);
    for (std::size_t iy = 0; iy < grid.viewerYMm.size(); ++iy) {
      row += fmt::format(" {:>8.4f}", grid.cell(iy, iz).angleRad * kDegPerRad);
    }
    io.out << row << '\n';
  }
  io.out << fmt::format("largest distortion: {:.6g} deg (screen error {:.6g} mm) for a viewer at "
                        "y = {:.6g} mm, z = {:.6g} mm\n",
                        worst.angleRad * kDegPerRad, worst.screenErrorMm, worst.viewerYMm,
                        worst.viewerZMm);
  if (box) {
    io.out << fmt::format("box ({}, {}, {}) .. ({}, {}, {}) mm: {}\n", box->minMm.x, box->minMm.y,
                          box->minMm.z, box->maxMm.x, box->maxMm.y, box->maxMm.z,
                          outOfRangeLine(*tables.outOfRange));
  }
  return 0;
}

int runDisplay(Args& args, Streams& io) {
  const std::string sub =
      args.positional("subcommand (info, project, analytics, simulate, distortion-test, "
                      "photograph, focus-stack or accommodation)");
  if (sub == "info") {
    return runInfo(args, io);
  }
  if (sub == "project") {
    return runProject(args, io);
  }
  if (sub == "analytics") {
    return runAnalytics(args, io);
  }
  if (sub == "simulate") {
    return runDisplaySimulate(args, io);
  }
  if (sub == "distortion-test") {
    return runDisplayDistortionTest(args, io);
  }
  if (sub == "photograph") {
    return runDisplayPhotograph(args, io);
  }
  if (sub == "focus-stack") {
    return runDisplayFocusStack(args, io);
  }
  if (sub == "accommodation") {
    return runDisplayAccommodation(args, io);
  }
  args.fail(fmt::format("unknown subcommand '{}' (known: info, project, analytics, simulate, "
                        "distortion-test, photograph, focus-stack, accommodation)",
                        sub));
}

} // namespace

constexpr const char* kDisplayUsage =
    "usage: depthcue display info FILE\n"
    "       depthcue display project FILE --projector I --point X,Y,Z\n"
    "       depthcue display analytics FILE [--point-size-mm S] [--json] [--plot DIR]\n"
    "                                       [--box X0,Y0,Z0,X1,Y1,Z1]\n"
    "       depthcue display simulate FILE --scene SCENE.json --eye X,Y,Z --out FILE.png\n"
    "       depthcue display distortion-test FILE --viewer Y,Z --out DIR\n"
    "       depthcue display photograph FILE --scene SCENE.json --aperture-mm A --focus-mm F\n"
    "                                    --out FILE.png\n"
    "       depthcue display focus-stack PROTOCOL.xml --aperture-mm A --focus-mm F1,F2,...\n"
    "                                     --out DIR\n"
    "       depthcue display accommodation FILE [--apertures-mm ...] [--depths-mm ...]\n\n"
    "info       summary of a display file (protocols/displays/*.xml) and derived quantities\n"
    "project    light field only: where projector I draws point (X,Y,Z) mm, as JSON with 17\n"
    "           significant digits: x_s_mm, y_s_mm (screen), ndc_x, ndc_y (normalised\n"
    "           projector coordinates, [-1,1] inside its rectangle) and depth (-P_z/V_z)\n"
    "analytics  light field only: point size over depth, closest viewing distance N, depth\n"
    "           budget D and usable height H for the wanted point size S (default 2.5 mm, the\n"
    "           study's choice), and the fixed-viewer distortion angle at (P_y = H, P_z = D)\n"
    "           for viewers at y = -200..200 mm (step 50) and z = 250, 500, 750, 1000, 1500,\n"
    "           2000, 3000, 5000 mm (those in front of D)\n"
    "  --point-size-mm S  wanted point size in mm (>= the screen's point size)\n"
    "  --json             print the analytics as JSON (17 significant digits)\n"
    "  --plot DIR         also write distortion_angle.{png,svg} and point_size.{png,svg}\n"
    "  --box X0,Y0,Z0,X1,Y1,Z1  a scene's bounding box in mm: also list the projectors that\n"
    "                     would project part of it outside their rectangle (or cannot project\n"
    "                     it at all), as 'projectors out of range: N (ids ...)' or 'none'\n"
    "simulate   light field only: what an eye at (X,Y,Z) mm sees of a scene (below)\n"
    "distortion-test  light field only: the study's two-cube distortion test (below)\n"
    "photograph a thin-lens camera's photo of a scene on any display (below)\n"
    "focus-stack photos of a focus-squares protocol at a series of focus settings, with\n"
    "           their session CSV for 'depthcue analyze focus-stack' (below)\n"
    "accommodation  the smallest camera aperture and depth at which a display's accommodation\n"
    "           cue is measurable in photographs with sensor noise (below)\n";

const Command& displayCommand() {
  static const std::string usage = std::string(kDisplayUsage) + "\n" + kDisplaySimulateUsage +
                                   "\n" + kDisplayDistortionTestUsage + "\n" +
                                   kDisplayPhotographUsage + "\n" + kDisplayFocusStackUsage + "\n" +
                                   kDisplayAccommodationUsage;
  static const Command command{"display",
                               "inspect a display: summary, projection, analytics, simulated views",
                               usage, runDisplay};
  return command;
}

} // namespace depthcue::app
