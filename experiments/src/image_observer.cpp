#include "depthcue/experiments/image_observer.hpp"

#include "depthcue/analysis/image_shift.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/experiments/model_observer.hpp"
#include "depthcue/experiments/trial_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace depthcue::experiments {

namespace {

constexpr double kArcsecPerRad = 180.0 / std::numbers::pi * 3600.0;
// The light field's simulated eye images sample the screen at 1 mm, finer than its 1.25 mm
// point size, so they resolve what the display can show.
constexpr double kSimulatedPitchMm = 1.0;
// Block size for the cylinder's measurements: about 1.5° of visual angle.
constexpr double kBlockDeg = 1.5;
// Blocks whose correlation peak is below this matched nothing (texture entering or leaving):
// their shifts are left out.
constexpr double kMinimumPeak = 0.2;

// Rec. 709 luma of an 8-bit RGB(A) image, 0 … 1.
analysis::GreyImage greyOf(const renderer::Image8& image) {
  analysis::GreyImage grey{
      image.width, image.height,
      std::vector<float>(static_cast<std::size_t>(image.width) * image.height)};
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double luma =
          image.channels >= 3
              ? 0.2126 * image.at(x, y, 0) + 0.7152 * image.at(x, y, 1) + 0.0722 * image.at(x, y, 2)
              : static_cast<double>(image.at(x, y, 0));
      grey.pixels[static_cast<std::size_t>(y) * image.width + x] = static_cast<float>(luma / 255.0);
    }
  }
  return grey;
}

analysis::GreyImage greyOf(const renderer::ImageF& image) {
  analysis::GreyImage grey{
      image.width, image.height,
      std::vector<float>(static_cast<std::size_t>(image.width) * image.height)};
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double luma =
          image.channels >= 3
              ? 0.2126 * image.at(x, y, 0) + 0.7152 * image.at(x, y, 1) + 0.0722 * image.at(x, y, 2)
              : static_cast<double>(image.at(x, y, 0));
      grey.pixels[static_cast<std::size_t>(y) * image.width + x] = static_cast<float>(luma);
    }
  }
  return grey;
}

int powerOfTwoNear(double px) {
  const double exponent = std::round(std::log2(std::max(px, 8.0)));
  return 1 << static_cast<int>(std::clamp(exponent, 3.0, 10.0));
}

// The columns and rows that hold anything brighter than black in any of the images, grown by
// `margin` and kept inside them: the region worth tiling (most of a monitor frame is
// background). Empty (x1 <= x0) when all are black.
struct Bounds {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
Bounds litBounds(std::initializer_list<const analysis::GreyImage*> images, int margin) {
  Bounds b{1 << 30, 1 << 30, -1, -1};
  const analysis::GreyImage& first = **images.begin();
  for (const analysis::GreyImage* image : images) {
    for (int y = 0; y < image->height; ++y) {
      for (int x = 0; x < image->width; ++x) {
        if (image->at(x, y) > 0.5f / 255.0f) {
          b.x0 = std::min(b.x0, x);
          b.x1 = std::max(b.x1, x + 1);
          b.y0 = std::min(b.y0, y);
          b.y1 = std::max(b.y1, y + 1);
        }
      }
    }
  }
  if (b.x1 < 0) {
    return {};
  }
  return {std::max(0, b.x0 - margin), std::max(0, b.y0 - margin),
          std::min(first.width, b.x1 + margin), std::min(first.height, b.y1 + margin)};
}

struct WeightedMean {
  double sum = 0.0;
  double weight = 0.0;
  void add(double value, double w) {
    sum += w * value;
    weight += w;
  }
  double value() const { return weight > 0.0 ? sum / weight : 0.0; }
};

// A difference of two speeds with comparison noise, in units of that noise's SD (0 when both
// speeds are 0: nothing to compare).
double noisyComparison(double difference, double speedA, double speedB, double weber,
                       Random& random) {
  const double sd = weber * 0.5 * (std::abs(speedA) + std::abs(speedB)) * std::numbers::sqrt2;
  const double noisy = difference + sd * random.normal();
  if (sd > 0.0) {
    return noisy / sd;
  }
  return difference == 0.0 ? 0.0 : std::copysign(1.0, difference);
}

} // namespace

EyeImages eyeImagesOf(const protocols::DisplayDescription& display,
                      const renderer::PresentedFrame& frame, const glm::dvec3& eyeCentreMm,
                      double eyeSeparationMm) {
  EyeImages eyes;
  if (const auto* lightField = display.lightField()) {
    if (!frame.lightField) {
      throw StateError("eyeImagesOf", "a light field display needs a light field frame");
    }
    renderer::SimulatorOptions options;
    options.widthPx = static_cast<int>(std::lround(lightField->screenWidthMm / kSimulatedPitchMm));
    options.heightPx =
        static_cast<int>(std::lround(lightField->screenHeightMm / kSimulatedPitchMm));
    const glm::dvec3 half(0.5 * eyeSeparationMm, 0.0, 0.0);
    eyes.left = greyOf(renderer::simulateLightFieldView(*lightField, frame.lightField->views,
                                                        eyeCentreMm - half, options));
    eyes.right = greyOf(renderer::simulateLightFieldView(*lightField, frame.lightField->views,
                                                         eyeCentreMm + half, options));
    eyes.pixelPitchMm = lightField->screenWidthMm / options.widthPx;
    eyes.viewingDistanceMm = eyeCentreMm.z;
    return eyes;
  }
  if (const auto* monitor = display.monitor2d()) {
    if (!frame.monitor) {
      throw StateError("eyeImagesOf", "a 2D monitor needs a monitor frame");
    }
    eyes.left = greyOf(*frame.monitor);
    eyes.right = eyes.left;
    eyes.pixelPitchMm = monitor->widthMm / monitor->widthPx;
    eyes.viewingDistanceMm = monitor->viewingDistanceMm;
    return eyes;
  }
  const auto* stereo = display.stereoMonitor();
  if (!frame.stereo) {
    throw StateError("eyeImagesOf", "a stereo monitor needs a stereo frame");
  }
  eyes.left = greyOf(frame.stereo->left);
  eyes.right = greyOf(frame.stereo->right);
  eyes.pixelPitchMm = stereo->monitor.widthMm / stereo->monitor.widthPx;
  eyes.viewingDistanceMm = stereo->monitor.viewingDistanceMm;
  return eyes;
}

ImageObserver::ImageObserver(const protocols::Protocol& protocol, std::string subjectId)
    : display_(protocol.display()), definition_(protocol.imageObserver()),
      experiment_(protocol.controller()), subjectId_(std::move(subjectId)),
      exposureS_(protocol.exposure().durationMs / 1000.0) {
  if (experiment_ != "rotating-cylinder" && experiment_ != "depth-discrimination") {
    throw InputError(fmt::format("--observer image answers rotating-cylinder and "
                                 "depth-discrimination, not '{}'",
                                 experiment_));
  }
  observerSeed_ = deriveStreamSeed(definition_.seed, fnv1a64(subjectId_));
  framesPerExposure_ =
      exposureFrames(protocol.exposure().durationMs, displayFrameRateHz(display_)).frames;
}

std::string ImageObserver::description() const {
  return fmt::format("image observer ({}, seed {}, subject {}; disparity noise {} arcsec, speed "
                     "Weber fraction {}, eyes {} mm apart, head {} mm/s)",
                     protocols::displayKindName(display_.kind()), definition_.seed, subjectId_,
                     definition_.disparityNoiseArcsec, definition_.speedWeberFraction,
                     definition_.eyeSeparationMm, definition_.headSpeedMmPerS);
}

glm::dvec3 ImageObserver::eyeCentreMm(double exposureTimeS) const {
  if (const auto* lightField = display_.lightField()) {
    return {definition_.headSpeedMmPerS * (exposureTimeS - 0.5 * exposureS_),
            lightField->viewer.yMm, lightField->viewer.zMm};
  }
  return {0.0, 0.0, 0.0}; // monitors: their images do not depend on where the eyes are
}

void ImageObserver::seeFrame(const renderer::PresentedFrame& frame, double exposureTimeS) {
  const int index = framesSeen_++;
  if (experiment_ == "depth-discrimination") {
    // Only the first and the last frame are read: nothing else is simulated or kept.
    if (index == 0) {
      first_ =
          eyeImagesOf(display_, frame, eyeCentreMm(exposureTimeS), definition_.eyeSeparationMm);
    } else if (index == framesPerExposure_ - 1) {
      last_ = eyeImagesOf(display_, frame, eyeCentreMm(exposureTimeS), definition_.eyeSeparationMm);
    }
    return;
  }
  EyeImages eyes =
      eyeImagesOf(display_, frame, eyeCentreMm(exposureTimeS), definition_.eyeSeparationMm);
  if (previous_) {
    const EyeImages& before = *previous_;
    const double dtS = exposureTimeS - previousTimeS_;
    const double arcsecPerPx = before.pixelPitchMm / before.viewingDistanceMm * kArcsecPerRad;
    const int width = powerOfTwoNear(kBlockDeg / kArcsecPerRad * 3600.0 * before.viewingDistanceMm /
                                     before.pixelPitchMm);
    const int height = width / 2;
    const int maxShift = width * 3 / 8;
    const Bounds lit = litBounds({&before.left, &before.right, &eyes.left, &eyes.right}, maxShift);
    // One image in both eyes (the 2D monitor): the right eye's shifts are the left eye's and
    // the disparity is exactly zero, which is what correlating the copies would return.
    const bool sameImage =
        before.left.pixels == before.right.pixels && eyes.left.pixels == eyes.right.pixels;
    for (int y0 = lit.y0; y0 + height <= lit.y1; y0 += height) {
      for (int x0 = lit.x0; x0 + width <= lit.x1; x0 += width / 2) {
        const analysis::PixelBlock block{x0, y0, width, height};
        const auto left =
            analysis::horizontalPhaseCorrelation(before.left, eyes.left, block, maxShift);
        const auto right =
            sameImage
                ? left
                : analysis::horizontalPhaseCorrelation(before.right, eyes.right, block, maxShift);
        const auto disparity =
            sameImage
                ? analysis::HorizontalShift{0.0, 1.0, left.textured}
                : analysis::horizontalPhaseCorrelation(before.left, before.right, block, maxShift);
        if (!left.textured || !right.textured || !disparity.textured ||
            std::min({left.peak, right.peak, disparity.peak}) < kMinimumPeak) {
          continue;
        }
        const double weight = std::min({left.peak, right.peak, disparity.peak});
        samples_.push_back({0.5 * (left.shiftPx + right.shiftPx) * arcsecPerPx / dtS,
                            disparity.shiftPx * arcsecPerPx, weight});
      }
    }
  }
  previous_ = std::move(eyes);
  previousTimeS_ = exposureTimeS;
}

ImageEvidence ImageObserver::cylinderEvidence(Random& random) {
  WeightedMean nearVelocity, farVelocity, rightSpeed, leftSpeed;
  for (const Sample& s : samples_) {
    const double disparity = s.disparityArcsec + definition_.disparityNoiseArcsec * random.normal();
    // A disparity of exactly zero (no noise, one image for both eyes) is neither near nor far.
    if (disparity < 0.0) {
      nearVelocity.add(s.velocityArcsecPerS, s.weight);
    } else if (disparity > 0.0) {
      farVelocity.add(s.velocityArcsecPerS, s.weight);
    }
    if (s.velocityArcsecPerS > 0.0) {
      rightSpeed.add(s.velocityArcsecPerS, s.weight);
    } else if (s.velocityArcsecPerS < 0.0) {
      leftSpeed.add(-s.velocityArcsecPerS, s.weight);
    }
  }
  ImageEvidence e;
  e.samples = samples_.size();
  e.disparityCue = nearVelocity.value() - farVelocity.value();
  e.speedCue = rightSpeed.value() - leftSpeed.value();
  const double w = definition_.speedWeberFraction;
  e.decision =
      noisyComparison(e.disparityCue, nearVelocity.value(), farVelocity.value(), w, random) +
      noisyComparison(e.speedCue, rightSpeed.value(), leftSpeed.value(), w, random);
  return e;
}

ImageEvidence ImageObserver::depthEvidence(Random& random) const {
  ImageEvidence e;
  if (!first_) {
    return e;
  }
  const EyeImages& last = last_ ? *last_ : *first_;
  const double arcsecPerPx = first_->pixelPitchMm / first_->viewingDistanceMm * kArcsecPerRad;
  // Centroids [frame][eye][rectangle], pixels.
  std::array<std::array<std::array<double, 2>, 2>, 2> x{};
  for (int f = 0; f < 2; ++f) {
    const EyeImages& eyes = f == 0 ? *first_ : last;
    const auto left = analysis::twoShapeCentroidsX(eyes.left);
    const auto right = analysis::twoShapeCentroidsX(eyes.right);
    if (!left || !right) {
      return e; // the rectangles are not both in view: nothing to compare
    }
    x[f][0] = *left;
    x[f][1] = *right;
  }
  e.samples = 2;
  double relativeDisparityPx = 0.0;
  for (int f = 0; f < 2; ++f) {
    relativeDisparityPx +=
        0.5 * ((x[f][1][0] - x[f][0][0]) - (x[f][1][1] - x[f][0][1])); // left − right rectangle
  }
  e.disparityCue = relativeDisparityPx * arcsecPerPx;
  const double headSign = definition_.headSpeedMmPerS > 0.0   ? 1.0
                          : definition_.headSpeedMmPerS < 0.0 ? -1.0
                                                              : 0.0;
  const bool moved = headSign != 0.0 && last_ && display_.lightField();
  double noisy = e.disparityCue + definition_.disparityNoiseArcsec * random.normal();
  if (moved) {
    double relativeShiftPx = 0.0;
    for (int eye = 0; eye < 2; ++eye) {
      relativeShiftPx += 0.5 * ((x[1][eye][0] - x[0][eye][0]) - (x[1][eye][1] - x[0][eye][1]));
    }
    e.parallaxCue = headSign * relativeShiftPx * arcsecPerPx;
    noisy += e.parallaxCue + definition_.disparityNoiseArcsec * random.normal();
  }
  e.decision = noisy;
  return e;
}

std::optional<Answer> ImageObserver::answer(const ObserverQuestion& question) {
  Random random(deriveTrialSeed(observerSeed_, question.spec.trialIndex));
  evidence_ =
      experiment_ == "depth-discrimination" ? depthEvidence(random) : cylinderEvidence(random);
  if (evidence_.decision == 0.0) {
    evidence_.guessed = true;
    evidence_.decision = random.chance(0.5) ? 1.0 : -1.0;
  }
  previous_.reset();
  first_.reset();
  last_.reset();
  framesSeen_ = 0;
  samples_.clear();
  return Answer(evidence_.decision > 0.0 ? "right" : "left");
}

} // namespace depthcue::experiments
