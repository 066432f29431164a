#include "depthcue/experiments/controllers/rotating_cylinder.hpp"

#include "controller_support.hpp"

#include "depthcue/stimuli/cylinder_volume.hpp"

namespace depthcue::experiments {

namespace {

using protocols::IntegerRange;
using protocols::NumberRange;

// Experiment 1 of the study: a noise-filled cylinder, drawn depth-obliviously (X-ray or MIP),
// spins left or right; only stereopsis and motion parallax tell which way.
class RotatingCylinder final : public Controller {
public:
  RotatingCylinder()
      : Controller(rotatingCylinderInfo(),
                   {
                       {.name = "volumeSize",
                        .type = ParameterType::Integer,
                        .integerRange = IntegerRange::between(8, 512),
                        .defaultValue = "64",
                        .unit = "voxels",
                        .description = "edge n of the n³ noise grid"},
                       {.name = "radius",
                        .realRange = {0.0, 0.5, true, false},
                        .defaultValue = "0.4",
                        .description = "cylinder radius, fraction of the cube's edge"},
                       {.name = "height",
                        .realRange = {0.0, 1.0, true, false},
                        .defaultValue = "0.8",
                        .description = "cylinder length, fraction of the cube's edge"},
                       {.name = "noiseFrequency",
                        .realRange = NumberRange::positive(),
                        .defaultValue = "8",
                        .description = "noise lattice cells across one edge"},
                       {.name = "contrast",
                        .realRange = NumberRange::positive(),
                        .defaultValue = "1",
                        .description = "noise contrast"},
                       {.name = "edgeMm",
                        .realRange = NumberRange::positive(),
                        .defaultValue = "100",
                        .unit = "mm",
                        .description = "physical edge of the volume's cube"},
                       {.name = "speedDegPerS",
                        .realRange = NumberRange::positive(),
                        .required = true,
                        .unit = "deg/s",
                        .description = "fixed rotation speed"},
                       {.name = "rendering",
                        .type = ParameterType::Text,
                        .choices = {"xray", "mip"},
                        .defaultValue = "xray",
                        .description = "depth-oblivious compositing: X-ray sum or MIP"},
                       {.name = "xrayScalePerMm",
                        .realRange = NumberRange::positive(),
                        .defaultValue = "0.01",
                        .unit = "1/mm",
                        .description = "X-ray weight of one mm of value-1 material"},
                   }) {}

private:
  void doConfigure() override {
    detail::requireKeyResponses(protocol(), info().id, {"left", "right"});
  }

  PreparedTrial doPrepare(const TrialSpec& spec) const override {
    stimuli::CylinderParams params;
    params.size = detail::specInt(spec, "volumeSize");
    params.radius = detail::specReal(spec, "radius");
    params.height = detail::specReal(spec, "height");
    params.frequency = detail::specReal(spec, "noiseFrequency");
    params.contrast = detail::specReal(spec, "contrast");
    params.edgeMm = detail::specReal(spec, "edgeMm");
    params.seed = spec.seed;
    stimuli::CylinderStimulus stimulus =
        stimuli::makeCylinderStimulus(params, detail::specReal(spec, "speedDegPerS"));
    PreparedTrial trial;
    trial.scene = std::move(stimulus.scene);
    trial.volumeStyle =
        detail::specText(spec, "rendering") == "mip" ? VolumeStyle::Mip : VolumeStyle::XRay;
    trial.xrayScalePerMm = detail::specReal(spec, "xrayScalePerMm");
    trial.expected = stimuli::rotationDirectionName(stimulus.direction);
    return trial;
  }

  Score doScore(const PreparedTrial& trial, const Answer& answer) const override {
    return {answer.response == trial.expected, std::nullopt};
  }
};

} // namespace

const ControllerInfo& rotatingCylinderInfo() {
  static const ControllerInfo info{"rotating-cylinder", "Rotating cylinder", 1,
                                   "which way a depth-obliviously rendered cylinder spins"};
  return info;
}

std::unique_ptr<Controller> makeRotatingCylinderController() {
  return std::make_unique<RotatingCylinder>();
}

} // namespace depthcue::experiments
