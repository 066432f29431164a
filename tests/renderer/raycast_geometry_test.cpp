// A volume and scene geometry in one image (VolumeRaycaster's geometry layer through
// volume_display.hpp): opaque geometry in front hides the volume, a volume in front is
// composited over the geometry, rays stop at the geometry's depth, and where only one of the
// two is seen the pixels are those of it alone, exactly. Held to the renders of each alone
// and to Beer-Lambert-style path lengths, on the 2D monitor and every light-field view.
#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/display_renderer.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/renderer/volume_display.hpp"
#include "raycast_fixtures.hpp"

#include "image_compare.hpp"
#include "small_displays.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

using namespace depthcue;
using namespace depthcue::renderer;
using namespace depthcue::test;

namespace {

// 96 x 54 px (5.5 mm per pixel) viewed from 600 mm: the slab below covers some 500 pixels.
const char* const kMonitorXml = R"(<depthcue-display version="1" kind="monitor-2d" name="m">
  <screen widthMm="531.36" heightMm="298.89" widthPx="96" heightPx="54" refreshHz="60"/>
  <viewing distanceMm="600" projection="perspective"/>
</depthcue-display>)";

const char* const kLightFieldXml = test::kSmallLightFieldXml;

protocols::DisplayDescription parsed(const char* xml) {
  return protocols::parseDisplay(xml, "test.xml", ".");
}

// A slab of uniform value 1, kSlabWidthMm x kSlabHeightMm across, between z = -20 and +20 mm.
constexpr double kSlabWidthMm = 120.0;
constexpr double kSlabHeightMm = 90.0;
constexpr double kSlabFrontZMm = 20.0;
stimuli::VolumeInstance uniformSlab() {
  return volumeOf({60, 45, 20}, {2.0, 2.0, 2.0}, [](const glm::dvec3&) { return 1.0f; });
}

// A box whose front face lies at frontZMm.
stimuli::Scene boxScene(double frontZMm, double depthMm, double widthMm, double heightMm,
                        glm::vec4 colour) {
  stimuli::Scene scene;
  scene.kind = "test";
  stimuli::Box box;
  box.centreMm = {0.0, 0.0, frontZMm - depthMm / 2};
  box.sizeMm = {widthMm, heightMm, depthMm};
  box.colour = colour;
  scene.boxes.push_back(box);
  return scene;
}

// A 100 mm deep wall that covers every view of both displays.
stimuli::Scene wallBehind(double frontZMm, glm::vec4 colour) {
  return boxScene(frontZMm, 100.0, 1000.0, 800.0, colour);
}

// A box wholly in front of the slab (z from 50 to 70 mm), smaller than it across.
stimuli::Scene boxInFront() {
  return boxScene(70.0, 20.0, 60.0, 40.0, {0.1f, 0.3f, 0.9f, 1.0f});
}

// The uniform slab in semi-transparent DVR: 40 mm of it leave about 45 % of what lies behind.
void useTranslucentSlab(VolumeRaycaster& raycaster) {
  raycaster.setVolume(uniformSlab());
  RaycastOptions options;
  options.mode = CompositingMode::Dvr;
  options.lighting.enabled = false;
  options.stepVoxels = 0.25;
  raycaster.setOptions(options);
  TransferFunction function;
  function.points = {{0.0, {0.2, 0.8, 0.4, 0.04}}, {1.0, {0.2, 0.8, 0.4, 0.04}}};
  raycaster.setTransferFunction(function);
}

// The scene's geometry as the 2D monitor's camera draws it (straight edges).
std::unique_ptr<GeometryRenderer> uploadedForCamera(const stimuli::Scene& scene) {
  auto geometry = std::make_unique<GeometryRenderer>();
  geometry->upload(buildGeometryMesh(scene, straightSegments()));
  return geometry;
}

bool samePixel(const Image8& a, const Image8& b, int x, int y) {
  for (int c = 0; c < 4; ++c) {
    if (a.at(x, y, c) != b.at(x, y, c)) {
      return false;
    }
  }
  return true;
}

struct BehindCounts {
  int composited = 0; // pixels where the volume lies over the wall
};

// Front-to-back "over": composite = volume + (1 - volume alpha) * wall, held within the 8-bit
// rounding of the three images (volume drawn alone over a transparent background).
BehindCounts checkVolumeOverWall(const Image8& composite, const Image8& volumeAlone,
                                 const Image8& wallAlone) {
  REQUIRE(composite.width == wallAlone.width);
  REQUIRE(composite.height == wallAlone.height);
  BehindCounts counts;
  for (int y = 0; y < composite.height; ++y) {
    for (int x = 0; x < composite.width; ++x) {
      const double transmittance = 1.0 - volumeAlone.at(x, y, 3) / 255.0;
      INFO("pixel " << x << ", " << y << " transmittance " << transmittance);
      for (int c = 0; c < 3; ++c) {
        const double expected = volumeAlone.at(x, y, c) + transmittance * wallAlone.at(x, y, c);
        REQUIRE(std::abs(composite.at(x, y, c) - expected) <= 1.5);
      }
      if (volumeAlone.at(x, y, 3) > 0) {
        ++counts.composited;
      }
    }
  }
  return counts;
}

struct FrontCounts {
  int boxPixels = 0;    // the box's colour, exactly
  int volumePixels = 0; // outside the box: the volume alone, exactly
};

// Where the opaque box is drawn the composite is the box alone; elsewhere the volume alone.
// Both were drawn over opaque black.
FrontCounts checkBoxHidesVolume(const Image8& composite, const Image8& volumeAlone,
                                const Image8& boxAlone) {
  FrontCounts counts;
  for (int y = 0; y < composite.height; ++y) {
    for (int x = 0; x < composite.width; ++x) {
      INFO("pixel " << x << ", " << y);
      const bool boxDrawn =
          boxAlone.at(x, y, 0) != 0 || boxAlone.at(x, y, 1) != 0 || boxAlone.at(x, y, 2) != 0;
      if (boxDrawn) {
        REQUIRE(samePixel(composite, boxAlone, x, y));
        ++counts.boxPixels;
      } else {
        REQUIRE(samePixel(composite, volumeAlone, x, y));
        if (volumeAlone.at(x, y, 1) > 0) {
          ++counts.volumePixels;
        }
      }
    }
  }
  return counts;
}

// X-ray of the uniform slab (value 1) over a black wall whose face is at z = 0, half way
// through it: each ray sums the value only over the slab's front half, a path of
// kSlabFrontZMm / |direction z| mm, within one step (the sample lattice) and 8-bit rounding.
struct HalfSlabCheck {
  double scalePerMm = 0.0;
  double stepMm = 0.0;
  int checked = 0;
  // `direction`: the ray's unit direction; `atFront`: where it enters the slab's front face.
  void pixel(const Image8& image, int x, int y, const glm::dvec3& direction,
             const glm::dvec3& atFront) {
    const glm::dvec3 atWall = atFront + direction * (kSlabFrontZMm / -direction.z);
    const double marginMm = 4.0; // clear of the slab's sides and their interpolated edges
    for (const glm::dvec3& p : {atFront, atWall}) {
      if (std::abs(p.x) > kSlabWidthMm / 2 - marginMm ||
          std::abs(p.y) > kSlabHeightMm / 2 - marginMm) {
        return;
      }
    }
    const double pathMm = kSlabFrontZMm / -direction.z;
    const double expected = 255.0 * scalePerMm * pathMm;
    const double tolerance = 255.0 * scalePerMm * stepMm + 1.0;
    INFO("pixel " << x << ", " << y << " path " << pathMm
                  << " mm: " << static_cast<int>(image.at(x, y, 0)) << " vs " << expected);
    REQUIRE(std::abs(image.at(x, y, 0) - expected) <= tolerance);
    ++checked;
  }
};

void useXRay(VolumeRaycaster& raycaster, double scalePerMm) {
  RaycastOptions options;
  options.mode = CompositingMode::XRay;
  options.classification = Classification::WhiteTimesValue;
  options.lighting.enabled = false;
  options.stepVoxels = 0.25;
  options.xrayScalePerMm = scalePerMm;
  raycaster.setOptions(options);
}

} // namespace

TEST_CASE("on the 2D monitor a box behind a volume shows through it, one in front hides it",
          "[gl]") {
  GlContext context;
  const protocols::DisplayDescription description = parsed(kMonitorXml);
  const protocols::MonitorDisplay& monitor = *description.monitor2d();
  VolumeRaycaster raycaster;
  useTranslucentSlab(raycaster);
  VolumeViewOptions transparent;
  transparent.frame = kTransparent;
  const Image8 volumeAlone = renderVolumeMonitor(raycaster, monitor, transparent);
  const Image8 volumeOnBlack = renderVolumeMonitor(raycaster, monitor);

  SECTION("behind: the volume is composited over the box") {
    const glm::vec4 colour(0.9f, 0.3f, 0.1f, 1.0f);
    const stimuli::Scene scene = wallBehind(-40.0, colour);
    const auto geometry = uploadedForCamera(scene);
    const Image8 composite = renderVolumeMonitor(raycaster, monitor, {}, geometry.get());
    const Image8 wallAlone = renderMonitor(monitor, scene);
    CHECK(checkVolumeOverWall(composite, volumeAlone, wallAlone).composited > 250);
    // At the centre each channel lies between the box's and the volume's own colour: the box
    // is seen through the volume, dimmed and tinted by it.
    const int cx = monitor.widthPx / 2;
    const int cy = monitor.heightPx / 2;
    CHECK(composite.at(cx, cy, 0) < wallAlone.at(cx, cy, 0)); // red: box 0.9, volume 0.2
    CHECK(composite.at(cx, cy, 0) > 0.2 * 255.0);
    CHECK(composite.at(cx, cy, 1) > wallAlone.at(cx, cy, 1)); // green: box 0.3, volume 0.8
    CHECK(composite.at(cx, cy, 1) < 0.8 * 255.0);
  }

  SECTION("in front: the opaque box hides the volume where it covers it") {
    const stimuli::Scene scene = boxInFront();
    const auto geometry = uploadedForCamera(scene);
    const Image8 composite = renderVolumeMonitor(raycaster, monitor, {}, geometry.get());
    const FrontCounts counts =
        checkBoxHidesVolume(composite, volumeOnBlack, renderMonitor(monitor, scene));
    CHECK(counts.boxPixels > 50);
    CHECK(counts.volumePixels > 150);
  }
}

TEST_CASE("on the 2D monitor the rays stop at the geometry's depth", "[gl]") {
  GlContext context;
  const protocols::DisplayDescription description = parsed(kMonitorXml);
  const protocols::MonitorDisplay& monitor = *description.monitor2d();
  VolumeRaycaster raycaster;
  raycaster.setVolume(uniformSlab());
  HalfSlabCheck check{0.01, 0.5, 0};
  useXRay(raycaster, check.scalePerMm);
  const auto geometry = uploadedForCamera(wallBehind(0.0, {0, 0, 0, 1}));
  const Image8 image = renderVolumeMonitor(raycaster, monitor, {}, geometry.get());
  const glm::dvec3 eye(0.0, 0.0, monitor.viewingDistanceMm);
  for (int y = 0; y < monitor.heightPx; ++y) {
    for (int x = 0; x < monitor.widthPx; ++x) {
      const glm::dvec3 onScreen(
          (x + 0.5) / monitor.widthPx * monitor.widthMm - monitor.widthMm / 2,
          monitor.heightMm / 2 - (y + 0.5) / monitor.heightPx * monitor.heightMm, 0.0);
      const glm::dvec3 direction = glm::normalize(onScreen - eye);
      check.pixel(image, x, y, direction,
                  eye + direction * ((kSlabFrontZMm - eye.z) / direction.z));
    }
  }
  CHECK(check.checked > 150);
}

TEST_CASE("in every light-field view a box behind a volume shows through it, one in front hides "
          "it, and rays stop at its depth",
          "[gl]") {
  GlContext context;
  const protocols::DisplayDescription description = parsed(kLightFieldXml);
  const protocols::LightFieldDisplay& display = *description.lightField();
  VolumeRaycaster raycaster;
  useTranslucentSlab(raycaster);
  VolumeLightFieldRenderer renderer(display);
  const LightFieldFrame volumeAlone = renderer.render(raycaster, kTransparent);
  const LightFieldFrame volumeOnBlack = renderer.render(raycaster, {});
  REQUIRE(volumeAlone.views.size() == 3);

  SECTION("behind") {
    const stimuli::Scene scene = wallBehind(-40.0, {0.9f, 0.3f, 0.1f, 1.0f});
    renderer.setGeometry(scene);
    const LightFieldFrame composite = renderer.render(raycaster, {});
    const LightFieldFrame wallAlone = renderLightField(display, scene);
    for (std::size_t p = 0; p < composite.views.size(); ++p) {
      INFO("projector " << p);
      CHECK(checkVolumeOverWall(composite.views[p], volumeAlone.views[p], wallAlone.views[p])
                .composited > 1000);
    }
  }

  SECTION("in front") {
    const stimuli::Scene scene = boxInFront();
    renderer.setGeometry(scene);
    const LightFieldFrame composite = renderer.render(raycaster, {});
    const LightFieldFrame boxAlone = renderLightField(display, scene);
    for (std::size_t p = 0; p < composite.views.size(); ++p) {
      INFO("projector " << p);
      const FrontCounts counts =
          checkBoxHidesVolume(composite.views[p], volumeOnBlack.views[p], boxAlone.views[p]);
      CHECK(counts.boxPixels > 300);
      CHECK(counts.volumePixels > 1000);
    }
  }

  SECTION("rays stop at the geometry's depth") {
    HalfSlabCheck check{0.01, 0.5, 0};
    useXRay(raycaster, check.scalePerMm);
    renderer.setGeometry(wallBehind(0.0, {0, 0, 0, 1}));
    const LightFieldFrame frame = renderer.render(raycaster, {});
    for (int p = 0; p < static_cast<int>(frame.views.size()); ++p) {
      const LightFieldProjectionParams params = lightFieldProjectionParams(display, p);
      const Image8& view = frame.views[static_cast<std::size_t>(p)];
      const int before = check.checked;
      for (int y = 0; y < view.height; ++y) {
        for (int x = 0; x < view.width; ++x) {
          const glm::dvec2 ndc((x + 0.5) / view.width * 2.0 - 1.0,
                               1.0 - (y + 0.5) / view.height * 2.0);
          const LightFieldRay ray = lightFieldRay(params, screenPointFromNdc(params, ndc));
          check.pixel(view, x, y, ray.direction,
                      ray.originMm + ray.direction * (kSlabFrontZMm / ray.direction.z));
        }
      }
      INFO("projector " << p);
      CHECK(check.checked - before > 1000);
    }
  }

  SECTION("a scene without geometry leaves the volume alone") {
    renderer.setGeometry(wallBehind(-40.0, {0.9f, 0.3f, 0.1f, 1.0f}));
    renderer.setGeometry(stimuli::Scene{});
    const LightFieldFrame frame = renderer.render(raycaster, {});
    for (std::size_t p = 0; p < frame.views.size(); ++p) {
      CHECK(imagesMatch(frame.views[p], volumeOnBlack.views[p],
                        "raycast-geometry-none-view-" + std::to_string(p)));
    }
    CHECK(frame.framelets.size() == volumeOnBlack.framelets.size());
  }
}

TEST_CASE("a geometry layer asks for full-resolution rays", "[gl]") {
  GlContext context;
  const protocols::DisplayDescription description = parsed(kMonitorXml);
  VolumeRaycaster raycaster;
  raycaster.setVolume(uniformSlab());
  RaycastOptions options;
  options.resolutionScale = 0.5;
  raycaster.setOptions(options);
  const auto geometry = uploadedForCamera(wallBehind(-40.0, {1, 1, 1, 1}));
  CHECK_THROWS_AS(renderVolumeMonitor(raycaster, *description.monitor2d(), {}, geometry.get()),
                  InputError);
}
