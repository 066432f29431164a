#include "depthcue/experiments/controller.hpp"
#include "depthcue/experiments/controllers/branch_counting.hpp"
#include "depthcue/experiments/controllers/depth_discrimination.hpp"
#include "depthcue/experiments/controllers/focus_squares.hpp"
#include "depthcue/experiments/controllers/rotating_cylinder.hpp"

#include "depthcue/core/error.hpp"

#include <fmt/format.h>
#include <vector>

namespace depthcue::experiments {

std::span<const ControllerEntry> controllerRegistry() {
  // The one readable list of built-in controllers, in the order of the study's experiments.
  static const std::vector<ControllerEntry> list = {
      {rotatingCylinderInfo(), makeRotatingCylinderController},
      {focusSquaresInfo(), makeFocusSquaresController},
      {depthDiscriminationInfo(), makeDepthDiscriminationController},
      {branchCountingInfo(), makeBranchCountingController},
  };
  return list;
}

std::unique_ptr<Controller> makeController(std::string_view id) {
  std::string known;
  for (const ControllerEntry& entry : controllerRegistry()) {
    if (entry.info.id == id) {
      return entry.make();
    }
    known += fmt::format("{}{}", known.empty() ? "" : ", ", entry.info.id);
  }
  throw InputError(fmt::format("unknown experiment controller '{}' (known: {})", id, known));
}

} // namespace depthcue::experiments
