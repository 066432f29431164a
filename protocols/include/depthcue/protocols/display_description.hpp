#pragma once

// The display description format (protocols/schema/display.xsd): one versioned XML file per
// display, parsed once into validated, immutable values.
//
// Coordinates (all displays): millimetres; the screen is the plane z = 0 with its centre at
// the origin, x to the right, y up, the viewer in front at z > 0. A light field display's
// emitters sit behind the screen at z < 0; with that sign the seed study's ray direction
// ((S_x − E_x)/E_z, (S_y − V_y)/V_z, −1) points from the screen away from the viewer both
// horizontally (back towards the emitter row) and vertically (away from the viewer V).

#include "depthcue/protocols/enum_names.hpp"
#include "depthcue/protocols/xml_error.hpp"

#include <filesystem>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace depthcue::protocols {

// The display description format versions this build reads.
inline constexpr int kDisplayFormatVersion = 1;

enum class DisplayKind { LightField, Monitor2d, StereoMonitor };
// The file's `kind` attribute.
inline constexpr EnumNames<DisplayKind, 3> displayKindName{
    {"light-field", "monitor-2d", "stereo-monitor"}};

// A rectangle in the screen plane z = 0, screen coordinates in mm.
struct ScreenRectMm {
  double leftMm = 0.0;
  double rightMm = 0.0;
  double bottomMm = 0.0;
  double topMm = 0.0;

  double widthMm() const { return rightMm - leftMm; }
  double heightMm() const { return topMm - bottomMm; }
};

struct LightFieldProjector {
  int id = 0;                // position in the projector list, 0-based
  glm::dvec3 emitterMm{0.0}; // E, behind the screen (z < 0)
  ScreenRectMm screenRectMm; // where its image lands on the screen, in screen coordinates
  int widthPx = 0;
  int heightPx = 0;
  // Per-pixel colour/geometry correction table, resolved against the display file's folder;
  // none means identity.
  std::optional<std::filesystem::path> correctionTable;
};

// The design viewer position V used for the vertical projection (its x is never used: each
// horizontal direction is served by a different projector).
struct DesignViewerMm {
  double yMm = 0.0;
  double zMm = 0.0; // > 0
};

// How views are packed into the display's video signal: frames of widthPx × heightPx, each
// with columns × rows tiles of viewWidthPx × viewHeightPx below a colour-coded header that
// fills the rows left above the tiles.
struct FrameletLayout {
  int widthPx = 0;
  int heightPx = 0;
  int columns = 0;
  int rows = 0;
  int viewWidthPx = 0;
  int viewHeightPx = 0;
  double refreshHz = 0.0;

  int viewsPerFramelet() const { return columns * rows; }
  int headerHeightPx() const { return heightPx - rows * viewHeightPx; }
  // Tile `slot` of a framelet: its left column and its top row (image rows, top-down; the
  // header rows come first).
  struct TileOrigin {
    int x = 0;
    int yTop = 0;
  };
  TileOrigin tileOrigin(int slot) const {
    return {(slot % columns) * viewWidthPx, headerHeightPx() + (slot / columns) * viewHeightPx};
  }
};

// One video output of a light field: the framelets it carries, in the order it shows them, and
// the screen (window-system name or index) it is connected to; "" leaves that to the session.
struct LightFieldOutput {
  std::vector<int> framelets;
  std::string screen;
};

struct LightFieldDisplay {
  double screenWidthMm = 0.0;
  double screenHeightMm = 0.0;
  double angularSpreadRad = 0.0; // Φ: horizontal angular spread of the screen
  double fieldOfViewRad = 0.0;   // θ: horizontal field of view of the screen
  double pointSizeMm = 0.0;      // s0: point size on the screen surface
  DesignViewerMm viewer;
  FrameletLayout framelets;
  std::vector<LightFieldProjector> projectors; // ids 0..n−1 in order
  // <outputs>: empty means one output carrying every framelet in order.
  std::vector<LightFieldOutput> outputs;

  // Framelets per 3D frame: ceil(projectors / views per framelet).
  int frameletCount() const;
  // The outputs as shown: `outputs`, or without them the one output carrying every framelet.
  std::vector<LightFieldOutput> routedOutputs() const;
  // Refreshes one 3D frame takes: outputs show their framelets side by side, so the longest
  // output's list.
  std::size_t refreshesPerFrame() const;
};

enum class MonitorProjection { Perspective, Orthographic };
inline constexpr EnumNames<MonitorProjection, 2> monitorProjectionName{
    {"perspective", "orthographic"}};

struct MonitorDisplay {
  double widthMm = 0.0; // visible image area
  double heightMm = 0.0;
  int widthPx = 0;
  int heightPx = 0;
  double refreshHz = 0.0;
  double viewingDistanceMm = 0.0; // eye to screen plane, eye in front of the screen centre
  MonitorProjection projection = MonitorProjection::Perspective;
};

// QuadBuffered: each eye to its own back buffer (GL_BACK_LEFT / GL_BACK_RIGHT) of a stereo
// surface, for shutter glasses or a stereo projector; only the subject window can show it.
enum class StereoOutput { AnaglyphRedCyan, SideBySide, TopBottom, RowInterleaved, QuadBuffered };
inline constexpr EnumNames<StereoOutput, 5> stereoOutputName{
    {"anaglyph-red-cyan", "side-by-side", "top-bottom", "row-interleaved", "quad-buffered"}};

// Eye separation used when a stereo file leaves `eyeSeparationMm` out (schema default).
inline constexpr double kDefaultEyeSeparationMm = 63.0;

struct StereoMonitorDisplay {
  MonitorDisplay monitor;
  double eyeSeparationMm = kDefaultEyeSeparationMm;
  StereoOutput output = StereoOutput::AnaglyphRedCyan;
};

// One parsed display file. Immutable: built only by loadDisplay()/parseDisplay().
class DisplayDescription {
public:
  using Model = std::variant<LightFieldDisplay, MonitorDisplay, StereoMonitorDisplay>;

  DisplayDescription(std::string name, std::string sourceName, Model model)
      : name_(std::move(name)), sourceName_(std::move(sourceName)), model_(std::move(model)) {}

  const std::string& name() const { return name_; }
  // The file it was read from, as given (for messages and provenance).
  const std::string& sourceName() const { return sourceName_; }
  DisplayKind kind() const;
  const Model& model() const { return model_; }

  // Null when the display is of another kind.
  const LightFieldDisplay* lightField() const { return std::get_if<LightFieldDisplay>(&model_); }
  const MonitorDisplay* monitor2d() const { return std::get_if<MonitorDisplay>(&model_); }
  const StereoMonitorDisplay* stereoMonitor() const {
    return std::get_if<StereoMonitorDisplay>(&model_);
  }

private:
  std::string name_;
  std::string sourceName_;
  Model model_;
};

// Reads a display file. Throws IoError when it cannot be read and XmlError (file:line:column)
// for anything malformed, unknown, missing, out of range or inconsistent.
DisplayDescription loadDisplay(const std::filesystem::path& path);
// Parses display XML held in memory; relative correction-table paths resolve against
// `baseDirectory`.
DisplayDescription parseDisplay(std::string xml, std::string sourceName,
                                const std::filesystem::path& baseDirectory);

} // namespace depthcue::protocols
