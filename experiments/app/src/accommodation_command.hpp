#pragma once

// `depthcue display accommodation`: the focus-stack analysis over a grid of camera apertures
// and square depths, with repeated noisy exposures (accommodation_command.cpp).

#include "depthcue/app/command.hpp"

namespace depthcue::app {

int runDisplayAccommodation(Args& args, Streams& io);

extern const char* const kDisplayAccommodationUsage;

} // namespace depthcue::app
