// DisplayPresenter with a scene that holds a volume and geometry: both are shown, depth-
// composited (a box in front hides the volume, one behind is seen through it), on the 2D
// monitor, both stereo eyes and every light-field view; scenes with only one of the two are
// drawn as the volume and geometry renderers draw them alone.
#include "depthcue/experiments/display_presenter.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/renderer/volume_display.hpp"
#include "session_fixtures.hpp"

#include "small_displays.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <vector>

using namespace depthcue;
using namespace depthcue::experiments;
using renderer::Image8;

namespace {

const char* const kLightFieldXml = test::kSmallLightFieldXml;

// The small monitor as a side-by-side stereo display.
const char* const kStereoXml = R"(<depthcue-display version="1" kind="stereo-monitor" name="stereo">
  <screen widthMm="531.36" heightMm="298.89" widthPx="96" heightPx="54" refreshHz="60"/>
  <viewing distanceMm="600" projection="perspective"/>
  <stereo eyeSeparationMm="63" output="side-by-side"/>
</depthcue-display>)";

// Every display kind: the 2D monitor (96 x 54 px), the same monitor in stereo and the light
// field above.
struct Displays {
  test::SmallMonitorDir dir;
  protocols::DisplayDescription monitor;
  protocols::DisplayDescription stereo;
  protocols::DisplayDescription lightField;
  explicit Displays(const std::string& name)
      : dir("presenter-" + name, 96, 54), monitor(protocols::loadDisplay(dir.path() / "small.xml")),
        stereo(protocols::parseDisplay(kStereoXml, "stereo.xml", ".")),
        lightField(protocols::parseDisplay(kLightFieldXml, "lf.xml", ".")) {}
  std::vector<const protocols::DisplayDescription*> all() const {
    return {&monitor, &stereo, &lightField};
  }
};

// A cube of uniform value 0.5, 80 mm across and 40 mm deep, centred on the screen: MIP shows
// it as 50 % grey, semi-transparent (white × value: the value is its opacity over geometry).
stimuli::VolumeInstance uniformCube() {
  stimuli::VolumeInstance instance;
  instance.volume.dims = {20, 20, 10};
  instance.volume.spacingMm = {4.0, 4.0, 4.0};
  instance.volume.voxels = std::vector<float>(instance.volume.voxelCount(), 0.5f);
  return instance;
}

stimuli::Box box(double frontZMm, double depthMm, double widthMm, double heightMm,
                 glm::vec4 colour) {
  stimuli::Box b;
  b.centreMm = {0.0, 0.0, frontZMm - depthMm / 2};
  b.sizeMm = {widthMm, heightMm, depthMm};
  b.colour = colour;
  return b;
}

// Wholly in front of the cube (z from 50 to 70 mm) and smaller than it across.
const stimuli::Box kBoxInFront = box(70.0, 20.0, 40.0, 30.0, {0.1f, 0.3f, 0.9f, 1.0f});
// Behind the cube (z below -40 mm) and wider than every view.
const stimuli::Box kWallBehind = box(-40.0, 100.0, 1000.0, 800.0, {0.2f, 0.4f, 0.6f, 1.0f});

PreparedTrial trialOf(VolumeStyle style, bool withVolume, const std::vector<stimuli::Box>& boxes) {
  PreparedTrial trial;
  trial.scene.kind = "test";
  if (withVolume) {
    trial.scene.volumes.push_back(uniformCube());
    trial.volumeStyle = style;
  }
  trial.scene.boxes = boxes;
  trial.xrayScalePerMm = 0.01;
  return trial;
}

// The images of a frame: the monitor's, both eyes, or every projector's view.
std::vector<Image8> imagesOf(const PresentedFrame& frame) {
  if (frame.lightField) {
    return frame.lightField->views;
  }
  if (frame.stereo) {
    return {frame.stereo->left, frame.stereo->right};
  }
  REQUIRE(frame.monitor);
  return {*frame.monitor};
}

struct Frames {
  std::vector<Image8> composite;
  std::vector<Image8> volumeAlone;
  std::vector<Image8> boxesAlone;
};

// The scene with both, then its volume alone and its boxes alone, through one presenter.
Frames presented(const protocols::DisplayDescription& display, VolumeStyle style,
                 const std::vector<stimuli::Box>& boxes) {
  DisplayPresenter presenter(display);
  Frames frames;
  presenter.setTrial(trialOf(style, true, boxes));
  frames.composite = imagesOf(presenter.render(0.0));
  presenter.setTrial(trialOf(style, true, {}));
  frames.volumeAlone = imagesOf(presenter.render(0.0));
  presenter.setTrial(trialOf(style, false, boxes));
  frames.boxesAlone = imagesOf(presenter.render(0.0));
  return frames;
}

bool isBlack(const Image8& image, int x, int y) {
  return image.at(x, y, 0) == 0 && image.at(x, y, 1) == 0 && image.at(x, y, 2) == 0;
}

bool samePixel(const Image8& a, const Image8& b, int x, int y) {
  for (int c = 0; c < 4; ++c) {
    if (a.at(x, y, c) != b.at(x, y, c)) {
      return false;
    }
  }
  return true;
}

// Calls check(x, y) for every pixel of every image of `frames`, with the image's index.
void forEachPixel(const Frames& frames, const std::function<void(std::size_t, int, int)>& check) {
  REQUIRE(frames.composite.size() == frames.volumeAlone.size());
  REQUIRE(frames.composite.size() == frames.boxesAlone.size());
  for (std::size_t i = 0; i < frames.composite.size(); ++i) {
    for (int y = 0; y < frames.composite[i].height; ++y) {
      for (int x = 0; x < frames.composite[i].width; ++x) {
        check(i, x, y);
      }
    }
  }
}

} // namespace

TEST_CASE("a box in front of a presented volume shows its own colour where it covers it", "[gl]") {
  renderer::GlContext context;
  const Displays displays("front");
  for (const protocols::DisplayDescription* display : displays.all()) {
    for (VolumeStyle style : {VolumeStyle::Mip, VolumeStyle::XRay}) {
      INFO(display->name() << ", style " << static_cast<int>(style));
      const Frames frames = presented(*display, style, {kBoxInFront});
      std::vector<int> boxPixels(frames.composite.size(), 0);
      std::vector<int> volumePixels(frames.composite.size(), 0);
      forEachPixel(frames, [&](std::size_t i, int x, int y) {
        INFO("image " << i << " pixel " << x << ", " << y);
        if (!isBlack(frames.boxesAlone[i], x, y)) {
          REQUIRE(samePixel(frames.composite[i], frames.boxesAlone[i], x, y));
          ++boxPixels[i];
        } else {
          REQUIRE(samePixel(frames.composite[i], frames.volumeAlone[i], x, y));
          volumePixels[i] += isBlack(frames.volumeAlone[i], x, y) ? 0 : 1;
        }
      });
      for (std::size_t i = 0; i < frames.composite.size(); ++i) {
        INFO("image " << i);
        CHECK(boxPixels[i] > 20);
        CHECK(volumePixels[i] > 100);
      }
    }
  }
}

namespace {

// MIP over the box behind: the maximum, white with its value as opacity, composited over the
// box's colour; where the volume lies over the box every channel lies between the two.
// Returns the pixels where it does.
int checkMipOverWall(const Frames& frames) {
  int between = 0;
  forEachPixel(frames, [&](std::size_t i, int x, int y) {
    const Image8& volume = frames.volumeAlone[i];
    const Image8& wall = frames.boxesAlone[i];
    const double opacity = volume.at(x, y, 0) / 255.0;
    INFO("image " << i << " pixel " << x << ", " << y << " opacity " << opacity);
    for (int c = 0; c < 3; ++c) {
      const double expected = volume.at(x, y, c) + (1.0 - opacity) * wall.at(x, y, c);
      REQUIRE(std::abs(frames.composite[i].at(x, y, c) - expected) <= 1.5);
    }
    if (opacity > 0.25) {
      for (int c = 0; c < 3; ++c) {
        REQUIRE(frames.composite[i].at(x, y, c) > wall.at(x, y, c));
        REQUIRE(frames.composite[i].at(x, y, c) < 255);
      }
      ++between;
    }
  });
  return between;
}

// X-ray over the box behind: emission without absorption adds to the box's colour. Returns
// the pixels the volume brightens.
int checkXRayOverWall(const Frames& frames) {
  int brighter = 0;
  forEachPixel(frames, [&](std::size_t i, int x, int y) {
    INFO("image " << i << " pixel " << x << ", " << y);
    for (int c = 0; c < 3; ++c) {
      const int expected =
          std::min(255, frames.volumeAlone[i].at(x, y, c) + frames.boxesAlone[i].at(x, y, c));
      REQUIRE(std::abs(frames.composite[i].at(x, y, c) - expected) <= 1);
    }
    brighter += frames.volumeAlone[i].at(x, y, 0) > 25 ? 1 : 0;
  });
  return brighter;
}

} // namespace

TEST_CASE("a box behind a presented volume is seen through it", "[gl]") {
  renderer::GlContext context;
  const Displays displays("behind");
  for (const protocols::DisplayDescription* display : displays.all()) {
    INFO(display->name());
    const Frames mip = presented(*display, VolumeStyle::Mip, {kWallBehind});
    const int mipBetween = checkMipOverWall(mip);
    CHECK(mipBetween > 100 * static_cast<int>(mip.composite.size()));
    const Frames xray = presented(*display, VolumeStyle::XRay, {kWallBehind});
    const int xrayBrighter = checkXRayOverWall(xray);
    CHECK(xrayBrighter > 100 * static_cast<int>(xray.composite.size()));
  }
}

TEST_CASE("volume-only and geometry-only trials are presented as each renderer draws them alone",
          "[gl]") {
  renderer::GlContext context;
  const Displays displays("alone");
  renderer::VolumeRaycaster raycaster;
  raycaster.setVolume(uniformCube());
  renderer::RaycastOptions options; // the presenter's: white × value MIP, unshaded
  options.mode = renderer::CompositingMode::Mip;
  options.classification = renderer::Classification::WhiteTimesValue;
  options.lighting.enabled = false;
  raycaster.setOptions(options);
  stimuli::Scene boxes;
  boxes.boxes = {kBoxInFront, kWallBehind};
  for (const protocols::DisplayDescription* display : displays.all()) {
    INFO(display->name());
    std::vector<Image8> volumeExpected;
    std::vector<Image8> boxesExpected;
    if (const auto* lightField = display->lightField()) {
      renderer::VolumeLightFieldRenderer volumeRenderer(*lightField);
      volumeExpected = volumeRenderer.render(raycaster, {}).views;
      boxesExpected = renderer::renderLightField(*lightField, boxes).views;
    } else if (const auto* stereo = display->stereoMonitor()) {
      const renderer::StereoFrame volume = renderer::renderVolumeStereo(raycaster, *stereo);
      const renderer::StereoFrame geometry = renderer::renderStereo(*stereo, boxes);
      volumeExpected = {volume.left, volume.right};
      boxesExpected = {geometry.left, geometry.right};
    } else {
      volumeExpected = {renderer::renderVolumeMonitor(raycaster, *display->monitor2d())};
      boxesExpected = {renderer::renderMonitor(*display->monitor2d(), boxes)};
    }
    DisplayPresenter presenter(*display);
    // A trial with both first: what it leaves behind must not reach the trials after it.
    presenter.setTrial(trialOf(VolumeStyle::Mip, true, boxes.boxes));
    presenter.render(0.0);
    presenter.setTrial(trialOf(VolumeStyle::Mip, true, {}));
    const std::vector<Image8> volumeShown = imagesOf(presenter.render(0.0));
    presenter.setTrial(trialOf(VolumeStyle::Mip, false, boxes.boxes));
    const std::vector<Image8> boxesShown = imagesOf(presenter.render(0.0));
    REQUIRE(volumeShown.size() == volumeExpected.size());
    for (std::size_t i = 0; i < volumeShown.size(); ++i) {
      INFO("image " << i);
      CHECK(volumeShown[i].pixels == volumeExpected[i].pixels);
      CHECK(boxesShown[i].pixels == boxesExpected[i].pixels);
    }
  }
}
