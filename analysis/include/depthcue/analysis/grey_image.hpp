#pragma once

// The one image type of the image analyses (focus stacks, image-computable observers).

#include <cstddef>
#include <vector>

namespace depthcue::analysis {

// A grey image: row 0 at the top, x to the right, one value per pixel (any linear scale).
struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<float> pixels;

  float at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

} // namespace depthcue::analysis
