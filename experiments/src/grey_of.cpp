#include "depthcue/experiments/grey_of.hpp"

#include <cstddef>
#include <vector>

namespace depthcue::experiments {

namespace {

// Rec. 709 luma of an RGB(A) image, or its one channel, divided by `fullScale`.
template <typename T>
analysis::GreyImage lumaOf(const renderer::Image<T>& image, double fullScale) {
  analysis::GreyImage grey{
      image.width, image.height,
      std::vector<float>(static_cast<std::size_t>(image.width) * image.height)};
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double v =
          image.channels >= 3
              ? 0.2126 * image.at(x, y, 0) + 0.7152 * image.at(x, y, 1) + 0.0722 * image.at(x, y, 2)
              : static_cast<double>(image.at(x, y, 0));
      grey.pixels[static_cast<std::size_t>(y) * image.width + x] =
          static_cast<float>(v / fullScale);
    }
  }
  return grey;
}

} // namespace

analysis::GreyImage greyOf(const renderer::Image8& image) {
  return lumaOf(image, 255.0);
}

analysis::GreyImage greyOf(const renderer::ImageF& image) {
  return lumaOf(image, 1.0);
}

} // namespace depthcue::experiments
