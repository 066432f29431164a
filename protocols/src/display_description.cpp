#include "depthcue/protocols/display_description.hpp"

#include "depthcue/core/parse_number.hpp"
#include "depthcue/core/text.hpp"
#include "xml_reader.hpp"

#include <algorithm>
#include <array>
#include <fmt/format.h>
#include <numbers>
#include <system_error>

namespace depthcue::protocols {

namespace {

// Pixel counts: at least one, and small enough that products stay far from int overflow.
const IntegerRange kPixels = IntegerRange::between(1, 65536);

double degreesToRadians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

int pixels(const XmlElement& e, std::string_view attribute) {
  return static_cast<int>(e.requiredInteger(attribute, kPixels));
}

ScreenRectMm parseScreenRect(const XmlElement& e) {
  ScreenRectMm rect;
  rect.leftMm = e.requiredNumber("leftMm", NumberRange::any());
  rect.rightMm = e.requiredNumber("rightMm", NumberRange::any());
  rect.bottomMm = e.requiredNumber("bottomMm", NumberRange::any());
  rect.topMm = e.requiredNumber("topMm", NumberRange::any());
  if (!(rect.rightMm > rect.leftMm)) {
    e.failAttribute("rightMm",
                    fmt::format("{} is not greater than leftMm {}", rect.rightMm, rect.leftMm));
  }
  if (!(rect.topMm > rect.bottomMm)) {
    e.failAttribute("topMm",
                    fmt::format("{} is not greater than bottomMm {}", rect.topMm, rect.bottomMm));
  }
  return rect;
}

FrameletLayout parseFramelets(const XmlElement& e) {
  e.expectAttributes(
      {"widthPx", "heightPx", "columns", "rows", "viewWidthPx", "viewHeightPx", "refreshHz"});
  e.expectChildren({});
  FrameletLayout layout;
  layout.widthPx = pixels(e, "widthPx");
  layout.heightPx = pixels(e, "heightPx");
  layout.columns = static_cast<int>(e.requiredInteger("columns", IntegerRange::between(1, 256)));
  layout.rows = static_cast<int>(e.requiredInteger("rows", IntegerRange::between(1, 256)));
  layout.viewWidthPx = pixels(e, "viewWidthPx");
  layout.viewHeightPx = pixels(e, "viewHeightPx");
  layout.refreshHz = e.requiredNumber("refreshHz", NumberRange::positive());
  if (layout.columns * layout.viewWidthPx > layout.widthPx) {
    e.failAttribute("columns", fmt::format("{} views of {} px need {} px, more than widthPx {}",
                                           layout.columns, layout.viewWidthPx,
                                           layout.columns * layout.viewWidthPx, layout.widthPx));
  }
  if (layout.rows * layout.viewHeightPx >= layout.heightPx) {
    e.failAttribute("rows", fmt::format("{} views of {} px need {} px, leaving no header rows in "
                                        "heightPx {}",
                                        layout.rows, layout.viewHeightPx,
                                        layout.rows * layout.viewHeightPx, layout.heightPx));
  }
  return layout;
}

LightFieldProjector parseProjector(const XmlElement& e, int expectedId,
                                   const FrameletLayout& framelets,
                                   const std::filesystem::path& baseDirectory) {
  e.expectAttributes({"id", "xMm", "yMm", "zMm", "leftMm", "rightMm", "bottomMm", "topMm",
                      "widthPx", "heightPx", "correction"});
  e.expectChildren({});
  LightFieldProjector p;
  const long long id = e.requiredInteger("id", IntegerRange::atLeast(0));
  if (id != expectedId) {
    e.failAttribute("id", fmt::format("{} is out of order (expected {}: projectors are "
                                      "numbered from 0 in document order)",
                                      id, expectedId));
  }
  p.id = expectedId;
  p.emitterMm.x = e.requiredNumber("xMm", NumberRange::any());
  p.emitterMm.y = e.requiredNumber("yMm", NumberRange::any());
  p.emitterMm.z = e.requiredNumber("zMm", NumberRange::negative());
  p.screenRectMm = parseScreenRect(e);
  p.widthPx = pixels(e, "widthPx");
  p.heightPx = pixels(e, "heightPx");
  if (p.widthPx != framelets.viewWidthPx) {
    e.failAttribute("widthPx", fmt::format("{} does not match the framelet view width {}",
                                           p.widthPx, framelets.viewWidthPx));
  }
  if (p.heightPx != framelets.viewHeightPx) {
    e.failAttribute("heightPx", fmt::format("{} does not match the framelet view height {}",
                                            p.heightPx, framelets.viewHeightPx));
  }
  if (auto table = e.optionalString("correction")) {
    std::filesystem::path path(*table);
    if (path.is_relative()) {
      path = baseDirectory / path;
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      e.failAttribute("correction", fmt::format("'{}' is not a readable file", path.string()));
    }
    p.correctionTable = path;
  }
  return p;
}

// <outputs><output framelets="0 1 2" screen=".."/>...</outputs>: which video outputs carry
// which framelets, in the order each shows them; every framelet on exactly one output.
std::vector<LightFieldOutput> parseOutputs(const XmlElement& e, int frameletCount) {
  e.expectAttributes({});
  e.expectChildren({"output"});
  std::vector<LightFieldOutput> outputs;
  std::vector<bool> seen(static_cast<std::size_t>(frameletCount), false);
  for (const XmlElement& o : e.children("output")) {
    o.expectAttributes({"framelets", "screen"});
    o.expectChildren({});
    LightFieldOutput output;
    output.screen = o.optionalString("screen").value_or("");
    const std::string list = o.requiredString("framelets");
    for (const std::string_view item : splitWords(list)) {
      const std::optional<long long> parsed = parseInteger(item);
      if (!parsed || *parsed < 0 || *parsed >= frameletCount) {
        o.failAttribute("framelets", fmt::format("'{}' is not a framelet index (0 to {})", item,
                                                 frameletCount - 1));
      }
      const int index = static_cast<int>(*parsed);
      if (seen[static_cast<std::size_t>(index)]) {
        o.failAttribute("framelets", fmt::format("framelet {} is on two outputs", index));
      }
      seen[static_cast<std::size_t>(index)] = true;
      output.framelets.push_back(index);
    }
    if (output.framelets.empty()) {
      o.failAttribute("framelets", "lists no framelet");
    }
    outputs.push_back(std::move(output));
  }
  if (outputs.empty()) {
    e.fail("needs at least one <output>");
  }
  for (int f = 0; f < frameletCount; ++f) {
    if (!seen[static_cast<std::size_t>(f)]) {
      e.fail(fmt::format("framelet {} is on no output", f));
    }
  }
  return outputs;
}

LightFieldDisplay parseLightField(const XmlElement& root,
                                  const std::filesystem::path& baseDirectory) {
  root.expectChildren({"screen", "optics", "viewer", "framelets", "projectors", "outputs"});
  LightFieldDisplay d;

  const XmlElement screen = root.requiredChild("screen");
  screen.expectAttributes({"widthMm", "heightMm"});
  screen.expectChildren({});
  d.screenWidthMm = screen.requiredNumber("widthMm", NumberRange::positive());
  d.screenHeightMm = screen.requiredNumber("heightMm", NumberRange::positive());

  const XmlElement optics = root.requiredChild("optics");
  optics.expectAttributes({"angularSpreadDeg", "fieldOfViewDeg", "pointSizeMm"});
  optics.expectChildren({});
  d.angularSpreadRad = degreesToRadians(
      optics.requiredNumber("angularSpreadDeg", NumberRange::openInterval(0.0, 90.0)));
  d.fieldOfViewRad = degreesToRadians(
      optics.requiredNumber("fieldOfViewDeg", NumberRange::openInterval(0.0, 180.0)));
  d.pointSizeMm = optics.requiredNumber("pointSizeMm", NumberRange::positive());

  const XmlElement viewer = root.requiredChild("viewer");
  viewer.expectAttributes({"yMm", "zMm"});
  viewer.expectChildren({});
  d.viewer.yMm = viewer.requiredNumber("yMm", NumberRange::any());
  d.viewer.zMm = viewer.requiredNumber("zMm", NumberRange::positive());

  d.framelets = parseFramelets(root.requiredChild("framelets"));

  const XmlElement projectors = root.requiredChild("projectors");
  projectors.expectAttributes({});
  projectors.expectChildren({"projector"});
  const auto list = projectors.children("projector");
  if (list.empty()) {
    projectors.fail("needs at least one <projector>");
  }
  for (const XmlElement& p : list) {
    d.projectors.push_back(
        parseProjector(p, static_cast<int>(d.projectors.size()), d.framelets, baseDirectory));
  }
  if (const auto outputs = root.optionalChild("outputs")) {
    d.outputs = parseOutputs(*outputs, d.frameletCount());
  }
  return d;
}

MonitorDisplay parseMonitor(const XmlElement& root) {
  MonitorDisplay m;
  const XmlElement screen = root.requiredChild("screen");
  screen.expectAttributes({"widthMm", "heightMm", "widthPx", "heightPx", "refreshHz"});
  screen.expectChildren({});
  m.widthMm = screen.requiredNumber("widthMm", NumberRange::positive());
  m.heightMm = screen.requiredNumber("heightMm", NumberRange::positive());
  m.widthPx = pixels(screen, "widthPx");
  m.heightPx = pixels(screen, "heightPx");
  m.refreshHz = screen.requiredNumber("refreshHz", NumberRange::positive());

  const XmlElement viewing = root.requiredChild("viewing");
  viewing.expectAttributes({"distanceMm", "projection"});
  viewing.expectChildren({});
  m.viewingDistanceMm = viewing.requiredNumber("distanceMm", NumberRange::positive());
  m.projection = viewing.requiredChoice("projection", monitorProjectionName);
  return m;
}

} // namespace

int LightFieldDisplay::frameletCount() const {
  const int perFramelet = framelets.viewsPerFramelet();
  const int count = static_cast<int>(projectors.size());
  return perFramelet > 0 ? (count + perFramelet - 1) / perFramelet : 0;
}

std::vector<LightFieldOutput> LightFieldDisplay::routedOutputs() const {
  if (!outputs.empty()) {
    return outputs;
  }
  LightFieldOutput all;
  for (int f = 0; f < frameletCount(); ++f) {
    all.framelets.push_back(f);
  }
  return {all};
}

std::size_t LightFieldDisplay::refreshesPerFrame() const {
  std::size_t longest = 0;
  for (const LightFieldOutput& o : routedOutputs()) {
    longest = std::max(longest, o.framelets.size());
  }
  return longest;
}

DisplayKind DisplayDescription::kind() const {
  return static_cast<DisplayKind>(model_.index());
}

DisplayDescription parseDisplay(std::string xml, std::string sourceName,
                                const std::filesystem::path& baseDirectory) {
  const XmlDocument document = XmlDocument::parse(std::move(xml), std::move(sourceName));
  const XmlElement root = document.versionedRoot("depthcue-display", kDisplayFormatVersion);
  root.expectAttributes({"version", "kind", "name"});
  const auto kind = root.requiredChoice("kind", displayKindName);
  std::string name = root.requiredString("name");

  switch (kind) {
  case DisplayKind::LightField:
    return {std::move(name), document.sourceName(), parseLightField(root, baseDirectory)};
  case DisplayKind::Monitor2d:
    root.expectChildren({"screen", "viewing"});
    return {std::move(name), document.sourceName(), parseMonitor(root)};
  case DisplayKind::StereoMonitor: {
    root.expectChildren({"screen", "viewing", "stereo"});
    StereoMonitorDisplay s;
    s.monitor = parseMonitor(root);
    if (s.monitor.projection == MonitorProjection::Orthographic) {
      root.requiredChild("viewing").failAttribute(
          "projection", "orthographic gives both eyes the same image; a stereo monitor needs "
                        "perspective");
    }
    const XmlElement stereo = root.requiredChild("stereo");
    stereo.expectAttributes({"eyeSeparationMm", "output"});
    stereo.expectChildren({});
    // Optional by schema (default 63 mm, a typical adult interpupillary distance).
    s.eyeSeparationMm = stereo.optionalNumber("eyeSeparationMm", NumberRange::positive())
                            .value_or(kDefaultEyeSeparationMm);
    s.output = stereo.requiredChoice("output", stereoOutputName);
    return {std::move(name), document.sourceName(), s};
  }
  }
  root.fail("unhandled display kind"); // unreachable: requiredChoice returned a known index
}

DisplayDescription loadDisplay(const std::filesystem::path& path) {
  return parseDisplay(readTextFile(path), path.string(), path.parent_path());
}

} // namespace depthcue::protocols
