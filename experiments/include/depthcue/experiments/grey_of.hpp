#pragma once

// Rendered and photographed images as the image analyses read them: one grey value a pixel.

#include "depthcue/analysis/grey_image.hpp"
#include "depthcue/renderer/image.hpp"

namespace depthcue::experiments {

// An image's grey values in [0, 1]: the luma of RGB (Rec. 709 weights), or its one channel
// (8-bit images divided by 255; float images as they are).
analysis::GreyImage greyOf(const renderer::Image8& image);
analysis::GreyImage greyOf(const renderer::ImageF& image);

} // namespace depthcue::experiments
