#pragma once

#include "depthcue/experiments/controller.hpp"

#include <memory>

namespace depthcue::experiments {

const ControllerInfo& depthDiscriminationInfo();
std::unique_ptr<Controller> makeDepthDiscriminationController();

} // namespace depthcue::experiments
