#pragma once

// Comparing a rendered image with the one it should equal, for the renderer's image tests.
// On a mismatch the expected image, the actual one and a diff are written as PNG into a
// folder of their own under the build tree (build/<type>/tests/image-failures/<name>/; the
// expected images are rendered by the tests themselves, none is a file in the source tree)
// and the failing check prints their paths:
//
//   CHECK(depthcue::test::imagesMatch(actual, expected, "raycast-jitter-repeat"));

#include "depthcue/renderer/image.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>

namespace depthcue::test {

// Where failing image tests leave their images (set by tests/CMakeLists.txt).
inline std::filesystem::path imageFailureFolder() {
#ifdef DEPTHCUE_TEST_IMAGE_FAILURE_DIR
  return DEPTHCUE_TEST_IMAGE_FAILURE_DIR;
#else
  return std::filesystem::temp_directory_path() / "depthcue-image-failures";
#endif
}

namespace detail {

// An 8-bit copy that a PNG viewer shows: 16-bit samples by their high byte, float samples
// scaled so that `floatWhite` is white (renders in physical units exceed 1).
template <typename T>
renderer::Image8 viewable(const renderer::Image<T>& image, double floatWhite) {
  renderer::Image8 out(image.width, image.height, image.channels);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    double v = static_cast<double>(image.pixels[i]);
    if constexpr (std::is_floating_point_v<T>) {
      v = std::isfinite(v) ? 255.0 * v / floatWhite : 255.0;
    } else if constexpr (sizeof(T) == 2) {
      v /= 257.0;
    }
    out.pixels[i] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
  }
  return out;
}

template <typename T>
double largestSample(const renderer::Image<T>& image) {
  double largest = 0.0;
  for (const T v : image.pixels) {
    if (std::isfinite(static_cast<double>(v))) {
      largest = std::max(largest, static_cast<double>(v));
    }
  }
  return largest;
}

} // namespace detail

// The largest difference of any sample of the two images; infinite when their sizes or
// channel counts differ.
template <typename T>
double largestDifference(const renderer::Image<T>& a, const renderer::Image<T>& b) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
    return std::numeric_limits<double>::infinity();
  }
  double largest = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const double d = std::abs(static_cast<double>(a.pixels[i]) - static_cast<double>(b.pixels[i]));
    largest = std::max(largest, std::isnan(d) ? std::numeric_limits<double>::infinity() : d);
  }
  return largest;
}

// Writes expected.png, actual.png and diff.png (black where the images agree within
// `tolerance`, red scaled by the difference where they do not, over a dim copy of the expected
// image) into imageFailureFolder()/<name>/; returns a line naming the difference and the files.
template <typename T>
std::string saveImageFailure(const renderer::Image<T>& actual, const renderer::Image<T>& expected,
                             const std::string& name, double tolerance = 0.0) {
  namespace fs = std::filesystem;
  const fs::path folder = imageFailureFolder() / name;
  fs::create_directories(folder);
  const double white =
      std::max({1.0, detail::largestSample(actual), detail::largestSample(expected)});
  const renderer::Image8 shownActual = detail::viewable(actual, white);
  const renderer::Image8 shownExpected = detail::viewable(expected, white);
  renderer::writePng(folder / "expected.png", shownExpected);
  renderer::writePng(folder / "actual.png", shownActual);
  std::string report;
  if (actual.width != expected.width || actual.height != expected.height ||
      actual.channels != expected.channels) {
    report = "image " + name + ": actual is " + std::to_string(actual.width) + "x" +
             std::to_string(actual.height) + "x" + std::to_string(actual.channels) + ", expected " +
             std::to_string(expected.width) + "x" + std::to_string(expected.height) + "x" +
             std::to_string(expected.channels);
  } else {
    const double worst = largestDifference(actual, expected);
    renderer::Image8 diff(actual.width, actual.height, 3);
    std::size_t differing = 0;
    for (int y = 0; y < actual.height; ++y) {
      for (int x = 0; x < actual.width; ++x) {
        double d = 0.0;
        double grey = 0.0;
        for (int c = 0; c < actual.channels; ++c) {
          d = std::max(d, std::abs(static_cast<double>(actual.at(x, y, c)) -
                                   static_cast<double>(expected.at(x, y, c))));
          grey = std::max(grey, static_cast<double>(shownExpected.at(x, y, c)));
        }
        const bool differs = !(d <= tolerance);
        differing += differs ? 1 : 0;
        const double share = std::isfinite(worst) && worst > 0.0 ? d / worst : 1.0;
        diff.at(x, y, 0) = differs ? static_cast<std::uint8_t>(std::lround(128.0 + 127.0 * share))
                                   : static_cast<std::uint8_t>(grey / 4.0);
        diff.at(x, y, 1) = differs ? 0 : static_cast<std::uint8_t>(grey / 4.0);
        diff.at(x, y, 2) = differs ? 0 : static_cast<std::uint8_t>(grey / 4.0);
      }
    }
    renderer::writePng(folder / "diff.png", diff);
    std::ostringstream line;
    line << "image " << name << ": " << differing << " of "
         << static_cast<std::size_t>(actual.width) * actual.height << " pixels differ by more than "
         << tolerance << " (largest " << worst
         << ")\n  diff:     " << (folder / "diff.png").string();
    report = line.str();
  }
  report += "\n  actual:   " + (folder / "actual.png").string() +
            "\n  expected: " + (folder / "expected.png").string();
  return report;
}

// True when every sample of `actual` is within `tolerance` of `expected`. Otherwise saves the
// three images (saveImageFailure) and attaches their paths to the next assertion, the
// CHECK(imagesMatch(...)) that then fails.
template <typename T>
bool imagesMatch(const renderer::Image<T>& actual, const renderer::Image<T>& expected,
                 const std::string& name, double tolerance = 0.0) {
  if (largestDifference(actual, expected) <= tolerance) {
    return true;
  }
  UNSCOPED_INFO(saveImageFailure(actual, expected, name, tolerance));
  return false;
}

} // namespace depthcue::test
