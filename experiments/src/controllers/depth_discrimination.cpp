#include "depthcue/experiments/controllers/depth_discrimination.hpp"

#include "controller_support.hpp"

#include "depthcue/stimuli/rectangle_pair.hpp"

#include <numbers>

namespace depthcue::experiments {

namespace {

using protocols::NumberRange;

// Experiment 3 of the study: which of two rectangles is in front; size is compensated so
// only depth cues (motion parallax on the light field) tell.
class DepthDiscrimination final : public Controller {
public:
  DepthDiscrimination()
      : Controller(depthDiscriminationInfo(),
                   {
                       {.name = "baseSizeMm",
                        .realRange = NumberRange::positive(),
                        .required = true,
                        .unit = "mm",
                        .description = "width a of the front rectangle"},
                       {.name = "aspect",
                        .realRange = NumberRange::positive(),
                        .defaultValue = "1",
                        .description = "height / width of both rectangles"},
                       {.name = "viewingDistanceMm",
                        .realRange = NumberRange::positive(),
                        .unit = "mm",
                        .description = "N in b = a + a d / N; default: the light field's "
                                       "design viewer distance or the monitor's viewing "
                                       "distance"},
                       {.name = "depthMm",
                        .realRange = NumberRange::atLeast(0.0),
                        .required = true,
                        .unit = "mm",
                        .description = "depth difference d (the stimulus level: a factor or "
                                       "an adaptive track)",
                        .drivable = true},
                       {.name = "frontZMm",
                        .defaultValue = "0",
                        .unit = "mm",
                        .description = "z of the front rectangle (0: on the screen)"},
                       {.name = "marginMm",
                        .realRange = NumberRange::atLeast(0.0),
                        .defaultValue = "20",
                        .unit = "mm",
                        .description = "gap beyond the no-overlap bound"},
                       {.name = "fieldOfViewDeg",
                        .realRange = NumberRange::openInterval(0.0, 180.0),
                        .unit = "deg",
                        .description = "θ of the no-overlap bound; default: the light "
                                       "field's field of view, 50 otherwise"},
                       {.name = "compensateSize",
                        .type = ParameterType::Flag,
                        .defaultValue = "true",
                        .description = "enlarge the back rectangle so both subtend one angle"},
                   }) {}

private:
  void doConfigure() override {
    detail::requireKeyResponses(protocol(), info().id, {"left", "right"});
  }

  std::optional<std::string> doDerivedValue(std::string_view name) const override {
    const protocols::DisplayDescription& display = protocol().display();
    if (name == "viewingDistanceMm") {
      if (const auto* lf = display.lightField()) {
        return specNumber(lf->viewer.zMm);
      }
      if (const auto* m = display.monitor2d()) {
        return specNumber(m->viewingDistanceMm);
      }
      if (const auto* s = display.stereoMonitor()) {
        return specNumber(s->monitor.viewingDistanceMm);
      }
    }
    if (name == "fieldOfViewDeg") {
      if (const auto* lf = display.lightField()) {
        return specNumber(lf->fieldOfViewRad * 180.0 / std::numbers::pi);
      }
      return specNumber(50.0);
    }
    return std::nullopt;
  }

  PreparedTrial doPrepare(const TrialSpec& spec) const override {
    stimuli::RectanglePairParams params;
    params.baseSizeMm = detail::specReal(spec, "baseSizeMm");
    params.aspect = detail::specReal(spec, "aspect");
    params.viewingDistanceMm = detail::specReal(spec, "viewingDistanceMm");
    params.depthMm = detail::specReal(spec, "depthMm");
    params.frontZMm = detail::specReal(spec, "frontZMm");
    params.marginMm = detail::specReal(spec, "marginMm");
    params.fieldOfViewDeg = detail::specReal(spec, "fieldOfViewDeg");
    params.compensateSize = detail::specFlag(spec, "compensateSize");
    params.seed = spec.seed;
    stimuli::RectanglePair pair = stimuli::makeRectanglePair(params);
    PreparedTrial trial;
    trial.scene = std::move(pair.scene);
    trial.expected = stimuli::sideName(pair.frontSide);
    trial.stimulusLevel = params.depthMm;
    return trial;
  }

  Score doScore(const PreparedTrial& trial, const Answer& answer) const override {
    return {answer.response == trial.expected, std::nullopt};
  }
};

} // namespace

const ControllerInfo& depthDiscriminationInfo() {
  static const ControllerInfo info{"depth-discrimination", "Depth discrimination", 1,
                                   "which of two size-compensated rectangles is in front"};
  return info;
}

std::unique_ptr<Controller> makeDepthDiscriminationController() {
  return std::make_unique<DepthDiscrimination>();
}

} // namespace depthcue::experiments
