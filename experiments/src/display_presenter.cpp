#include "depthcue/experiments/display_presenter.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/renderer/volume_display.hpp"

#include <fmt/format.h>

namespace depthcue::experiments {

struct DisplayPresenter::State {
  const protocols::DisplayDescription& display;
  renderer::RenderOptions options;
  std::unique_ptr<renderer::LightFieldRenderer> geometryLightField;
  std::unique_ptr<renderer::VolumeLightFieldRenderer> volumeLightField;
  std::unique_ptr<renderer::CameraRenderer> geometryCamera; // 2D and stereo monitors
  std::unique_ptr<renderer::VolumeRaycaster> raycaster;
  // 2D and stereo monitors: the geometry of a scene that has a volume too, drawn under it
  // (the light field's VolumeLightFieldRenderer holds its own).
  std::unique_ptr<renderer::GeometryRenderer> geometryUnderVolume;
  bool hasVolume = false;
  bool hasGeometryUnderVolume = false;

  void setVolumeTrial(const PreparedTrial& trial);
  void setGeometryUnderVolume(const stimuli::Scene& scene);
};

DisplayPresenter::DisplayPresenter(const protocols::DisplayDescription& display)
    : state_(std::make_unique<State>(State{display, {}, {}, {}, {}, {}, {}, false, false})) {}

DisplayPresenter::~DisplayPresenter() = default;

void DisplayPresenter::State::setVolumeTrial(const PreparedTrial& trial) {
  if (trial.scene.volumes.size() > 1) {
    throw InputError(fmt::format("a trial's scene holds {} volumes; the session draws one",
                                 trial.scene.volumes.size()));
  }
  if (!raycaster) {
    raycaster = std::make_unique<renderer::VolumeRaycaster>();
  }
  raycaster->setVolume(trial.scene.volumes.front());
  renderer::RaycastOptions raycast;
  // The cylinder test is depth-oblivious: white × value, no transfer function, no shading.
  raycast.mode = trial.volumeStyle == VolumeStyle::Mip ? renderer::CompositingMode::Mip
                                                       : renderer::CompositingMode::XRay;
  raycast.classification = renderer::Classification::WhiteTimesValue;
  raycast.xrayScalePerMm = trial.xrayScalePerMm;
  raycast.lighting.enabled = false;
  raycaster->setOptions(raycast);
  raycaster->prepare();
  if (const auto* lightField = display.lightField()) {
    if (!volumeLightField) {
      volumeLightField = std::make_unique<renderer::VolumeLightFieldRenderer>(*lightField);
    }
    volumeLightField->setGeometry(trial.scene); // none: the volume alone, as before
  } else {
    setGeometryUnderVolume(trial.scene);
  }
}

// Geometry-free scenes draw no layer at all, so a volume alone renders as it always has.
void DisplayPresenter::State::setGeometryUnderVolume(const stimuli::Scene& scene) {
  const renderer::GeometryMesh mesh =
      renderer::buildGeometryMesh(scene, renderer::straightSegments());
  hasGeometryUnderVolume = !mesh.lineVertices.empty() || !mesh.triangleVertices.empty();
  if (!hasGeometryUnderVolume) {
    return;
  }
  if (!geometryUnderVolume) {
    geometryUnderVolume = std::make_unique<renderer::GeometryRenderer>();
  }
  geometryUnderVolume->upload(mesh);
}

void DisplayPresenter::setTrial(const PreparedTrial& trial) {
  State& s = *state_;
  s.hasVolume = !trial.scene.volumes.empty();
  if (s.hasVolume) {
    s.setVolumeTrial(trial);
  } else if (const auto* lightField = s.display.lightField()) {
    if (!s.geometryLightField) {
      s.geometryLightField = std::make_unique<renderer::LightFieldRenderer>(*lightField, s.options);
    }
    s.geometryLightField->setScene(trial.scene);
  } else {
    // Programs and target are made once per session; each trial only uploads its scene.
    if (!s.geometryCamera) {
      const auto* monitor = s.display.monitor2d() != nullptr ? s.display.monitor2d()
                                                             : &s.display.stereoMonitor()->monitor;
      s.geometryCamera = std::make_unique<renderer::CameraRenderer>(monitor->widthPx,
                                                                    monitor->heightPx, s.options);
    }
    s.geometryCamera->setScene(trial.scene);
  }
}

void DisplayPresenter::setOrbit(const renderer::OrbitRotation& orbit) {
  State& s = *state_;
  s.options.orbit = orbit;
  if (s.geometryCamera) {
    s.geometryCamera->setOrbit(orbit);
  }
}

PresentedFrame DisplayPresenter::render(double timeS) {
  State& s = *state_;
  PresentedFrame frame;
  if (s.hasVolume) {
    renderer::VolumeViewOptions view;
    view.frame.timeS = timeS;
    view.orbit = s.options.orbit;
    if (s.display.lightField() != nullptr) {
      frame.lightField = s.volumeLightField->render(*s.raycaster, view.frame);
    } else {
      const renderer::GeometryRenderer* geometry =
          s.hasGeometryUnderVolume ? s.geometryUnderVolume.get() : nullptr;
      if (const auto* monitor = s.display.monitor2d()) {
        frame.monitor = renderer::renderVolumeMonitor(*s.raycaster, *monitor, view, geometry);
      } else if (const auto* stereo = s.display.stereoMonitor()) {
        frame.stereo = renderer::renderVolumeStereo(*s.raycaster, *stereo, view, geometry);
      }
    }
    return frame;
  }
  // Geometry scenes are static: every frame of the exposure is the same (the headless
  // presenter draws one a trial; the subject window draws each, its orbit may turn).
  if (s.display.lightField() != nullptr) {
    frame.lightField = s.geometryLightField->render();
  } else if (const auto* monitor = s.display.monitor2d()) {
    frame.monitor = s.geometryCamera->renderMonitor(*monitor);
  } else if (const auto* stereo = s.display.stereoMonitor()) {
    frame.stereo = s.geometryCamera->renderStereo(*stereo);
  }
  return frame;
}

} // namespace depthcue::experiments
