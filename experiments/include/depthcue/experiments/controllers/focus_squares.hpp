#pragma once

#include "depthcue/experiments/controller.hpp"

#include <memory>

namespace depthcue::experiments {

const ControllerInfo& focusSquaresInfo();
std::unique_ptr<Controller> makeFocusSquaresController();

} // namespace depthcue::experiments
