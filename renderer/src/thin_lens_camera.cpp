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
  if (!(std::abs(u) < 1e8) || !(std::abs(v) < 1e8)) {
    return; // far off the screen (a focal plane near the lens), or not a number
  }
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

namespace {

void checkCamera(const glm::dvec3& centreMm, std::span<const glm::dvec3> eyesMm,
                 std::span<const double> focusMm) {
  for (const double focus : focusMm) {
    if (!(centreMm.z > 0.0) || !(focus > 0.0) || !(focus <= 100.0 * centreMm.z)) {
      throw DomainError(fmt::format("photograph: camera at z = {} mm with focus {} mm; both must "
                                    "be > 0, the focus at most 100 times the camera's distance",
                                    centreMm.z, focus));
    }
    const double focalPlaneZ = centreMm.z - focus;
    for (const auto& q : eyesMm) {
      if (!(q.z > focalPlaneZ) || !(q.z > 0.0)) {
        throw DomainError(fmt::format("photograph: an aperture point at z = {} mm is not in front "
                                      "of both the screen and the focal plane (z = {} mm)",
                                      q.z, focalPlaneZ));
      }
    }
  }
}

// Adds `weight` times what the view from `q` shows along each pixel's ray through the focal
// plane into `photo` (the views' grid).
void addView(const ImageF& view, const protocols::ScreenRectMm& screen, const glm::dvec3& q,
             const glm::dvec3& centreMm, double focusMm, double weight, ImageF& photo) {
  const double mmPerColumn = screen.widthMm() / view.width;
  const double mmPerRow = screen.heightMm() / view.height;
  for (int row = 0; row < view.height; ++row) {
    for (int column = 0; column < view.width; ++column) {
      const glm::dvec3 s0{screen.leftMm + (column + 0.5) * mmPerColumn,
                          screen.topMm - (row + 0.5) * mmPerRow, 0.0};
      // P: the point of the focal plane on the line from the aperture centre through s0.
      const glm::dvec3 p = centreMm + (s0 - centreMm) * (focusMm / centreMm.z);
      const glm::dvec3 s = q + (p - q) * (q.z / (q.z - p.z));
      double rgba[4] = {0.0, 0.0, 0.0, 0.0};
      addBilinear(view, (s.x - screen.leftMm) / mmPerColumn, (screen.topMm - s.y) / mmPerRow,
                  weight, rgba);
      for (int c = 0; c < 4; ++c) {
        float& out = photo.at(column, row, c);
        out = static_cast<float>(out + rgba[c]);
      }
    }
  }
}

class FlatSource final : public ScreenViewSource {
public:
  FlatSource(protocols::ScreenRectMm screen, ImageF image)
      : screen_(screen), image_(std::move(image)) {}
  const protocols::ScreenRectMm& screen() const override { return screen_; }
  ImageF viewFrom(const glm::dvec3&) const override { return image_; }

private:
  protocols::ScreenRectMm screen_;
  ImageF image_;
};

class LightFieldSource final : public ScreenViewSource {
public:
  LightFieldSource(const protocols::LightFieldDisplay& display, std::vector<Image8> views,
                   const SimulatorOptions& grid)
      : display_(display), views_(std::move(views)),
        grid_(grid), screen_{-0.5 * display.screenWidthMm, 0.5 * display.screenWidthMm,
                             -0.5 * display.screenHeightMm, 0.5 * display.screenHeightMm} {}
  const protocols::ScreenRectMm& screen() const override { return screen_; }
  ImageF viewFrom(const glm::dvec3& eyeMm) const override {
    return simulateLightFieldView(display_, views_, eyeMm, grid_);
  }

private:
  protocols::LightFieldDisplay display_;
  std::vector<Image8> views_;
  SimulatorOptions grid_;
  protocols::ScreenRectMm screen_;
};

} // namespace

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
  checkCamera(centreMm, views.eyesMm, std::span<const double>(&focusMm, 1));
  const double weight = 1.0 / static_cast<double>(views.images.size());
  ImageF photo(w, h, 4);
  for (std::size_t k = 0; k < views.images.size(); ++k) {
    addView(views.images[k], views.screen, views.eyesMm[k], centreMm, focusMm, weight, photo);
  }
  return photo;
}

std::vector<ImageF> shiftAndAddPhotographs(const ScreenViewSource& source,
                                           std::span<const glm::dvec3> eyesMm,
                                           const glm::dvec3& centreMm,
                                           std::span<const double> focusMm) {
  if (eyesMm.empty()) {
    throw DomainError("photograph: no aperture points");
  }
  checkCamera(centreMm, eyesMm, focusMm);
  const double weight = 1.0 / static_cast<double>(eyesMm.size());
  std::vector<ImageF> photos;
  for (const glm::dvec3& eye : eyesMm) {
    const ImageF view = source.viewFrom(eye);
    if (photos.empty()) {
      photos.assign(focusMm.size(), ImageF(view.width, view.height, 4));
    }
    for (std::size_t f = 0; f < focusMm.size(); ++f) {
      addView(view, source.screen(), eye, centreMm, focusMm[f], weight, photos[f]);
    }
  }
  return photos;
}

std::unique_ptr<ScreenViewSource> screenViewSource(const protocols::DisplayDescription& display,
                                                   const stimuli::Scene& scene,
                                                   const SimulatorOptions& lightFieldGrid) {
  if (const auto* lightField = display.lightField()) {
    return std::make_unique<LightFieldSource>(
        *lightField, renderLightField(*lightField, scene).views, lightFieldGrid);
  }
  if (const auto* monitor = display.monitor2d()) {
    return std::make_unique<FlatSource>(monitorScreenRect(*monitor),
                                        toFloat(renderMonitor(*monitor, scene)));
  }
  const auto* stereo = display.stereoMonitor();
  const StereoFrame frame = renderStereo(*stereo, scene);
  ImageF mean = toFloat(frame.left);
  const ImageF right = toFloat(frame.right);
  for (std::size_t i = 0; i < mean.pixels.size(); ++i) {
    mean.pixels[i] = 0.5f * (mean.pixels[i] + right.pixels[i]);
  }
  return std::make_unique<FlatSource>(monitorScreenRect(stereo->monitor), std::move(mean));
}

} // namespace depthcue::renderer
