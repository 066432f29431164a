#include "depthcue/experiments/controllers/branch_counting.hpp"

#include "controller_support.hpp"

#include "depthcue/core/parse_number.hpp"
#include "depthcue/stimuli/branch_structure.hpp"

#include <cmath>
#include <fmt/format.h>

namespace depthcue::experiments {

namespace {

using protocols::IntegerRange;
using protocols::NumberRange;

// The most segment-distance checks one trial's branch placement may need at worst; real
// placements stop far sooner, as a branch ends at its first vertex that finds no room (1000
// branches at the default distance place in under a second here). The study's 20 branches of up to
// 5 lines with 100 attempts need 1.44e6 at worst, and the largest branch count with the default
// lines and attempts 3.6e9.
constexpr double kMaxPlacementChecks = 4e9;

// Experiment 4 of the study: count the corners of the red-marked branch among 20.
class BranchCounting final : public Controller {
public:
  BranchCounting()
      : Controller(branchCountingInfo(),
                   {
                       // Upper bounds: placement grows with branches x lines x attempts
                       // and every line is checked against all placed ones; the study used
                       // 20 branches of 1 to 5 lines, and far fewer than these limits find
                       // no room at the default distance. Unbounded, a protocol could ask
                       // for 2^31 (an int overflow) or 10^9 (minutes of spinning).
                       {.name = "branches",
                        .type = ParameterType::Integer,
                        .integerRange = IntegerRange::between(1, 1000),
                        .defaultValue = "20",
                        .description = "number of branches B"},
                       {.name = "minLines",
                        .type = ParameterType::Integer,
                        .integerRange = IntegerRange::between(1, 100),
                        .defaultValue = "1",
                        .description = "fewest lines per branch"},
                       {.name = "maxLines",
                        .type = ParameterType::Integer,
                        .integerRange = IntegerRange::between(1, 100),
                        .defaultValue = "5",
                        .description = "most lines per branch (>= minLines)"},
                       {.name = "minDistance",
                        .realRange = {0.0, 1.7320508075688772, false, true},
                        .defaultValue = "0.05",
                        .description = "least distance between lines, unit-cube units"},
                       {.name = "maxAttemptsPerVertex",
                        .type = ParameterType::Integer,
                        .integerRange = IntegerRange::between(1, 100000),
                        .defaultValue = "100",
                        .description = "placement retries per vertex; attempts x (branches x "
                                       "(maxLines + 1))^2 must stay <= 4e9"},
                       {.name = "cubeEdgeMm",
                        .realRange = NumberRange::positive(),
                        .defaultValue = "200",
                        .unit = "mm",
                        .description = "edge of the cube the unit cube maps to"},
                       {.name = "vertexCubeMm",
                        .realRange = NumberRange::positive(),
                        .defaultValue = "4",
                        .unit = "mm",
                        .description = "edge of the small cube at each vertex"},
                       {.name = "lineWidthMm",
                        .realRange = NumberRange::positive(),
                        .defaultValue = "1",
                        .unit = "mm",
                        .description = "line width"},
                       {.name = "rotation",
                        .type = ParameterType::Text,
                        .choices = {"mouse", "none"},
                        .description = "mouse rotation of the scene; default: mouse on a 2D "
                                       "monitor, none otherwise"},
                   }) {}

private:
  void doConfigure() override {
    const auto integer = [this](std::string_view name, long long fallback, long long most = 100) {
      const protocols::RawParameter* raw = protocol().parameter(name);
      return raw != nullptr ? raw->integer(IntegerRange::between(1, most)) : fallback;
    };
    // Placement checks each attempt at a vertex against every line placed so far: at worst
    // attempts x (branches x (maxLines + 1))^2 distance checks a trial. Each parameter within
    // its range can still multiply to hours (1000 branches of 100 lines with 100 000 attempts:
    // about 10^15), so the product is bounded too, here where validate sees it.
    const double branches = static_cast<double>(integer("branches", 20, 1000));
    const double vertices = branches * static_cast<double>(integer("maxLines", 5) + 1);
    const auto attempts = integer("maxAttemptsPerVertex", 100, 100000);
    if (static_cast<double>(attempts) * vertices * vertices > kMaxPlacementChecks) {
      const protocols::RawParameter* raw = protocol().parameter("maxAttemptsPerVertex");
      const std::string location = raw != nullptr ? raw->location : protocol().experimentLocation();
      throw protocols::XmlError(fmt::format(
          "{}: parameter 'maxAttemptsPerVertex': {} attempts for up to {} vertices ({} branches "
          "of up to {} lines) may take {:.3g} distance checks a trial, more than the {:.3g} "
          "allowed; lower maxAttemptsPerVertex, branches or maxLines",
          location, attempts, vertices, branches, integer("maxLines", 5),
          static_cast<double>(attempts) * vertices * vertices, kMaxPlacementChecks));
    }
    if (integer("minLines", 1) > integer("maxLines", 5)) {
      const protocols::RawParameter* raw = protocol().parameter("maxLines");
      const std::string location = raw != nullptr ? raw->location : protocol().experimentLocation();
      throw protocols::XmlError(fmt::format("{}: parameter 'maxLines': must be >= minLines ({})",
                                            location, integer("minLines", 1)));
    }
    if (!protocol().responses().number || !protocol().responses().keys.empty()) {
      throw protocols::XmlError(fmt::format("{}: {} needs a number response (the corner count)",
                                            protocol().experimentLocation(), info().id));
    }
  }

  std::optional<std::string> doDerivedValue(std::string_view name) const override {
    if (name == "rotation") {
      return protocol().display().monitor2d() != nullptr ? "mouse" : "none";
    }
    return std::nullopt;
  }

  static stimuli::BranchParams branchParams(const TrialSpec& spec) {
    stimuli::BranchParams params;
    params.branches = detail::specInt(spec, "branches");
    params.minLines = detail::specInt(spec, "minLines");
    params.maxLines = detail::specInt(spec, "maxLines");
    params.minDistance = detail::specReal(spec, "minDistance");
    params.maxAttemptsPerVertex = detail::specInt(spec, "maxAttemptsPerVertex");
    params.seed = spec.seed;
    return params;
  }

  // Placement is what can fail (no room for the target branch), and it is cheap next to a
  // trial's rendering: every planned trial's structure is placed once before the session.
  void doCheckTrial(const TrialSpec& spec) const override {
    (void)stimuli::generateBranches(branchParams(spec));
  }

  PreparedTrial doPrepare(const TrialSpec& spec) const override {
    const stimuli::BranchStructure structure = stimuli::generateBranches(branchParams(spec));
    stimuli::BranchPlacement placement;
    placement.cubeEdgeMm = detail::specReal(spec, "cubeEdgeMm");
    placement.vertexCubeMm = detail::specReal(spec, "vertexCubeMm");
    placement.lineWidthMm = detail::specReal(spec, "lineWidthMm");
    PreparedTrial trial;
    trial.scene = stimuli::branchScene(structure, placement);
    trial.expectedNumber = structure.truthCorners;
    trial.expected = std::to_string(structure.truthCorners);
    return trial;
  }

  Score doScore(const PreparedTrial& trial, const Answer& answer) const override {
    const long long count = parseInteger(answer.response).value_or(0); // checked by score()
    const long long truth = *trial.expectedNumber;
    return {count == truth, static_cast<double>(std::llabs(count - truth))};
  }
};

} // namespace

const ControllerInfo& branchCountingInfo() {
  static const ControllerInfo info{"branch-counting", "Branch counting", 1,
                                   "count the corners of the marked branch"};
  return info;
}

std::unique_ptr<Controller> makeBranchCountingController() {
  return std::make_unique<BranchCounting>();
}

} // namespace depthcue::experiments
