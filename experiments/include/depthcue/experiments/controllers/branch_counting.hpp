#pragma once

#include "depthcue/experiments/controller.hpp"

#include <memory>

namespace depthcue::experiments {

const ControllerInfo& branchCountingInfo();
std::unique_ptr<Controller> makeBranchCountingController();

} // namespace depthcue::experiments
