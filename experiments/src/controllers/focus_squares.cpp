#include "depthcue/experiments/controllers/focus_squares.hpp"

#include "controller_support.hpp"

#include "depthcue/stimuli/focus_squares.hpp"

#include <fmt/format.h>

namespace depthcue::experiments {

namespace {

using protocols::NumberRange;

// Experiment 2 of the study: wireframe squares at three depths, photographed at several
// camera focus settings. Nobody answers; the session saves the scene's images and records the
// focus setting the experimenter enters for each.
class FocusSquares final : public Controller {
public:
  FocusSquares()
      : Controller(focusSquaresInfo(),
                   {
                       {.name = "depthsMm",
                        .type = ParameterType::RealList,
                        .listCount = 3,
                        .defaultValue = "-60 0 60",
                        .unit = "mm",
                        .description = "z of the three squares of each collection"},
                       {.name = "sizesMm",
                        .type = ParameterType::RealList,
                        .realRange = NumberRange::positive(),
                        .listCount = 3,
                        .defaultValue = "30 60 90",
                        .unit = "mm",
                        .description = "edges of the three squares"},
                       {.name = "collectionXMm",
                        .type = ParameterType::RealList,
                        .listCount = 3,
                        .defaultValue = "-150 0 150",
                        .unit = "mm",
                        .description = "centre x of each collection"},
                       {.name = "collectionYMm",
                        .defaultValue = "0",
                        .unit = "mm",
                        .description = "centre y of every collection"},
                       {.name = "lineWidthMm",
                        .realRange = NumberRange::positive(),
                        .defaultValue = "1",
                        .unit = "mm",
                        .description = "line width of the squares"},
                       {.name = "markerSizeMm",
                        .realRange = NumberRange::atLeast(0.0),
                        .defaultValue = "20",
                        .unit = "mm",
                        .description = "edge of the four corner markers on the screen plane "
                                       "that analyze focus-stack locates photos by (0: none)"},
                   }) {}

private:
  // The camera settings the experimenter photographs at are labels of this factor.
  bool doAcceptsFactor(std::string_view name) const override { return name == "focusSetting"; }
  bool doAsksForAnswer() const override { return false; }
  // The photographs are the evidence: each trial's frame is saved under its focus setting.
  std::optional<std::string> doEvidenceImagesName(const TrialSpec& spec) const override {
    std::string setting = "setting";
    for (const auto& [factor, level] : spec.conditionLevels) {
      if (factor == "focusSetting") {
        setting = level;
      }
    }
    return fmt::format("trial_{:03d}_{}", spec.trialIndex, setting);
  }

  PreparedTrial doPrepare(const TrialSpec& spec) const override {
    stimuli::FocusSquaresParams params;
    const auto copy3 = [](const std::vector<double>& v, std::array<double, 3>& out) {
      for (std::size_t i = 0; i < 3; ++i) {
        out[i] = v[i];
      }
    };
    copy3(detail::specList(spec, "depthsMm"), params.depthsMm);
    copy3(detail::specList(spec, "sizesMm"), params.sizesMm);
    copy3(detail::specList(spec, "collectionXMm"), params.collectionXMm);
    params.collectionYMm = detail::specReal(spec, "collectionYMm");
    params.lineWidthMm = detail::specReal(spec, "lineWidthMm");
    params.markerSizeMm = detail::specReal(spec, "markerSizeMm");
    PreparedTrial trial;
    trial.scene = stimuli::makeFocusSquares(params);
    return trial;
  }

  Score doScore(const PreparedTrial&, const Answer&) const override { return {}; }
};

} // namespace

const ControllerInfo& focusSquaresInfo() {
  static const ControllerInfo info{"focus-squares", "Focus squares", 1,
                                   "squares at three depths, photographed at focus settings"};
  return info;
}

std::unique_ptr<Controller> makeFocusSquaresController() {
  return std::make_unique<FocusSquares>();
}

} // namespace depthcue::experiments
