#pragma once

#include "depthcue/experiments/controller.hpp"

#include <memory>

namespace depthcue::experiments {

const ControllerInfo& rotatingCylinderInfo();
std::unique_ptr<Controller> makeRotatingCylinderController();

} // namespace depthcue::experiments
