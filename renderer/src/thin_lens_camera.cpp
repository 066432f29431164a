#include "depthcue/renderer/thin_lens_camera.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/renderer/display_renderer.hpp"
#include "depthcue/renderer/monitor_camera.hpp"

#include <cmath>
#include <fmt/format.h>

namespace depthcue::renderer {

namespace {

ImageF toFloat(const Image8& image) {
  ImageF out(image.width, image.height, image.channels);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    out.pixels[i] = static_cast<float>(image.pixels[i] / 255.0);
  }
  return out;
}

// Bilinear sample at continuous pixel coordinates (centres at +0.5), zero outside the image:
// the photograph's screen surround is dark, and edge pixels must not smear outward.
void addBilinear(const ImageF& image, double u, double v, double weight, double* rgba) {
  // Coordinates to a billionth of a pixel: the aperture centre's ray lands on its own pixel
  // centre up to rounding, and must read that pixel alone (a one-sample photograph is the
  // pinhole view, bit for bit).
  const double x = std::round(u * 1e9) / 1e9 - 0.5;
  const double y = std::round(v * 1e9) / 1e9 - 0.5;
  const double fx = std::floor(x);
  const double fy = std::floor(y);
  const int x0 = static_cast<int>(fx);
  const int y0 = static_cast<int>(fy);
  const double ax = x - fx;
  const double ay = y - fy;
  for (int dy = 0; dy <= 1; ++dy) {
    const int yy = y0 + dy;
    if (yy < 0 || yy >= image.height) {
      continue;
    }
    const double wy = dy == 0 ? 1.0 - ay : ay;
    for (int dx = 0; dx <= 1; ++dx) {
      const int xx = x0 + dx;
      if (xx < 0 || xx >= image.width) {
        continue;
      }
      const double w = weight * wy * (dx == 0 ? 1.0 - ax : ax);
      for (int c = 0; c < 4; ++c) {
        rgba[c] += w * image.at(xx, yy, c);
      }
    }
  }
}

} // namespace

std::vector<glm::dvec3> apertureSamples(const glm::dvec3& centreMm, double apertureMm,
                                        int samples) {
  if (samples < 1) {
    throw DomainError(fmt::format("aperture samples: {} must be at least 1", samples));
  }
  if (!(apertureMm >= 0.0) || !std::isfinite(apertureMm)) {
    throw DomainError(fmt::format("aperture: {} mm must be >= 0", apertureMm));
  }
  std::vector<glm::dvec3> points;
  if (samples == 1) {
    points.push_back(centreMm);
    return points;
  }
  const double radius = 0.5 * apertureMm;
  const double goldenAngle = M_PI * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < samples; ++k) {
    const double r = radius * std::sqrt((k + 0.5) / samples);
    const double a = k * goldenAngle;
    points.push_back(centreMm + glm::dvec3(r * std::cos(a), r * std::sin(a), 0.0));
  }
  return points;
}

ImageF shiftAndAddPhotograph(const ScreenViews& views, const glm::dvec3& centreMm, double focusMm) {
  if (views.images.empty() || views.images.size() != views.eyesMm.size()) {
    throw DomainError(fmt::format("photograph: {} images for {} aperture points",
                                  views.images.size(), views.eyesMm.size()));
  }
  const int w = views.images[0].width;
  const int h = views.images[0].height;
  for (const auto& image : views.images) {
    if (image.width != w || image.height != h || image.channels != 4) {
      throw DomainError("photograph: the eye images differ in size or are not RGBA");
    }
  }
  if (!(centreMm.z > 0.0) || !(focusMm > 0.0)) {
    throw DomainError(fmt::format("photograph: camera at z = {} mm with focus {} mm; both must be "
                                  "> 0",
                                  centreMm.z, focusMm));
  }
  const double focalPlaneZ = centreMm.z - focusMm;
  for (const auto& q : views.eyesMm) {
    if (!(q.z > focalPlaneZ) || !(q.z > 0.0)) {
      throw DomainError(fmt::format("photograph: an aperture point at z = {} mm is not in front of "
                                    "both the screen and the focal plane (z = {} mm)",
                                    q.z, focalPlaneZ));
    }
  }
  const protocols::ScreenRectMm& screen = views.screen;
  const double mmPerColumn = screen.widthMm() / w;
  const double mmPerRow = screen.heightMm() / h;
  const double sampleWeight = 1.0 / static_cast<double>(views.images.size());
  ImageF photo(w, h, 4);
  for (int row = 0; row < h; ++row) {
    for (int column = 0; column < w; ++column) {
      const glm::dvec3 s0{screen.leftMm + (column + 0.5) * mmPerColumn,
                          screen.topMm - (row + 0.5) * mmPerRow, 0.0};
      // P: the point of the focal plane on the line from the aperture centre through s0.
      const glm::dvec3 p = centreMm + (s0 - centreMm) * (focusMm / centreMm.z);
      double rgba[4] = {0.0, 0.0, 0.0, 0.0};
      for (std::size_t k = 0; k < views.images.size(); ++k) {
        const glm::dvec3& q = views.eyesMm[k];
        const glm::dvec3 s = q + (p - q) * (q.z / (q.z - p.z));
        addBilinear(views.images[k], (s.x - screen.leftMm) / mmPerColumn,
                    (screen.topMm - s.y) / mmPerRow, sampleWeight, rgba);
      }
      for (int c = 0; c < 4; ++c) {
        photo.at(column, row, c) = static_cast<float>(rgba[c]);
      }
    }
  }
  return photo;
}

ScreenViews renderScreenViews(const protocols::DisplayDescription& display,
                              const stimuli::Scene& scene, std::span<const glm::dvec3> eyesMm,
                              const SimulatorOptions& lightFieldGrid) {
  ScreenViews out;
  out.eyesMm.assign(eyesMm.begin(), eyesMm.end());
  if (const auto* lightField = display.lightField()) {
    out.screen = {-0.5 * lightField->screenWidthMm, 0.5 * lightField->screenWidthMm,
                  -0.5 * lightField->screenHeightMm, 0.5 * lightField->screenHeightMm};
    const LightFieldFrame frame = renderLightField(*lightField, scene);
    for (const auto& eye : eyesMm) {
      out.images.push_back(simulateLightFieldView(*lightField, frame.views, eye, lightFieldGrid));
    }
    return out;
  }
  ImageF flat;
  if (const auto* monitor = display.monitor2d()) {
    out.screen = monitorScreenRect(*monitor);
    flat = toFloat(renderMonitor(*monitor, scene));
  } else {
    const auto* stereo = display.stereoMonitor();
    out.screen = monitorScreenRect(stereo->monitor);
    const StereoFrame frame = renderStereo(*stereo, scene);
    flat = toFloat(frame.left);
    const ImageF right = toFloat(frame.right);
    for (std::size_t i = 0; i < flat.pixels.size(); ++i) {
      flat.pixels[i] = 0.5f * (flat.pixels[i] + right.pixels[i]);
    }
  }
  out.images.assign(eyesMm.size(), flat);
  return out;
}

ImageF lumaOf(const ImageF& rgba) {
  ImageF out(rgba.width, rgba.height, 1);
  for (int y = 0; y < rgba.height; ++y) {
    for (int x = 0; x < rgba.width; ++x) {
      out.at(x, y, 0) = static_cast<float>(0.2126 * rgba.at(x, y, 0) + 0.7152 * rgba.at(x, y, 1) +
                                           0.0722 * rgba.at(x, y, 2));
    }
  }
  return out;
}

} // namespace depthcue::renderer
